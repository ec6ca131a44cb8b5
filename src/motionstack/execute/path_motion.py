"""Planned joint paths executed like program motions.

A path from :mod:`motionstack.plan` — or any ``(n, dof)`` waypoints — becomes one motion:
each straight edge is a jerk-limited rest-to-rest motion shared by all joints
(:func:`motionstack.plan.time_path`), so the robot never leaves the certified polyline.
It enters the same pipeline as a program's motions: placed on the program clock, retimed
where its torques would exceed the limits, sampled at 1 ms, verified, tracked by the
axis-controller simulation, and (with a scene) checked for collision at every sample.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from ..errors import InvalidInput
from ..limits import JointLimits
from ..plan import PlanResult, time_path
from ..program import SourceRef
from ..robot import Robot
from ..validation import FloatArray, as_float_array
from .targets import program_error
from .timeline import Segment

__all__ = ["START_TOLERANCE", "PathMotion", "path_waypoints", "plan_path_segment"]

#: How far (rad or m, per joint) a path's first waypoint may lie from where the robot stands.
START_TOLERANCE = 1e-6


def _waypoints(path: Any) -> FloatArray:
    if isinstance(path, PlanResult):
        path = path.unwrap()
    W = as_float_array("waypoints", path, ndim=2)
    if W.shape[0] < 1 or W.shape[1] < 1:
        raise InvalidInput(f"`waypoints` must have shape (n, dof) with n ≥ 1, got {W.shape}")
    return W


@dataclass(frozen=True, slots=True, eq=False)
class PathMotion:
    """A motion instruction along planned joint waypoints (stop-and-go on straight edges).

    Attributes
    ----------
    waypoints : ndarray, shape (n, dof)
        Joint values, rad (m for prismatic joints); a :class:`~motionstack.plan.PlanResult`
        is accepted (its exact path).
    source : SourceRef or None
        The program statement the path runs for, where errors and events point; ``None``
        (default) for a path from no program: its errors carry no location and its
        events no line.
    speed_override, acc_override, dec_override : float
        Fractions of the joint velocity and acceleration limits, in (0, 1].
    label : str
        The event log's name for the motion.

    Raises
    ------
    InvalidInput
        Waypoints that are not a finite (n, dof) array, or an override outside (0, 1].

    Examples
    --------
    >>> PathMotion([[0.0, 0.0], [0.5, 0.2]]).kind
    'path'
    """

    waypoints: Any
    source: SourceRef | None = None
    speed_override: float = 1.0
    acc_override: float = 1.0
    dec_override: float = 1.0
    label: str = "planned path"
    kind: ClassVar[str] = "path"

    def __post_init__(self) -> None:
        object.__setattr__(self, "waypoints", _waypoints(self.waypoints))
        for name in ("speed_override", "acc_override", "dec_override"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not 0.0 < v <= 1.0:
                raise InvalidInput(f"`{name}` must be a fraction in (0, 1], got {v!r}")
        if self.source is not None and not isinstance(self.source, SourceRef):
            raise InvalidInput(f"`source` must be a SourceRef or None, got {type(self.source).__name__}")

    def __repr__(self) -> str:
        where = "" if self.source is None else f", line {self.source.line}"
        return f"PathMotion({self.label!r}, {self.waypoints.shape[0]} waypoints{where})"


def path_waypoints(robot: Robot, motion: PathMotion) -> FloatArray:
    """``motion.waypoints``, if they have one value per joint of ``robot`` (else a located error)."""
    W = motion.waypoints
    if W.shape[1] != robot.dof:
        raise program_error(f"the planned path has {W.shape[1]} joint values per waypoint, {robot.name} has "
                            f"{robot.dof} joints", motion.source, category=InvalidInput)
    return W


def plan_path_segment(robot: Robot, q0: FloatArray, motion: PathMotion, limits: JointLimits) -> Segment | None:
    """The segment of ``motion`` from ``q0`` (its first waypoint), timed within ``limits``.

    Returns ``None`` when every waypoint equals ``q0`` (no motion).

    Raises
    ------
    InvalidInput
        The waypoints have the wrong number of joints, or the path does not start where
        the robot stands (also a located ProgramError when ``motion.source`` is given).
    """
    W = path_waypoints(robot, motion)
    gap = np.abs(W[0] - q0)
    if gap.max() > START_TOLERANCE:
        j = int(np.argmax(gap))
        raise program_error(
            f"the planned path starts {gap[j]:.4g} {'rad' if robot.joint_types[j] == 'revolute' else 'm'} away from "
            f"where the robot stands (joint {j + 1}: {W[0, j]:.6g} against {q0[j]:.6g}) — plan from the robot's "
            "configuration, or start the run at the path's first waypoint (start='first')", motion.source, category=InvalidInput)
    W = np.vstack([q0, W[1:]])
    if np.all(np.abs(W - q0) <= 1e-12):
        return None
    traj = time_path(W, limits=limits)
    return Segment(0.0, traj, W[0].copy(), W[-1].copy(), motion.source, "path", False, motion.label)
