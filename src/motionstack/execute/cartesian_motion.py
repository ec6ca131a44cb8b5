"""The pose trajectory of a program's LINEAR or CIRCULAR motion ([Rocco, pp. 83–94]).

From the configuration the previous motion ends in: a straight line, an arc through the
``VIA`` position, or a rotation on the spot, with the orientation interpolated by slerp
and the Cartesian limits of the settings scaled by the motion's overrides (``$LIN_SPD``,
``$PROG_SPD_OVR``, ``$PROG_ACC_OVR``/``$PROG_DEC_OVR``); an AL ``with duration`` stretches
it.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..cartesian import (
    Arc,
    Line,
    PoseTrajectory,
    SlerpInterpolation,
    Stationary,
    TimedPosePath,
    plan_pose_trajectory,
)
from ..errors import LimitViolation
from ..limits import CartesianLimits
from ..program import instructions as ins
from ..robot import Robot
from ..spatial import Configuration
from ..validation import FloatArray
from .settings import ExecutionSettings
from .targets import program_error, target_pose
from .timeline import ramp_times

__all__ = ["plan_pose", "pose_ramps"]


def plan_pose(robot: Robot, q0: FloatArray, move: ins.Move, settings: ExecutionSettings) -> TimedPosePath | None:
    """The pose trajectory of the LINEAR or CIRCULAR ``move`` from ``q0`` (``None``: already there).

    Raises
    ------
    ProgramError
        A change of arm configuration, a circular motion without exactly one VIA, or a
        ``duration`` shorter than the limits allow (located at the move).
    """
    src = move.source
    T0 = robot.fk(q0)
    T1, cfg = target_pose(robot, q0, move.target, src)
    if cfg is not None and str(robot.configuration(q0)) != str(Configuration.parse(cfg)):
        raise program_error(
            f"a {move.kind} motion cannot change the arm configuration (from '{robot.configuration(q0)}' "
            f"to '{cfg}') — use a joint move to change it", src)
    c = replace(settings.cartesian, **move.cartesian) if move.cartesian else settings.cartesian  # $LIN_SPD
    spd = c.linear_velocity * move.speed_override
    acc = min(move.acc_override, move.dec_override)
    climits = CartesianLimits(linear_velocity=spd, linear_acceleration=c.linear_acceleration * acc,
                              linear_jerk=c.linear_jerk * acc,
                              angular_velocity=c.angular_velocity * move.speed_override,
                              angular_acceleration=c.angular_acceleration * acc,
                              angular_jerk=None if c.angular_jerk is None else c.angular_jerk * acc)
    rot = SlerpInterpolation(T0[:3, :3], T1[:3, :3])
    dp = float(np.linalg.norm(T1[:3, 3] - T0[:3, 3]))
    if move.kind == "circular":
        if len(move.vias) != 1:
            raise program_error("MOVE CIRCULAR needs exactly one VIA position", src)
        Tv, _ = target_pose(robot, q0, move.vias[0], src)
        path = Arc.through(T0[:3, 3], Tv[:3, 3], T1[:3, 3])
    elif dp < 1e-9:
        if rot.angle < 1e-9:
            return None
        path = Stationary(T0[:3, 3])
    else:
        path = Line(T0[:3, 3], T1[:3, 3])
    pose_traj = plan_pose_trajectory(path, rot, climits, law="double_s")
    if move.duration is not None:
        if move.duration < pose_traj.duration * (1 - 1e-9):
            raise program_error(
                f"duration {move.duration:g} s is shorter than the {pose_traj.duration:.4g} s the limits allow", src,
                category=LimitViolation)
        pose_traj = pose_traj.rescaled(pose_traj.time_scale * move.duration / pose_traj.duration)
    return pose_traj


def pose_ramps(pose_traj: PoseTrajectory) -> tuple[float, float]:
    """Acceleration and deceleration time of a pose trajectory (linear or angular speed), s."""
    t = np.linspace(0.0, pose_traj.duration, 201)
    ps = pose_traj.sample(t)
    parts = [np.linalg.norm(ps.velocity, axis=1), np.linalg.norm(ps.angular_velocity, axis=1)]
    speed = np.maximum(*(v / v.max() if v.max() > 0 else v for v in parts))
    return ramp_times(t, speed)
