"""The positions file: taught POSITION and JOINTPOS values by name (YAML).

One entry a name, in mm and degrees as PDL2 writes them::

    home:   {joints: [0, -45, 180, 0, 45, 0]}          # JOINTPOS, degrees
    feeder: {pos: [450, -150, 350, 0, 180, 0]}         # POSITION: mm, ZYZ degrees
    table:  {pos: [450, 250, 350, 0, 180, 0], config: "S E W"}   # optional configuration

``pos`` is ``x, y, z`` (mm) and the ZYZ Euler angles ``A, B, C`` (degrees), the TCP pose
in the world with ``R = Rz(A)·Ry(B)·Rz(C)``. ``joints`` are degrees for revolute joints
and mm for prismatic ones. ``config`` is a PDL2 configuration string: the letters ``S``
(shoulder left), ``E`` (elbow down), ``W`` (wrist flip) — a complete configuration — or
the words ``right``/``left``, ``up``/``down``, ``noflip``/``flip``, which fix only the
flags they name. :func:`positions_from_dict` converts to SI (m, rad) once, here; the
file itself is read by :func:`motionstack.io.load_positions`.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import yaml

from ..errors import InvalidInput
from ..quoting import short_repr
from ..spatial import (
    Configuration,
    as_pose,
    pose_to_position,
    position_from_mm_deg,
    position_to_mm_deg,
    position_to_pose,
)
from .instructions import JointTarget, PoseTarget

__all__ = [
    "JOINT_TYPES",
    "NAME_PATTERN",
    "check_config",
    "joint_scale",
    "lookup_position",
    "positions_from_dict",
    "format_position_entry",
]

#: Joint types understood by ``joint_types`` arguments (as ``Robot.joint_types`` gives them).
JOINT_TYPES = ("revolute", "prismatic")

_FIELDS = ("joints", "pos", "config")
#: A valid entry name: letters, digits and ``_``, not starting with a digit.
NAME_PATTERN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def check_config(text: object, *, what: str = "`config`") -> str | None:
    """Validate a PDL2 configuration string; return it stripped, or None when empty.

    Tokens (space-, comma- or semicolon-separated): the letters ``S``, ``E``, ``W`` and the
    words ``right``, ``left``, ``up``, ``down``, ``noflip``, ``flip`` (any case), by
    :meth:`motionstack.spatial.Configuration.parse` — programs and position files are
    validated before any robot is involved.

    Raises
    ------
    InvalidInput
        Not a string, an unknown token, or two tokens that set one flag differently.

    Examples
    --------
    >>> check_config(" S E ")
    'S E'
    >>> check_config("") is None
    True
    """
    if text is None:
        return None
    if not isinstance(text, str):
        raise InvalidInput(f"{what} must be a configuration string such as 'S E W' or 'left up', got {short_repr(text)}")
    try:
        Configuration.parse(text)
    except InvalidInput as exc:  # say which argument or file entry held the string
        raise InvalidInput(f"{what} {short_repr(text)}: {exc}") from None
    stripped = text.strip()
    return stripped or None


def _check_joint_types(joint_types: Sequence[str] | None) -> tuple[str, ...] | None:
    if joint_types is None:
        return None
    if isinstance(joint_types, str) or not isinstance(joint_types, Sequence):
        raise InvalidInput(f"`joint_types` must be a sequence such as ('revolute', 'prismatic'), got {short_repr(joint_types)}")
    out = tuple(joint_types)
    for i, t in enumerate(out):
        if t not in JOINT_TYPES:
            raise InvalidInput(f"`joint_types[{i}]` must be one of {', '.join(JOINT_TYPES)}, got {short_repr(t)}")
    return out


def joint_scale(count: int, joint_types: Sequence[str] | None) -> np.ndarray:
    """Factors that turn program joint units (deg, mm for prismatic) into SI (rad, m).

    Without ``joint_types`` every joint is taken as revolute.

    Raises
    ------
    InvalidInput
        ``joint_types`` is malformed or its length is not ``count``.
    """
    types = _check_joint_types(joint_types)
    if types is None:
        return np.full(count, np.pi / 180.0)
    if len(types) != count:
        raise InvalidInput(f"{count} joint values given, but the robot has {len(types)} joints")
    return np.array([np.pi / 180.0 if t == "revolute" else 1e-3 for t in types])


def _item(field: str, i: int) -> str:
    """How item ``i`` (0-based) of a list field is named: joints from 1, ``pos`` by its index."""
    return f"`{field}`, joint {i + 1}," if field == "joints" else f"`{field}[{i}]`"


def _numbers(where: str, field: str, value: Any, count: int | None, hint: str) -> np.ndarray:
    if not isinstance(value, list | tuple) or isinstance(value, str):
        raise InvalidInput(f"{where}: `{field}` must be a list of numbers {hint}, got {short_repr(value)}")
    if count is not None and len(value) != count:
        raise InvalidInput(f"{where}: `{field}` needs {count} numbers {hint}, got {len(value)}")
    if not value:
        raise InvalidInput(f"{where}: `{field}` is empty; give the values {hint}")
    out = []
    for i, v in enumerate(value):
        if isinstance(v, bool) or not isinstance(v, int | float):
            raise InvalidInput(f"{where}: {_item(field, i)} must be a number, got {short_repr(v)}")
        if not np.isfinite(v):
            raise InvalidInput(f"{where}: {_item(field, i)} must be finite, got {short_repr(v)}")
        out.append(float(v))
    return np.array(out)


def _entry(where: str, name: str, data: Any, joint_types: Sequence[str] | None) -> PoseTarget | JointTarget:
    if not isinstance(data, Mapping):
        raise InvalidInput(
            f"{where}: must be a mapping such as {{pos: [x, y, z, A, B, C]}} or {{joints: [...]}}, got {short_repr(data)}"
        )
    unknown = [k for k in data if k not in _FIELDS]
    if unknown:
        raise InvalidInput(f"{where}: unknown field `{unknown[0]}`; valid fields: {', '.join(_FIELDS)}")
    if ("joints" in data) == ("pos" in data):
        raise InvalidInput(f"{where}: give exactly one of `pos` (a POSITION) or `joints` (a JOINTPOS)")
    if "joints" in data:
        if "config" in data:
            raise InvalidInput(f"{where}: `config` applies to `pos` entries only; remove it from a `joints` entry")
        q = _numbers(where, "joints", data["joints"], None, "(degrees; mm for prismatic joints)")
        try:
            scale = joint_scale(q.size, joint_types)
        except InvalidInput as exc:
            raise InvalidInput(f"{where}: `joints`: {exc}") from None
        return JointTarget(q=q * scale, name=name)
    x = _numbers(where, "pos", data["pos"], 6, "x, y, z (mm), A, B, C (ZYZ degrees)")
    try:
        config = check_config(data.get("config"), what="`config`")
    except InvalidInput as exc:
        raise InvalidInput(f"{where}: {exc}") from None
    return PoseTarget(T=position_to_pose(position_from_mm_deg(x)), config=config, name=name)


def positions_from_dict(
    data: Any, *, origin: str = "positions", joint_types: Sequence[str] | None = None
) -> dict[str, PoseTarget | JointTarget]:
    """Validate a positions mapping (the parsed YAML) and convert it to SI targets.

    Parameters
    ----------
    data : mapping or None
        ``{name: {pos: [...], config: ...} | {joints: [...]}}``; None is an empty file.
    origin : str
        Named in error messages (the file name).
    joint_types : sequence of {"revolute", "prismatic"}, optional
        The robot's joints; without it every joint is revolute (degrees).

    Returns
    -------
    dict
        Name → :class:`PoseTarget` (4×4 world TCP pose, m) or :class:`JointTarget` (rad, m).

    Raises
    ------
    InvalidInput
        Naming the entry and the field; also two names that differ only in case
        (``home`` and ``HOME``: PDL2 names ignore case, so one would be unreachable).
    """
    _check_joint_types(joint_types)
    if data is None:
        return {}
    if not isinstance(data, Mapping):
        raise InvalidInput(f"{origin}: must be a mapping of names to entries such as `home: {{joints: [...]}}`")
    out: dict[str, PoseTarget | JointTarget] = {}
    seen: dict[str, str] = {}
    for name, entry in data.items():
        if not isinstance(name, str) or not NAME_PATTERN.match(name):
            raise InvalidInput(
                f"{origin}: entry name {short_repr(name)} is not a valid name (letters, digits and _, not starting with a digit)"
            )
        if name.lower() in seen:
            raise InvalidInput(
                f"{origin}: entry `{name}` repeats `{seen[name.lower()]}`: PDL2 names ignore case; keep one of them")
        seen[name.lower()] = name
        out[name] = _entry(f"{origin}: entry `{name}`", name, entry, joint_types)
    return out


def lookup_position(
    positions: Mapping[str, PoseTarget | JointTarget], name: str
) -> tuple[str, PoseTarget | JointTarget] | None:
    """The entry a program name refers to: the exact name first, then a unique
    case-insensitive match (PDL2 names ignore case).

    Returns
    -------
    (str, PoseTarget or JointTarget) or None
        The entry's own name and value, or None when there is no (unique) match.
    """
    if name in positions:
        return name, positions[name]
    matches = [k for k in positions if k.lower() == name.lower()]
    if len(matches) == 1:
        return matches[0], positions[matches[0]]
    return None


# ---- writing ---------------------------------------------------------------------------------


def _fmt(v: float) -> str:
    text = f"{round(float(v), 6):.6f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def _yaml_key(name: str) -> str:
    # Quote names YAML would read as something else (on, off, yes, null, true, …).
    return name if yaml.safe_load(f"{name}: 1") == {name: 1} else json.dumps(name)


def format_position_entry(
    name: str, value: PoseTarget | JointTarget, *, joint_types: Sequence[str] | None = None
) -> str:
    """One positions-file line for ``value`` (SI in, mm/deg out), e.g.
    ``feeder: {pos: [450, -150, 350, 0, 180, 0], config: "S E W"}``.

    Raises
    ------
    InvalidInput
        A bad name, a value that is not a target, a non-rigid pose or a bad config string.
    """
    if not isinstance(name, str) or not NAME_PATTERN.match(name):
        raise InvalidInput(
            f"position name {short_repr(name)} is not a valid name (letters, digits and _, not starting with a digit)"
        )
    if isinstance(value, JointTarget):
        q = np.asarray(value.q, dtype=float).reshape(-1)
        if q.size == 0 or not np.all(np.isfinite(q)):
            raise InvalidInput(f"`{name}`: joint values must be finite and non-empty, got {short_repr(q)}")
        q = q / joint_scale(q.size, joint_types)
        return f"{_yaml_key(name)}: {{joints: [{', '.join(_fmt(v) for v in q)}]}}"
    if isinstance(value, PoseTarget):
        T = as_pose("T", value.T)
        x = position_to_mm_deg(pose_to_position(T))
        config = check_config(value.config, what=f"`{name}` config")
        text = f"{_yaml_key(name)}: {{pos: [{', '.join(_fmt(v) for v in x)}]"
        if config is not None:
            text += f", config: {json.dumps(config)}"
        return text + "}"
    raise InvalidInput(f"`value` must be a PoseTarget or a JointTarget, got {type(value).__name__}")
