"""The limits file (YAML): per-joint limits for robots whose model lacks some.

One list per field, one value per joint, in SI (rad or m based), every field optional::

    velocity:     [3.15, 3.15, 3.15, 3.2, 3.2, 3.2]      # rad/s (m/s for prismatic joints)
    acceleration: [8, 8, 8, 12, 12, 12]                   # rad/s² (m/s²)
    jerk:         [80, 80, 80, 120, 120, 120]             # rad/s³ (m/s³)
    torque:       [150, 150, 150, 28, 28, 28]             # N·m (N)
    position_min: [-6.28, -6.28, -3.14, -6.28, -6.28, -6.28]   # rad (m)
    position_max: [6.28, 6.28, 3.14, 6.28, 6.28, 6.28]

``velocity``, ``acceleration``, ``jerk`` and ``torque`` are symmetric bounds, finite and
> 0. Velocity and acceleration may instead be bounded asymmetrically, with signed values::

    velocity_min:     [-1.5, -3.15, -3.15, -3.2, -3.2, -3.2]   # rad/s, each < 0
    velocity_max:     [3.15, 3.15, 3.15, 3.2, 3.2, 3.2]        # rad/s, each > 0
    acceleration_min: [-4, -8, -8, -12, -12, -12]              # rad/s², each < 0
    acceleration_max: [8, 8, 8, 12, 12, 12]                    # rad/s², each > 0

(a missing side mirrors the other; ``velocity`` beside ``velocity_min``/``velocity_max``
must equal ``min(velocity_max, −velocity_min)``, else the file is ambiguous and refused).
A field left out is unlimited (``None`` in :class:`~motionstack.limits.JointLimits`);
combine with the robot's own limits as the caller sees fit.
"""

from __future__ import annotations

import os
from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field

from ..errors import InvalidInput
from ..limits import JointLimits
from .schema import validate_document
from .yaml_loader import YamlDocument, read_yaml_file

__all__ = ["LIMIT_FIELDS", "LimitsFile", "limits_from_document", "load_limits"]

#: The fields of a limits file, in :class:`JointLimits` order.
LIMIT_FIELDS = ("position_min", "position_max", "velocity", "acceleration", "jerk", "torque",
                "velocity_min", "velocity_max", "acceleration_min", "acceleration_max")

_Positive = Annotated[float, Field(gt=0, allow_inf_nan=False)]
_Negative = Annotated[float, Field(lt=0, allow_inf_nan=False)]
_Finite = Annotated[float, Field(allow_inf_nan=False)]
_UNITS = {"position_min": "rad or m", "position_max": "rad or m", "velocity": "rad/s or m/s",
          "acceleration": "rad/s² or m/s²", "jerk": "rad/s³ or m/s³", "torque": "N·m or N",
          "velocity_min": "rad/s or m/s", "velocity_max": "rad/s or m/s",
          "acceleration_min": "rad/s² or m/s²", "acceleration_max": "rad/s² or m/s²"}


class LimitsFile(BaseModel):
    """The schema of a limits file: each field a list with one SI value per joint (see the module)."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)

    position_min: Annotated[list[_Finite], Field(min_length=1)] | None = None
    position_max: Annotated[list[_Finite], Field(min_length=1)] | None = None
    velocity: Annotated[list[_Positive], Field(min_length=1)] | None = None
    acceleration: Annotated[list[_Positive], Field(min_length=1)] | None = None
    jerk: Annotated[list[_Positive], Field(min_length=1)] | None = None
    torque: Annotated[list[_Positive], Field(min_length=1)] | None = None
    velocity_min: Annotated[list[_Negative], Field(min_length=1)] | None = None
    velocity_max: Annotated[list[_Positive], Field(min_length=1)] | None = None
    acceleration_min: Annotated[list[_Negative], Field(min_length=1)] | None = None
    acceleration_max: Annotated[list[_Positive], Field(min_length=1)] | None = None


def limits_from_document(doc: YamlDocument, dof: int) -> JointLimits:
    """Validate a parsed limits file for a robot of ``dof`` joints.

    Parameters
    ----------
    doc : YamlDocument
        From :func:`~motionstack.io.yaml_loader.read_yaml_file` or
        :func:`~motionstack.io.yaml_loader.load_yaml_document`.
    dof : int
        The robot's number of joints (≥ 1).

    Returns
    -------
    JointLimits
        The given fields (SI); absent fields are None.

    Raises
    ------
    InvalidInput
        One located line: an unknown field, a value that is not a finite number (or not
        > 0 for velocity, acceleration, jerk, torque and the ``*_max`` bounds, not < 0 for
        ``velocity_min``/``acceleration_min``), a list whose length is not ``dof``,
        ``position_min`` ≥ ``position_max`` for a joint (joints numbered from 1), or a
        symmetric bound beside signed ones that it disagrees with.
    """
    if isinstance(dof, bool) or not isinstance(dof, int) or dof < 1:
        raise InvalidInput(f"`dof` must be an integer ≥ 1, got {dof!r}")
    spec = validate_document(LimitsFile, doc, index_word="joint",
                             top_hint="{velocity: [...], acceleration: [...], jerk: [...], torque: [...]}")
    values = {name: getattr(spec, name) for name in LIMIT_FIELDS if getattr(spec, name) is not None}
    for name, v in values.items():
        if len(v) != dof:
            raise doc.error(f"`{name}` needs {dof} values ({_UNITS[name]}), one per joint, got {len(v)}", (name,))
    lo, hi = values.get("position_min"), values.get("position_max")
    if lo is not None and hi is not None:
        for i, (a, b) in enumerate(zip(lo, hi, strict=True)):
            if not a < b:
                raise doc.error(f"`position_min`, joint {i + 1}: must be < `position_max` ({b:g}), got {a:g}",
                                ("position_min", i))
    signed = [n for n in values if n.endswith(("_min", "_max")) and not n.startswith("position")]
    # the one rule left to JointLimits: a symmetric bound given beside signed ones must agree
    return doc.located((signed[0],) if signed else (), lambda: JointLimits(**values))


def load_limits(path: str | os.PathLike[str], dof: int) -> JointLimits:
    """Read a limits file (see the module docstring for its form) for a robot of ``dof`` joints.

    Parameters
    ----------
    path : path-like
        The YAML file.
    dof : int
        The robot's number of joints.

    Returns
    -------
    JointLimits
        Per-joint limits in SI; fields the file leaves out are None (unlimited).

    Raises
    ------
    InvalidInput
        The file is missing, a directory, not YAML, or invalid (see
        :func:`limits_from_document`) — one line with line and column.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "limits.yaml"
    >>> _ = f.write_text("velocity: [2, 2.5]\\nacceleration: [1e1, 15]\\n")
    >>> lim = load_limits(f, dof=2)
    >>> lim.velocity.tolist(), lim.acceleration.tolist(), lim.jerk
    ([2.0, 2.5], [10.0, 15.0], None)
    """
    return limits_from_document(read_yaml_file(path, "limits file"), dof)
