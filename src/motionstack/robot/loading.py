"""Loading a robot from one string: a built-in model name or a URDF file (the CLI's ``--robot``/``--urdf``)."""

from __future__ import annotations

import os
from pathlib import Path

from ..errors import InvalidInput
from .builtin_models import _build_builtin
from .names import ROBOT_NAMES
from .robot import Robot

__all__ = ["load_robot"]


def load_robot(source: str | os.PathLike[str], *, tip: str | None = None, name: str | None = None) -> Robot:
    """A built-in model by name, or a robot read from a URDF file: the one way to load a robot.

    Parameters
    ----------
    source : str or path-like
        A name from :data:`ROBOT_NAMES` (``puma560``, ``ur5``, ``planar2r``, ``planar3r``,
        ``scara``, ``arm7``; ``arm7`` is the 7-DOF URDF test arm shipped in
        ``motionstack/robot/data``) or the path of a ``.urdf`` file.
    tip : str, optional
        URDF only: the flange link (default: the obvious tool frame, see
        :func:`motionstack.robot.urdf.read_urdf`).
    name : str, optional
        URDF only: the robot's name (default: the URDF ``<robot name>``).

    Returns
    -------
    Robot
        A new model (nothing is cached).

    Raises
    ------
    InvalidInput
        ``source`` is neither a built-in name nor an existing file (the message lists the
        names), ``tip``/``name`` are given with a built-in name, or the URDF is malformed.
        Joints in its messages are numbered from 1, with their names.

    Examples
    --------
    >>> from motionstack.robot import load_robot
    >>> load_robot("ur5").dof
    6
    >>> from motionstack.robot.urdf import bundled_urdf
    >>> load_robot(bundled_urdf("arm7.urdf"), tip="flange").dof
    7
    """
    if isinstance(source, str) and source in ROBOT_NAMES:
        if tip is not None or name is not None:
            raise InvalidInput(f"`tip` and `name` apply to URDF files, not to the built-in model {source!r}")
        return _build_builtin(source)
    if not isinstance(source, (str, os.PathLike)):
        raise InvalidInput(f"`source` must be a robot name or a URDF path, got {type(source).__name__}")
    text = os.fspath(source)
    path = Path(text)
    if not path.is_file():
        if path.suffix.lower() == ".urdf" or "/" in text or os.sep in text:
            raise InvalidInput(f"no such URDF file {text!r} (relative paths start at {os.getcwd()!r}); "
                               f"a built-in model is one of: {', '.join(ROBOT_NAMES)}")
        raise InvalidInput(
            f"unknown robot {text!r}: not a built-in model ({', '.join(ROBOT_NAMES)}) "
            "and no such URDF file"
        )
    return Robot.from_urdf(path, tip=tip, name=name)
