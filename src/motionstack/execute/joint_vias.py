"""AL ``via`` motions: a joint-space cubic spline through via points ([Niku, §5.7])."""

from __future__ import annotations

import numpy as np

from ..joint import interpolate, point_to_point_durations
from ..limits import JointLimits
from ..program import instructions as ins
from ..robot import Robot
from ..validation import FloatArray
from .targets import program_error, target_joints, target_label
from .timeline import Segment

__all__ = ["plan_joint_vias"]


def plan_joint_vias(robot: Robot, q0: FloatArray, move: ins.Move, lim: JointLimits) -> Segment:
    """The segment of a joint ``move`` through its via points from ``q0``: a cubic spline.

    Durations follow [Niku, §5.7]: without any, the spline is timed within ``lim``; with a
    total ``duration`` it is split in proportion to each piece's own minimum time; a
    ``first_duration`` fixes the first piece (the rest share what remains of the total).

    Raises
    ------
    ProgramError
        A via point that cannot be resolved, or a first duration not shorter than the total.
    """
    src = move.source
    points = [q0]
    for via in (*move.vias, move.target):
        points.append(target_joints(robot, points[-1], via, src))
    pts = np.stack(points)
    fastest = point_to_point_durations(pts[:-1], pts[1:], limits=lim, law="double_s")
    fastest = np.maximum(fastest, 1e-3)
    if move.first_duration is not None:
        rest = fastest[1:]
        seg_t = np.concatenate([[move.first_duration], rest])
        if move.duration is not None:
            remaining = move.duration - move.first_duration
            if remaining <= 0:
                raise program_error("the first segment's duration must be shorter than the total", src)
            seg_t[1:] = rest * remaining / rest.sum()
    elif move.duration is not None:
        seg_t = fastest * move.duration / fastest.sum()  # split in proportion to each segment's own minimum
    else:
        traj = interpolate(pts, method="spline", limits=lim)
        return Segment(0.0, traj, pts[0], pts[-1], src, "joint", move.fly, target_label(move.target))
    times = np.concatenate([[0.0], np.cumsum(seg_t)])
    traj = interpolate(pts, method="spline", limits=lim, times=times)
    return Segment(0.0, traj, pts[0], pts[-1], src, "joint", move.fly, target_label(move.target))
