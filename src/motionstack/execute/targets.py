"""Resolving symbolic motion targets against the robot state (PDL2 destinations)."""

from __future__ import annotations

from collections.abc import Callable
from functools import partial

import numpy as np
from numpy.typing import ArrayLike
from scipy.spatial.transform import Rotation, Slerp

from ..errors import MotionError, ProgramError, Unreachable, located
from ..program import (
    AwayTarget,
    JointDelta,
    JointTarget,
    NearTarget,
    PartialTarget,
    PoseTarget,
    RelativeTarget,
    RotateTarget,
    SourceRef,
    Target,
)
from ..robot import IKStatus, Robot
from ..validation import FloatArray

__all__ = ["at_source", "program_error", "target_joints", "target_label", "target_pose"]


def at_source(error: MotionError, source: SourceRef | None) -> MotionError:
    """``error`` located at ``source``: its own class and a :class:`ProgramError`
    (:func:`motionstack.errors.located`); unchanged when ``source`` is ``None`` (a motion
    from no program: no line is invented) or when it already carries a location."""
    return error if source is None else located(error, source.location)


def program_error(message: str, source: SourceRef | None, *,
                  category: Callable[[str], MotionError] = ProgramError) -> MotionError:
    """A ``category`` error (a :class:`ProgramError` by default) with ``message``, located at
    ``source`` (:func:`at_source`: at no location when ``source`` is ``None``)."""
    return at_source(category(message), source)


def _translation(p: FloatArray) -> FloatArray:
    T = np.eye(4)
    T[:3, 3] = p
    return T


def target_pose(robot: Robot, q_now: FloatArray, target: Target,
                source: SourceRef | None) -> tuple[FloatArray, str | None]:
    """The TCP pose (world, 4×4) a target denotes, and its configuration string if any."""
    T_now = robot.fk(q_now)
    if isinstance(target, PoseTarget):
        return np.asarray(target.T, dtype=float), target.config
    if isinstance(target, JointTarget):
        return robot.fk(_joint_vector(robot, target.q, source)), None
    if isinstance(target, JointDelta):
        return robot.fk(q_now + _joint_vector(robot, target.dq, source)), None
    if isinstance(target, RelativeTarget):
        off = np.asarray(target.offset, dtype=float)
        if target.frame == "tool":
            return T_now @ _translation(off), None
        T = T_now.copy()
        T[:3, 3] += robot.base[:3, :3] @ off
        return T, None
    if isinstance(target, RotateTarget):
        axis = np.asarray(target.axis, dtype=float)
        n = float(np.linalg.norm(axis))
        if n == 0.0:
            raise program_error("MOVE ABOUT needs a non-zero axis vector", source)
        T = T_now.copy()
        if target.frame == "tool":
            T[:3, :3] = T_now[:3, :3] @ Rotation.from_rotvec(axis / n * target.angle).as_matrix()
        else:
            w = robot.base[:3, :3] @ (axis / n)
            T[:3, :3] = Rotation.from_rotvec(w * target.angle).as_matrix() @ T_now[:3, :3]
        return T, None
    if isinstance(target, NearTarget):
        T_t, cfg = target_pose(robot, q_now, target.target, source)
        return T_t @ _translation([0.0, 0.0, -float(target.distance)]), cfg
    if isinstance(target, AwayTarget):
        return T_now @ _translation([0.0, 0.0, -float(target.distance)]), None
    if isinstance(target, PartialTarget):
        T_t, cfg = target_pose(robot, q_now, target.target, source)
        d = T_t[:3, 3] - T_now[:3, 3]
        L = float(np.linalg.norm(d))
        if L == 0.0:
            return T_t, cfg
        dist = float(target.distance)
        frac = dist / L if dist >= 0 else 1.0 + dist / L
        frac = float(np.clip(frac, 0.0, 1.0))
        T = np.eye(4)
        T[:3, 3] = T_now[:3, 3] + frac * d
        slerp = Slerp([0.0, 1.0], Rotation.from_matrix(np.stack([T_now[:3, :3], T_t[:3, :3]])))
        T[:3, :3] = slerp([frac]).as_matrix()[0]
        return T, cfg
    raise program_error(f"unsupported target {type(target).__name__}", source)


def _joint_vector(robot: Robot, q: ArrayLike, source: SourceRef | None) -> FloatArray:
    q = np.asarray(q, dtype=float)
    if q.shape != (robot.dof,):
        raise program_error(f"a joint position for {robot.name} needs {robot.dof} values, got {q.size}", source)
    return q


def target_joints(robot: Robot, q_now: FloatArray, target: Target, source: SourceRef | None) -> FloatArray:
    """The joint configuration a target denotes (IK nearest to ``q_now``, on the given or current branch)."""
    if isinstance(target, JointTarget):
        return _joint_vector(robot, target.q, source)
    if isinstance(target, JointDelta):
        return q_now + _joint_vector(robot, target.dq, source)
    T, config = target_pose(robot, q_now, target, source)
    return solve_ik(robot, T, config, q_now, source)


def solve_ik(robot: Robot, T: FloatArray, config: str | None, q_now: FloatArray,
             source: SourceRef | None) -> FloatArray:
    """IK of ``T``: on ``config`` if given, else on the current branch (else any), nearest to ``q_now``."""
    if robot.closed_form is None:
        res = robot.ik_numeric(T, q_now)
        if res.status is not IKStatus.CONVERGED:
            raise program_error(f"position unreachable: numeric IK residual {res.position_error:.3g} m", source,
                                category=Unreachable)
        return res.q
    try:
        if config is not None:
            sols = robot.ik(T, config=config, near=q_now)
        else:
            sols = robot.ik(T, config=str(robot.configuration(q_now)), near=q_now)
            if len(sols) == 0:
                sols = robot.ik(T, near=q_now)
        sols.unwrap()  # none: raises Unreachable with the reason
    except MotionError as exc:
        what = f"configuration string '{config}' is satisfied by no IK branch: " if config else "position unreachable: "
        raise program_error(what + str(exc), source,
                            category=partial(type(exc), result=exc.result)) from exc
    qs = np.stack([s.q for s in sols])
    return qs[int(np.argmin(np.linalg.norm(qs - q_now, axis=1)))]


def target_label(target: Target) -> str:
    """A short name for a motion target in the event log (its name, or its kind)."""
    name = getattr(target, "name", None)
    if name:
        return str(name)
    inner = getattr(target, "target", None)
    if inner is not None and getattr(inner, "name", None):
        return f"{type(target).__name__.replace('Target', '').lower()} {inner.name}"
    return type(target).__name__.replace("Target", "").lower()
