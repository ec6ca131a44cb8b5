"""Synchronising trapezoidal and double-S profiles of several axes ([Niku, §5.4]).

Each axis has its own time-optimal profile (:mod:`.time_optimal_profile`); the slowest
sets the duration. Rest to rest the faster axes are stretched uniformly in time, or —
*phase* synchronisation, when it costs no time — every axis follows one normalised
profile σ: 0 → 1. With boundary velocities some durations are blocked for some axes:
:func:`common_duration` finds the smallest duration every axis can last exactly, and
each axis gets the profile of that duration with the largest peak.
"""

from __future__ import annotations

import numpy as np

from ..errors import InvalidInput, LimitViolation
from ..limits import Binding, JointLimits
from ..validation import FloatArray, check_finite_result
from .axis_motion import MotionSpec, SynchronizedMotion, check_given_duration
from .laws import get_law
from .piecewise import PiecewisePolynomial
from .synchronized import LawParameter, ProfileParameter, SynchronizedTrajectory
from .time_optimal_profile import (
    DurationTable,
    achievable_in,
    duration_table,
    peak_nodes,
    peak_roots,
    profile_segments,
    segments_to_coeffs,
    solve_fixed_duration,
    solve_time_optimal,
)
from .trapezoidal import trapezoid_coeffs

__all__ = ["common_duration", "profile_limits", "signed_profile_limits", "synchronize_profiles"]

# Shape used for a double-S over a given duration without limits: the time-optimal
# profile for normalised limits v = 1, a = 4, j = 32 over h = 1 (acceleration phases
# 27 % of the duration, jerk phases 9 %), stretched to the duration.
_DEFAULT_S_SHAPE = (1.0, 4.0, 32.0)
_DEFAULT_ACCEL_FRACTION = 1.0 / 3.0  # trapezoid over a given duration: Ta = T/3
_OWN_MIN_RTOL = 1e-12  # an axis asked to last its own minimum duration (to rounding)
_SYNC_ITER = 20


def profile_limits(limits: JointLimits, law: str) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Velocity, acceleration and jerk limits (jerk ``inf`` for ``trapezoidal``), shape (dof,) each.

    Symmetric bounds (rad/s, rad/s², rad/s³): with asymmetric limits, the largest
    symmetric ones inside them (``min(velocity_max, −velocity_min)``: conservative) —
    what the profiles of this module plan with. :func:`signed_profile_limits` gives the
    signed bounds the state-to-state planner uses.

    Raises
    ------
    InvalidInput
        A velocity or acceleration limit is missing, or ``double_s`` without a jerk limit.
    """
    limits.require("velocity", "acceleration")
    if law == "double_s":
        if limits.jerk is None:
            raise InvalidInput("law 'double_s' needs `limits.jerk`; give a jerk limit or use law 'trapezoidal'")
        jerk = limits.jerk
    else:
        jerk = np.full(limits.dof, np.inf)
    return limits.velocity, limits.acceleration, jerk


def signed_profile_limits(limits: JointLimits, *, law: str = "double_s") -> tuple[FloatArray, ...]:
    """``(v_max, v_min, a_max, a_min, j)``, shape (dof,) each: the signed bounds (rad/s,
    rad/s², and the jerk limit rad/s³; ``inf`` for ``trapezoidal``) in the argument order
    of :func:`~motionstack.timing.state_motion.plan_state_to_state`.

    Symmetric limits give ``v_min = −v_max`` (the same for acceleration).

    Raises
    ------
    InvalidInput
        As :func:`profile_limits`.
    """
    _, _, jerk = profile_limits(limits, law)
    return limits.velocity_max, limits.velocity_min, limits.acceleration_max, limits.acceleration_min, jerk


def common_duration(t_joint: FloatArray, still: FloatArray, table: DurationTable, *,
                    t_start: float | FloatArray | None = None) -> FloatArray:
    """Smallest duration ≥ the slowest axis's that every axis can last exactly, s.

    Parameters
    ----------
    t_joint : ndarray, shape (..., dof)
        Each axis's time-optimal duration, s.
    still : ndarray of bool, shape (..., dof)
        Axes that stay put (no displacement, zero boundary velocities): any duration.
    table : DurationTable
        The axes' achievable durations (:func:`~.time_optimal_profile.duration_table`).
    t_start : float or ndarray, shape (...), optional
        A duration to start from (a requested one), s; default the slowest axis's.

    Returns
    -------
    ndarray, shape (...)
        The common duration of each problem, s.

    Notes
    -----
    An axis asked to last its own time-optimal duration (to rounding) can: its
    time-optimal profile does, even where the duration table's interval ends round a few
    ulps above it.
    """
    t_sync = np.max(t_joint, axis=-1)
    if t_start is not None:
        t_sync = np.maximum(t_sync, t_start)
    for _ in range(_SYNC_ITER):
        reach = achievable_in(table, t_sync[..., None])
        own = np.abs(t_sync[..., None] - t_joint) <= _OWN_MIN_RTOL * t_sync[..., None]
        nxt = np.max(np.where(still | own, t_sync[..., None], reach), axis=-1)
        if np.all(nxt <= t_sync * (1 + 1e-15)):
            break
        t_sync = np.maximum(t_sync, nxt)
    return t_sync


def _binding_of(vp: float, v0: float, v1: float, v: float, a: float, j: float, tv: float) -> str:
    """Which limit sets a time-optimal profile: velocity (cruise), acceleration or jerk."""
    if tv > 0 or abs(vp) >= v * (1 - 1e-12):
        return "velocity"
    thr = 0.0 if np.isinf(j) else a * a / j
    if abs(vp - v0) >= thr or abs(v1 - vp) >= thr:
        return "acceleration"
    return "jerk"


def synchronize_profiles(spec: MotionSpec) -> SynchronizedMotion:
    """Trapezoidal or double-S profiles on every axis of ``spec``, starting and stopping together.

    Parameters
    ----------
    spec : MotionSpec
        With ``law`` ``trapezoidal`` or ``double_s``; boundary velocities need limits.

    Returns
    -------
    SynchronizedMotion
        Not yet verified (:func:`~motionstack.timing.multi_axis.synchronize` does).

    Raises
    ------
    InvalidInput
        Boundary velocities without limits, ``accel_time`` with limits, missing limits.
    LimitViolation
        ``spec.duration`` shorter than the limits allow, or an axis with boundary
        velocities that no profile can time to the common duration.
    """
    q0, h, v0, v1, limits, big_t, law = spec.q0, spec.h, spec.v0, spec.v1, spec.limits, spec.duration, spec.law
    has_vel = spec.has_boundary_velocity
    dof = spec.dof
    if limits is None:
        if has_vel:
            raise InvalidInput(f"law {law!r} with boundary velocities needs `limits` (JointLimits)")
        return _profile_without_limits(spec)
    if spec.accel_time is not None:
        raise InvalidInput("`accel_time` applies to law 'trapezoidal' over a duration without limits")
    v, a, j = profile_limits(limits, law)
    roots = peak_roots(h, v0, v1, v, a, j) if has_vel else None  # shared by the searches below
    nodes = peak_nodes(h, v0, v1, v, a, j, roots=roots) if has_vel else None
    shape = solve_time_optimal(h, v0, v1, v, a, j, roots=roots)
    t_joint = shape.duration
    slowest = int(np.argmax(t_joint))
    t_min = float(t_joint[slowest])
    quantity = _binding_of(float(shape.vp[slowest]), float(v0[slowest]), float(v1[slowest]), float(v[slowest]),
                           float(a[slowest]), float(j[slowest]), float(shape.tv[slowest]))
    binding: Binding | None = Binding(quantity, slowest + 1)
    if big_t is not None:
        check_given_duration(big_t, t_min)
        big_t = max(big_t, t_min)
        binding = None  # a given duration
    target = t_min if big_t is None else big_t
    if t_min == 0.0 and target == 0.0:
        traj = SynchronizedTrajectory(q0, h, LawParameter(get_law("cubic"), 0.0))
        return SynchronizedMotion(traj, law=law, binding=None, sync="phase",
                                  min_durations=t_joint, limits=limits)
    if not has_vel and spec.sync == "phase":
        phased = _phase_profile(h, v, a, j, target)
        if phased is not None:
            traj = SynchronizedTrajectory(q0, h, ProfileParameter(phased))
            return SynchronizedMotion(traj, law=law, binding=binding, sync="phase",
                                      min_durations=t_joint, limits=limits)
    still = (h == 0.0) & (v0 == 0.0) & (v1 == 0.0)  # joints that stay put
    t_sync = np.float64(target)
    if not has_vel:
        # Rest to rest: stretch each joint's own time-optimal profile uniformly in time to
        # the common duration ([Niku, §5.4]: the faster joints are slowed down); v/k, a/k²,
        # j/k³ stay within the limits for k ≥ 1.
        still = still | (t_joint <= 0.0)  # displacements below floating-point resolution
        k = np.where(still, 1.0, t_sync / np.where(still, 1.0, t_joint))
        fixed_vp = np.where(still, 0.0, shape.vp / k)
        fixed_tv = np.where(still, t_sync, shape.tv * k)
        segs = profile_segments(q0, v0, v1, fixed_vp, fixed_tv, a / k / k, j / k / k / k)
    else:
        # Boundary velocities: some durations are blocked for some joints; find the
        # smallest duration every joint can last exactly, then each joint's profile. A
        # joint asked for its own minimum keeps its time-optimal profile.
        table = duration_table(h, v0, v1, v, a, j, nodes=nodes)
        t_sync = np.float64(common_duration(t_joint, still, table, t_start=target))
        fixed = solve_fixed_duration(h, v0, v1, v, a, j, np.full(dof, t_sync), nodes=nodes)
        own = np.abs(t_sync - t_joint) <= _OWN_MIN_RTOL * t_sync
        fixed_vp = np.where(still, 0.0, np.where(own, shape.vp, fixed.vp))
        fixed_tv = np.where(still, t_sync, np.where(own, shape.tv, fixed.tv))
        if np.any(np.isnan(fixed_vp)):
            i = int(np.flatnonzero(np.isnan(fixed_vp))[0])
            raise LimitViolation(
                f"joint {i + 1} cannot be timed to last exactly {float(t_sync):.9g} s with its boundary "
                f"velocities — limits {limits!r}"
            )
        segs = profile_segments(q0, v0, v1, fixed_vp, fixed_tv, a, j)
    if big_t is None and t_sync > t_min * (1 + 1e-12):
        binding = Binding("synchronization", None)
    breaks, coeffs = segments_to_coeffs(*segs)
    end = float(np.max(breaks[:, -1]))
    breaks[:, -1] = end
    traj = PiecewisePolynomial(breaks, coeffs)
    return SynchronizedMotion(traj, law=law, binding=binding, sync="time",
                              min_durations=t_joint, limits=limits)


def _phase_profile(h: FloatArray, v: FloatArray, a: FloatArray, j: FloatArray,
                   target: float) -> PiecewisePolynomial | None:
    """One normalised profile σ: 0 → 1 that every joint can follow, if it lasts ``target``."""
    moving = np.abs(h) > 0
    scale = np.abs(h[moving])
    vs = float(np.min(v[moving] / scale))
    as_ = float(np.min(a[moving] / scale))
    js = float(np.min(j[moving] / scale))
    shape = solve_time_optimal(1.0, 0.0, 0.0, vs, as_, js)
    if float(shape.duration) > target * (1 + 1e-12):
        return None
    if float(shape.duration) < target * (1 - 1e-9):  # not for rounding-level differences
        shape = solve_fixed_duration(1.0, 0.0, 0.0, vs, as_, js, target)
        if np.isnan(shape.vp):
            return None
    segs = profile_segments(0.0, 0.0, 0.0, shape.vp, shape.tv, as_, js)
    breaks, coeffs = segments_to_coeffs(*segs)
    breaks[-1] = max(target, breaks[-2])
    return PiecewisePolynomial(breaks[None, :], coeffs[None, :, :])


def _profile_without_limits(spec: MotionSpec) -> SynchronizedMotion:
    """A profile of the given duration (trapezoid with ``Ta = T/3``, or a default double-S shape)."""
    q0, h, big_t, law, accel_time = spec.q0, spec.h, spec.duration, spec.law, spec.accel_time
    if law == "trapezoidal":
        ta = big_t * _DEFAULT_ACCEL_FRACTION if accel_time is None else accel_time
        if ta > 0.5 * big_t * (1 + 1e-12):
            raise InvalidInput(f"`accel_time` = {ta!r} s must be at most half of `duration` = {big_t!r} s")
        with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
            breaks, coeffs = trapezoid_coeffs(0.0, 1.0, big_t, min(ta, 0.5 * big_t))
    else:
        if accel_time is not None:
            raise InvalidInput("`accel_time` applies to law 'trapezoidal' only")
        vn, an, jn = _DEFAULT_S_SHAPE
        shape = solve_time_optimal(1.0, 0.0, 0.0, vn, an, jn)
        k = np.float64(big_t) / shape.duration  # stretch time by k: v/k, a/k², j/k³
        with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
            segs = profile_segments(0.0, 0.0, 0.0, shape.vp / k, shape.tv * k, an / k**2, jn / k**3)
            breaks, coeffs = segments_to_coeffs(*segs)
        breaks[-1] = big_t
    with np.errstate(over="ignore", invalid="ignore"):
        scaled = coeffs[None] * np.abs(h[h != 0.0])[:, None, None]
    check_finite_result("profile coefficients", scaled,
                        cause="`duration` is too short for `q1 − q0` (the motion's derivatives overflow)")
    sigma = PiecewisePolynomial(breaks[None, :], coeffs[None, :, :])
    traj = SynchronizedTrajectory(q0, h, ProfileParameter(sigma))
    return SynchronizedMotion(traj, law=law, binding=None, sync="phase",
                              min_durations=np.zeros(spec.dof), limits=None)
