"""Robot options: one way for every command that takes a robot.

Options (the same on ``move``, ``fk``, ``ik``, ``robots``, ``teach``; see each command's
``--help``):

``--robot NAME`` / ``-r NAME``
    A built-in model: ``puma560``, ``ur5``, ``planar2r``, ``planar3r``, ``scara``, ``arm7``
    (``motionstack robots`` lists them with their limits).
``--urdf FILE``
    An arm read from a URDF file instead of ``--robot``: the chain from the base to the
    tip, carrying every other body of the URDF (tool, fingers, side branches) with their
    joints held at 0, clipped into their range.
``--tip LINK``
    With ``--urdf``: the flange link. Default: the obvious tool frame (``tool0``,
    ``*_link8``, ``ee_link`` … or the deepest leaf); the error lists the leaves otherwise.
``--lock NAME=VALUE[,NAME=VALUE…]``
    With ``--urdf``: the values, rad or m, at which joints off the chain (a gripper, a
    torso, the other arm) are held; the others are held at 0, clipped into their range.
``--payload MASS[,CX,CY,CZ]``
    A payload held at the TCP: its mass, kg, and its centre of mass in the TCP frame, m
    (default the TCP itself; a point mass). Every torque check and the controller
    simulation carry it (:meth:`Robot.with_payload`).
``--limits FILE``
    A YAML limits file that replaces the model's limits field by field
    (:func:`motionstack.io.load_limits` → :meth:`Robot.with_limits`)::

        velocity:     [3.15, 3.15, 3.15, 3.2, 3.2, 3.2]   # rad/s (m/s for prismatic joints)
        acceleration: [8, 8, 8, 12, 12, 12]                # rad/s² (m/s²)
        jerk:         [80, 80, 80, 120, 120, 120]          # rad/s³ (m/s³)
        torque:       [150, 150, 150, 28, 28, 28]          # N·m (N)

    One value per joint in SI, every field optional (also ``position_min``,
    ``position_max``); a wrong length or a non-positive value is a one-line error with
    its line and column. Limits the model lacks and the file does not give are assumed
    (a warning says which and how), as ``motionstack robots`` shows.

Joint values on the command line (``--q``, ``--start``, ``--seed``) are ``j1,…,jn`` in rad
and m, or degrees for revolute joints with ``--deg`` and millimetres for prismatic joints
with ``--mm``.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from ..errors import AssumedLimitsWarning, InvalidInput, LimitWarning
from ..robot import ROBOT_NAMES
from .parsing import DEG, parse_floats

if TYPE_CHECKING:
    import numpy as np

    from ..robot import Robot

# numpy, pinocchio (`motionstack.robot`) and `motionstack.io` are imported inside the functions:
# start-up cost (a command's --help does not wait for them).

__all__ = ["HELP", "LimitsOpt", "RobotOpt", "TipOpt", "UrdfOpt", "joint_values", "load_robot_options",
           "carrying", "locked_values", "payload_values", "show_joints", "warn_assumed_limits"]

HELP = "see `motionstack robots --help` and motionstack.cli.robot_options"
_NAMES = ", ".join(ROBOT_NAMES)

RobotOpt = Annotated[str | None, typer.Option(
    "--robot", "-r", help=f"Built-in robot model: {_NAMES} (or --urdf).", show_default=False)]
UrdfOpt = Annotated[Path | None, typer.Option(
    "--urdf", help="A URDF arm instead of --robot.", show_default=False)]
TipOpt = Annotated[str | None, typer.Option(
    "--tip", help="With --urdf: the flange link (default: the obvious tool frame).", show_default=False)]
LockOpt = Annotated[str | None, typer.Option(
    "--lock", help="With --urdf: joints off the chain held at NAME=VALUE[,NAME=VALUE…] (rad or m; default 0).",
    show_default=False)]
PayloadOpt = Annotated[str | None, typer.Option(
    "--payload", help="A payload at the TCP: MASS[,CX,CY,CZ] — kg, and its centre of mass in the TCP frame, m.",
    show_default=False)]
LimitsOpt = Annotated[Path | None, typer.Option(
    "--limits", help="YAML limits {velocity: […], acceleration: […], jerk: […], torque: […]}, SI, one per "
                     "joint, any field optional; replaces the model's values field by field.", show_default=False)]


def payload_values(text: str) -> tuple[float, tuple[float, float, float]]:
    """``--payload MASS[,CX,CY,CZ]`` as (kg, centre of mass in the TCP frame in m)."""
    parts = [p.strip() for p in text.split(",")]
    try:
        values = [float(p) for p in parts]
    except ValueError:
        raise InvalidInput(f"`--payload` must be MASS or MASS,CX,CY,CZ (kg, m), got {text!r}") from None
    if len(values) not in (1, 4):
        raise InvalidInput(f"`--payload` takes 1 value (kg) or 4 (kg, then the centre x,y,z in the TCP frame, m), "
                           f"got {len(values)}")
    if not all(math.isfinite(v) for v in values) or values[0] < 0:
        raise InvalidInput(f"`--payload` needs a finite mass ≥ 0 kg and a finite centre, got {text!r}")
    com = (values[1], values[2], values[3]) if len(values) == 4 else (0.0, 0.0, 0.0)
    return values[0], com


def carrying(arm: Robot, payload: str | None) -> Robot:
    """``arm`` with the ``--payload MASS[,CX,CY,CZ]`` it was given (unchanged without one)."""
    if payload is None:
        return arm
    mass, com = payload_values(payload)
    return arm.with_payload(mass, com=com)


def locked_values(text: str) -> dict[str, float]:
    """``--lock NAME=VALUE[,NAME=VALUE…]`` as a mapping of joint name to value (rad or m)."""
    out: dict[str, float] = {}
    for item in (p.strip() for p in text.split(",")):
        name, eq, value = item.partition("=")
        try:
            number = float(value)
        except ValueError:
            number = math.nan
        if not eq or not name.strip() or not math.isfinite(number):
            raise InvalidInput(f"`--lock` takes NAME=VALUE pairs (rad or m), e.g. finger_joint=0.02, got {item!r}")
        out[name.strip()] = number
    return out


def load_robot_options(robot: str | None, urdf: Path | None = None, tip: str | None = None,
                       limits: Path | None = None, *, payload: str | None = None, lock: str | None = None,
                       default: str | None = None) -> Robot:
    """The robot the options name: ``--robot NAME`` or ``--urdf FILE [--tip LINK]``, then ``--limits FILE``
    and ``--payload MASS[,CX,CY,CZ]``.

    Parameters
    ----------
    robot : str or None
        ``--robot``: a built-in model name.
    urdf : path or None
        ``--urdf``: a URDF file (exclusive with ``robot``).
    tip : str or None
        ``--tip``: the flange link of the URDF.
    limits : path or None
        ``--limits``: a limits file (:func:`motionstack.io.load_limits`).
    payload : str or None
        ``--payload``: ``MASS[,CX,CY,CZ]`` (:func:`payload_values`).
    lock : str or None
        ``--lock``: ``NAME=VALUE,…`` for the URDF's joints off the chain (:func:`locked_values`).
    default : str, optional
        The model when neither ``robot`` nor ``urdf`` is given (None: one is required).

    Returns
    -------
    Robot

    Raises
    ------
    InvalidInput
        Both or neither of ``--robot``/``--urdf``, ``--tip`` without ``--urdf``, an unknown
        name, an unreadable URDF or limits file.

    Notes
    -----
    The model's warning about assumed limits becomes one short line
    (:func:`warn_assumed_limits`), printed only when limits are still assumed after
    ``--limits`` was applied.
    """
    from ..io import load_limits
    from ..robot import Robot, load_robot

    if robot is not None and urdf is not None:
        raise InvalidInput("give either `--robot NAME` or `--urdf FILE`, not both")
    if tip is not None and urdf is None:
        raise InvalidInput("`--tip` names the flange link of a URDF: give it with `--urdf FILE`")
    if lock is not None and urdf is None:
        raise InvalidInput("`--lock` holds joints of a URDF off the arm's chain: give it with `--urdf FILE`")
    if urdf is not None:
        if not str(urdf):
            raise InvalidInput("`--urdf` is empty — give a URDF file")
        if urdf.is_dir():
            raise InvalidInput(f"`--urdf` {str(urdf)!r} is a directory — give the URDF file itself")
        if not urdf.is_file():
            raise InvalidInput(f"`--urdf` {str(urdf)!r} does not exist")
    elif robot is None and default is None:
        raise InvalidInput(f"give the robot: `--robot NAME` ({_NAMES}) or `--urdf FILE`")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", AssumedLimitsWarning)
        arm = (Robot.from_urdf(urdf, tip=tip, locked=None if lock is None else locked_values(lock))
               if urdf is not None else load_robot(robot if robot is not None else default))
    if limits is not None:
        arm = arm.with_limits(load_limits(limits, arm.dof))
    arm = carrying(arm, payload)
    for w in caught:  # the model's own (long) assumed-limits warning is replaced by the line below
        if not issubclass(w.category, AssumedLimitsWarning):
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    if arm.assumed_limits:
        warn_assumed_limits(arm)
    return arm


def warn_assumed_limits(robot: Robot) -> None:
    """One short :class:`~motionstack.LimitWarning` line: which limits of ``robot`` are assumed, how to give them."""
    from ..robot import assumed_limits_summary

    warnings.warn(f"{assumed_limits_summary(robot.name, robot.assumed_limits)} — give them with `--limits FILE` "
                  "(`motionstack robots --help`)", LimitWarning, stacklevel=2)


def joint_values(option: str, text: str, robot: Robot, *, deg: bool = False, mm: bool = False) -> np.ndarray:
    """``j1,…,jn`` → joint values in SI (degrees → rad for revolute joints with ``deg``, mm → m with ``mm``).

    Raises
    ------
    InvalidInput
        Not numbers, not finite, or not one value per joint.
    """
    import numpy as np
    q = parse_floats(option, text)
    if q is None or q.size != robot.dof:
        raise InvalidInput(f"`{option}` needs {robot.dof} comma-separated joint values for {robot.name}, "
                           f"got {0 if q is None else q.size} (give j1,…,j{robot.dof})")
    rev = np.array([t == "revolute" for t in robot.joint_types])
    return np.where(rev, q * (DEG if deg else 1.0), q * (1e-3 if mm else 1.0))


def show_joints(q: np.ndarray, robot: Robot, *, deg: bool = False, mm: bool = False) -> tuple[list[float], list[str]]:
    """Joint values in the display units of ``--deg``/``--mm`` and those units, one per joint."""
    import numpy as np
    rev = np.array([t == "revolute" for t in robot.joint_types])
    scale = np.where(rev, 1.0 / DEG if deg else 1.0, 1e3 if mm else 1.0)
    units = [("deg" if deg else "rad") if r else ("mm" if mm else "m") for r in rev]
    return [round(float(v), 9) for v in np.asarray(q) * scale], units
