"""Where a program run starts: the robot's home, a named position, joint values, or (the
old behaviour) the program's first destination.

With a start configuration the first motion is planned and executed like any other, so
``MOVE TO home WITH $PROG_SPD_OVR = 50`` and AL's ``with duration = 6*seconds`` take effect
from the first line. ``'first'`` keeps the former rule: the robot stands at the first
destination at t = 0 (the first motion takes no time).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput, MotionError
from ..limits import evaluate, joint_constraints
from ..program import JointTarget, PoseTarget
from ..robot import Robot
from ..trajectory import JointSamples
from ..validation import FloatArray, as_float_array
from .targets import solve_ik
from .verification import joint_units

__all__ = ["StartSpec", "start_configuration"]

#: ``'home'`` | ``'first'`` | a position name | joint values (rad, m for prismatic joints).
StartSpec = str | ArrayLike


def start_configuration(robot: Robot, start: StartSpec, *,
                        positions: Mapping[str, PoseTarget | JointTarget] | None = None) -> FloatArray | None:
    """The joint configuration a run starts from, or ``None`` for ``'first'``.

    Parameters
    ----------
    robot : Robot
    start : str or array_like
        ``'home'`` (``robot.home``), ``'first'`` (start at the first destination), the name
        of a position in ``positions`` (joint or Cartesian; a Cartesian one is inverted on
        its configuration string, nearest to home), or ``dof`` joint values in SI (rad, m).
    positions : mapping, optional
        Name → target, as loaded from the positions file.

    Returns
    -------
    ndarray, shape (dof,), or None

    Raises
    ------
    InvalidInput
        An unknown name, a wrong number of joint values, a pose without an IK solution, or a
        configuration outside the joint range (joint numbered from 1).

    Examples
    --------
    >>> from motionstack.robot import load_robot
    >>> start_configuration(load_robot("planar2r"), [0.1, 0.2]).tolist()
    [0.1, 0.2]
    >>> start_configuration(load_robot("planar2r"), "first") is None
    True
    """
    positions = positions or {}
    if isinstance(start, str):
        key = start.strip()
        if key == "first":
            return None
        if key == "home":
            return _in_range(robot, np.asarray(robot.home, dtype=float), "home")
        if key in positions:
            return _in_range(robot, _target_joints(robot, key, positions[key]), f"position {key!r}")
        names = ", ".join(sorted(positions)) or "none in the positions file"
        raise InvalidInput(f"unknown `start` {start!r}: give 'home', 'first', a position name ({names}) "
                           f"or {robot.dof} joint values")
    q = as_float_array("start", start, ndim=1)
    if q.shape != (robot.dof,):
        raise InvalidInput(f"wrong argument size: `start` expected {robot.dof} joint values for {robot.name}, "
                           f"got {q.shape[0]}")
    return _in_range(robot, q, "start")


def _target_joints(robot: Robot, name: str, target: PoseTarget | JointTarget) -> FloatArray:
    if isinstance(target, JointTarget):
        q = np.asarray(target.q, dtype=float)
        if q.shape != (robot.dof,):
            raise InvalidInput(f"start position {name!r} has {q.size} joint values; {robot.name} has {robot.dof}")
        return q
    try:
        return solve_ik(robot, np.asarray(target.T, dtype=float), target.config, np.asarray(robot.home, dtype=float), None)
    except MotionError as exc:
        raise InvalidInput(f"start position {name!r} has no inverse kinematics solution: {exc}") from None


def _in_range(robot: Robot, q: FloatArray, what: str) -> FloatArray:
    z = np.zeros((1, robot.dof))
    report = evaluate(joint_constraints(robot.limits, quantities=("position",), units=joint_units(robot)),
                      JointSamples(np.zeros(1), q[None, :], z, z, z))
    v = report.first_violation()
    if v is not None:
        raise InvalidInput(f"the start configuration ({what}) is out of range: {replace(v, time=None).describe()}")
    return q.copy()
