"""Jerk-limited motion through intermediate waypoints, near time-optimal.

The motion is a chain of synchronised time-optimal state-to-state segments
(:func:`~motionstack.timing.state_motion.plan_state_to_state`): every joint passes
waypoint ``i`` at the same time ``waypoint_times[i]`` with pass velocity ``v_i`` and pass
acceleration ``a_i``; position, velocity and acceleration are continuous there. Given
pass states are kept; free ones are chosen by :func:`~.pass_states.optimise_pass_states`
to minimise the total time. The result is one concatenated
:class:`~motionstack.timing.piecewise.PiecewisePolynomial` (nine cubic pieces per joint
and segment), verified against every limit with exact per-piece extrema.

Entry points: :func:`through_waypoints`, and :func:`~motionstack.joint.point_to_point`
with ``waypoints=``.
"""

from __future__ import annotations

import re

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput, LimitViolation
from ..limits import Binding, JointLimits
from ..timing import (
    MotionSpec,
    PiecewisePolynomial,
    SynchronizedMotion,
    keep_in_range,
    motion_spec,
    plan_state_to_state,
    profile_limits,
    signed_profile_limits,
    verify_motion,
)
from ..validation import FloatArray, as_float_array
from .pass_states import PassStateSpace, heuristic_starts, optimise_pass_states, total_durations

__all__ = ["WaypointMotion", "through_waypoints", "waypoint_motion"]

_PASS_RTOL = 1e-12  # relative slack on a given pass state against its limit
_POSITION_FALLBACK = (0.5, 0.25, 0.0)  # free pass states scaled by these when a joint leaves its range
_REPAIR = (0.999, 0.99, 0.97, 0.9, 0.75, 0.5, 0.0)  # pulls of a failed segment's free pass states toward rest
_REPAIR_TRIES = 12  # candidate repairs built per failed segment (in order of total time)


class WaypointMotion(SynchronizedMotion):
    """A jerk-limited motion through waypoints, and where and how it passes them.

    Behaves as a :class:`~motionstack.Trajectory` (``duration`` s, ``dof``, ``sample``)
    and as a :class:`~motionstack.joint.PointToPoint` (``law`` ``"double_s"``,
    ``sync`` ``"time"``, ``peak``, :meth:`extrema`, ``report``), with ``binding`` of
    quantity ``"waypoints"`` (its joint, from 1, the one whose ``min_durations`` is the
    longest) and ``min_durations`` each joint's sum over the segments of its own minimum
    segment duration (s) for the chosen pass states.

    Attributes
    ----------
    waypoints : ndarray, shape (W, dof)
        The intermediate waypoints, rad.
    waypoint_times : ndarray, shape (W,)
        When every joint passes each waypoint, s (increasing; the motion starts at 0).
    pass_velocities, pass_accelerations : ndarray, shape (W, dof)
        The state at each waypoint, rad/s and rad/s² (given or optimised).
    segment_durations : ndarray, shape (W + 1,)
        Duration of each segment, s (start → waypoint 1 → … → goal).
    """

    __slots__ = ("waypoints", "waypoint_times", "pass_velocities", "pass_accelerations", "segment_durations")

    def __init__(self, trajectory: PiecewisePolynomial, *, waypoints: FloatArray, segment_durations: FloatArray,
                 pass_velocities: FloatArray, pass_accelerations: FloatArray, min_durations: FloatArray,
                 limits: JointLimits) -> None:
        super().__init__(trajectory, law="double_s", binding=Binding("waypoints", int(np.argmax(min_durations)) + 1),
                         sync="time", min_durations=min_durations, limits=limits)
        self.waypoints = _frozen(waypoints)
        self.segment_durations = _frozen(segment_durations)
        self.waypoint_times = _frozen(np.cumsum(segment_durations)[:-1])
        self.pass_velocities = _frozen(pass_velocities)
        self.pass_accelerations = _frozen(pass_accelerations)


def _frozen(x: FloatArray) -> FloatArray:
    out = np.array(x, dtype=np.float64)
    out.flags.writeable = False
    return out


def through_waypoints(
    q0: ArrayLike,
    waypoints: ArrayLike,
    q1: ArrayLike,
    *,
    limits: JointLimits,
    v0: ArrayLike | None = None,
    a0: ArrayLike | None = None,
    v1: ArrayLike | None = None,
    a1: ArrayLike | None = None,
    pass_velocities: ArrayLike | None = None,
    pass_accelerations: ArrayLike | None = None,
) -> WaypointMotion:
    """A near time-optimal jerk-limited motion from ``q0`` through ``waypoints`` to ``q1``.

    Parameters
    ----------
    q0, q1 : array_like, shape (dof,)
        Start and goal configuration, rad.
    waypoints : array_like, shape (W, dof)
        Intermediate configurations passed in order, rad (W ≥ 0; finite, inside the
        position limits).
    limits : JointLimits
        Velocity, acceleration and jerk limits (position limits are held too).
    v0, a0, v1, a1 : array_like, shape (dof,), optional
        Start and target state, rad/s and rad/s² (default rest), as for
        :func:`~motionstack.joint.point_to_point`.
    pass_velocities : array_like, shape (W, dof), optional
        Velocity at each waypoint, rad/s; ``None`` (default) = all free, NaN entries = free
        for that joint at that waypoint. Given entries must satisfy ``|v| ≤ v_max``.
    pass_accelerations : array_like, shape (W, dof), optional
        Acceleration at each waypoint, rad/s²; ``None`` (default) = all free, NaN = free.
        Pass ``np.zeros((W, dof))`` to pass every waypoint without acceleration.

    Returns
    -------
    WaypointMotion
        The trajectory; ``waypoint_times`` (s) says when each waypoint is passed.

    Raises
    ------
    InvalidInput
        Bad shapes, NaN/inf in the positions, booleans or strings, ±inf pass states, a
        given pass velocity above the velocity limit, a given pass acceleration above the
        acceleration limit, or a given pair ``(v, a)`` no jerk-limited motion can pass
        inside the limits (``|v| + a²/(2 j) > v_max``); missing limits (waypoint and joint
        numbered from 1 in messages).
    LimitViolation
        A waypoint outside the position limits, a target state outside the limits, or a
        motion that cannot stay inside the position range with the given pass states.

    Notes
    -----
    Free pass states are optimised by a batched pattern search on the exact total time
    (:mod:`.pass_states`); never slower than stopping at every waypoint. Measured
    (``bench/waypoints.py``, seeded random 7-joint problems): 0.3–0.5 % above the best of a
    far more expensive search (differential evolution polished locally, random restarts)
    on average, 1.2 % at worst.

    Examples
    --------
    >>> from motionstack import JointLimits
    >>> lim = JointLimits(velocity=[2.0] * 2, acceleration=[5.0] * 2, jerk=[50.0] * 2)
    >>> m = through_waypoints([0.0, 0.0], [[1.0, 0.5]], [2.0, 0.0], limits=lim)
    >>> bool(m.duration < 2 * through_waypoints([0, 0], [[1, 0.5]], [2, 0], limits=lim,
    ...      pass_velocities=[[0, 0]], pass_accelerations=[[0, 0]]).duration)
    True
    """
    if not isinstance(limits, JointLimits):
        raise InvalidInput(f"`limits` must be a JointLimits (velocity, acceleration, jerk), got "
                           f"{type(limits).__name__}")
    spec = motion_spec(q0, q1, limits=limits, law="double_s", v0=v0, v1=v1, a0=a0, a1=a1)
    return waypoint_motion(spec, waypoints, pass_velocities, pass_accelerations)


def waypoint_motion(spec: MotionSpec, waypoints: ArrayLike, pass_velocities: ArrayLike | None,
                    pass_accelerations: ArrayLike | None) -> WaypointMotion:
    """The motion of a validated ``double_s`` ``spec`` with limits through ``waypoints``.

    Raises
    ------
    InvalidInput, LimitViolation
        As :func:`through_waypoints`.
    """
    limits = spec.limits
    if spec.law != "double_s" or limits is None:
        raise InvalidInput(f"`waypoints` need law 'double_s' and `limits` with a jerk limit, got law {spec.law!r}"
                           + ("" if limits is not None else " without limits"))
    if spec.duration is not None or spec.accel_time is not None:
        raise InvalidInput("`waypoints` take no `duration` or `accel_time`: the limits time the motion")
    v, a, j = profile_limits(limits, "double_s")
    dof = spec.dof
    wp = _waypoint_array(waypoints, dof, limits)
    n_wp = wp.shape[0]
    vel_given = _pass_array("pass_velocities", pass_velocities, (n_wp, dof))
    acc_given = _pass_array("pass_accelerations", pass_accelerations, (n_wp, dof))
    _check_pass_states(vel_given, acc_given, v, a, j)
    points = np.concatenate([spec.q0[None], wp, spec.q1[None]])
    h = np.diff(points, axis=0)
    h = np.where(np.abs(h) < 1e-14, 0.0, h)
    space = PassStateSpace(h, (spec.v0, spec.a0), (spec.v1, spec.a1), vel_given, acc_given, v, a, j,
                           signed_profile_limits(limits, law="double_s"))
    u, _ = optimise_pass_states(space)
    cache: dict[bytes, _Segment] = {}
    for scale in (1.0, *_POSITION_FALLBACK):
        vel, acc, (traj, seg_t, t_min, brakes) = _build_repaired(points, h, spec, space, u * scale, cache)
        joint = _position_violation(traj, limits)
        if joint < 0:
            break
    else:
        raise LimitViolation(
            f"joint {joint + 1} leaves its position range between waypoints even with the free pass states "
            f"at rest — hint: lower the given pass velocities near the range's ends; limits {limits!r}"
        )
    _verify_segments(traj, seg_t, brakes, limits)
    return WaypointMotion(traj, waypoints=wp, segment_durations=seg_t, pass_velocities=vel, pass_accelerations=acc,
                          min_durations=t_min, limits=limits)


def _waypoint_array(waypoints: ArrayLike, dof: int, limits: JointLimits) -> FloatArray:
    wp = as_float_array("waypoints", waypoints)
    if wp.ndim == 1 and wp.shape[0] == 0:
        wp = wp.reshape(0, dof)
    if wp.ndim != 2 or wp.shape[1] != dof:
        raise InvalidInput(f"wrong argument size: `waypoints` expected shape (W, {dof}) (one row per waypoint), "
                           f"got {wp.shape}")
    for i in range(wp.shape[0]):  # a loop over waypoints, for the message only
        bad = np.flatnonzero(~limits.within_position(wp[i], tol=1e-12))
        if bad.size:
            k = int(bad[0])
            raise LimitViolation(f"waypoint {i + 1} of joint {k + 1} = {float(wp[i, k])!r} lies outside the joint "
                                 f"range — limits {limits!r}")
    return wp


def _pass_array(name: str, value: ArrayLike | None, shape: tuple[int, int]) -> FloatArray:
    """A (W, dof) array with NaN for free entries (``None`` = all free)."""
    if value is None:
        return np.full(shape, np.nan)
    raw = np.asarray(value, dtype=object)
    if any(isinstance(x, bool | np.bool_ | str | bytes) for x in raw.ravel().tolist()):
        raise InvalidInput(f"`{name}` must be numeric (NaN = free), got booleans or strings")
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise InvalidInput(f"`{name}` must be numeric, shape {shape}: {e}") from None
    if arr.shape != shape:
        raise InvalidInput(f"wrong argument size: `{name}` expected shape {shape} (one row per waypoint), "
                           f"got {arr.shape}")
    if np.any(np.isinf(arr)):
        i, k = (int(x) for x in np.argwhere(np.isinf(arr))[0])
        raise InvalidInput(f"`{name}[{i}, {k}]` (waypoint {i + 1}, joint {k + 1}) must be finite or NaN (free), "
                           f"got {float(arr[i, k])!r}")
    return arr


def _check_pass_states(vel: FloatArray, acc: FloatArray, v: FloatArray, a: FloatArray, j: FloatArray) -> None:
    for name, arr, lim, unit in (("pass_velocities", vel, v, "velocity"), ("pass_accelerations", acc, a,
                                                                            "acceleration")):
        bad = np.argwhere(np.abs(arr) > lim * (1 + _PASS_RTOL))
        if bad.size:
            i, k = (int(x) for x in bad[0])
            raise InvalidInput(f"`{name}[{i}, {k}]` (waypoint {i + 1}, joint {k + 1}) = {float(arr[i, k])!r} "
                               f"exceeds the {unit} limit {float(lim[k])!r}")
    with np.errstate(invalid="ignore"):
        need = np.abs(np.where(np.isnan(vel), 0.0, vel)) + np.where(np.isnan(acc), 0.0, acc) ** 2 / (2.0 * j)
    bad = np.argwhere(need > v * (1 + _PASS_RTOL))
    if bad.size:
        i, k = (int(x) for x in bad[0])
        raise InvalidInput(
            f"pass state of waypoint {i + 1}, joint {k + 1} (v={float(np.nan_to_num(vel[i, k]))!r}, "
            f"a={float(np.nan_to_num(acc[i, k]))!r}) cannot be passed inside the limits: |v| + a²/(2·jerk) = "
            f"{float(need[i, k])!r} > velocity limit {float(v[k])!r} — hint: lower the pass acceleration"
        )


_Segment = tuple[FloatArray, FloatArray, float, FloatArray, bool]  # breaks, coeffs, T, min durations, brakes


class _SegmentFailed(Exception):
    """Segment ``segment`` (0-based) has no constructed profile of its synchronised duration."""

    def __init__(self, segment: int, error: LimitViolation) -> None:
        super().__init__(str(error))
        self.segment, self.error = segment, error


def _build_repaired(points: FloatArray, h: FloatArray, spec: MotionSpec, space: PassStateSpace, u: FloatArray,
                    cache: dict[bytes, _Segment]
                    ) -> tuple[FloatArray, FloatArray, tuple[PiecewisePolynomial, FloatArray, FloatArray, FloatArray]]:
    """Pass velocities, accelerations and the chain of ``u``; where a segment's profiles cannot be built, its free pass states are pulled inward.

    The compiled durations and the profile construction of
    :func:`~motionstack.timing.state_motion.plan_state_to_state` can disagree (a duration
    the kernel allows, inside a joint's unblocked range, that no constructed profile lasts
    exactly). The free pass states at the ends of such a segment are then pulled toward
    rest — the failing joint's alone or all joints', at one end or both, by each factor of
    :data:`_REPAIR` — and the candidates are tried in order of their exact total time
    (the last, all at rest, always builds). If none builds, the failing joint's pass states
    at those ends are pinned at rest and the pass states searched again.
    """
    u = u.copy()
    for _ in range(4 * h.shape[0]):  # at most a few repairs per segment
        try:
            vel, acc = space.states(u)
            return vel, acc, _chain_trajectory(points, h, spec, vel, acc, cache)
        except _SegmentFailed as failed:
            i = failed.segment  # from waypoint row i − 1 to waypoint row i
            rows = [r for r in (i - 1, i) if 0 <= r < u.shape[0]]
            if not rows or not np.any(u[rows]):
                raise failed.error from None
            found = re.search(r"joint (\d+)", str(failed.error))
            joint_sets = [slice(None)] if found is None else [int(found.group(1)) - 1, slice(None)]
            cand, pull = [], []
            for n, f in enumerate(_REPAIR):
                for rs in ([rows[0]], [rows[-1]], rows):
                    for js in joint_sets:
                        c = u.copy()
                        c[rs, js] *= f
                        cand.append(c)
                        pull.append(n)
            cand_arr = np.stack(cand)
            totals = total_durations(space, cand_arr)
            # shortest first; among equal totals (the failing joint not binding) the strongest pull
            order = np.lexsort((-np.array(pull), np.round(totals / totals.min(), 12)))
            for c in order[:_REPAIR_TRIES]:
                try:
                    _chain_trajectory(points, h, spec, *space.states(cand_arr[c]), cache, only=(i,))
                except _SegmentFailed:
                    continue
                u = cand_arr[c]
                break
            else:  # pin the failing joint('s) pass states at rest there and search again
                space = space.pinned(rows, joint_sets[0])
                u, _ = optimise_pass_states(space, starts=np.concatenate([u[None] * space.free,
                                                                          heuristic_starts(space)]))
    raise LimitViolation(f"no buildable pass states found through the waypoints — limits {spec.limits!r}")


def _chain_trajectory(points: FloatArray, h: FloatArray, spec: MotionSpec, vel: FloatArray, acc: FloatArray,
                      cache: dict[bytes, _Segment], *, only: tuple[int, ...] | None = None
                      ) -> tuple[PiecewisePolynomial, FloatArray, FloatArray, FloatArray] | None:
    """Concatenated trajectory, segment durations (S,), per-joint summed minima, braking flags (S,).

    ``only``: build (and cache) just these segments and return None.

    Raises
    ------
    _SegmentFailed
        A segment whose profiles cannot be constructed.
    """
    signed = signed_profile_limits(spec.limits, law="double_s")
    full_v = np.concatenate([spec.v0[None], vel, spec.v1[None]])
    full_a = np.concatenate([spec.a0[None], acc, spec.a1[None]])
    breaks, coeffs, seg_t, brakes = [], [], [], []
    t_min = np.zeros(spec.dof)
    offset = 0.0
    last = h.shape[0] - 1
    for i in range(h.shape[0]) if only is None else only:  # a loop over segments (W + 1), never samples
        state = (full_v[i], full_a[i], full_v[i + 1], full_a[i + 1])
        key = np.concatenate([[i], *state]).tobytes()
        if key not in cache:
            try:
                plan = plan_state_to_state(h[i], *state, *signed, limits=spec.limits)
                plan = keep_in_range(plan, points[i], h[i], *state, *signed, limits=spec.limits)
            except LimitViolation as e:
                raise _SegmentFailed(i, e) from None
            pp = plan.trajectory(points[i], full_v[i], full_a[i])
            cache[key] = (pp.breaks, pp.coeffs, plan.duration, plan.min_durations,
                          bool(np.any(plan.brake_time > 0.0)))
        b, c, t, tm, brk = cache[key]
        breaks.append(b[:, :-1] + offset if i < last else b + offset)
        coeffs.append(c)
        offset += t
        seg_t.append(t)
        brakes.append(brk)
        t_min += tm
    if only is not None:
        return None
    traj = PiecewisePolynomial(np.concatenate(breaks, axis=1), np.concatenate(coeffs, axis=1))
    return traj, np.array(seg_t), t_min, np.array(brakes)


def _position_violation(traj: PiecewisePolynomial, limits: JointLimits) -> int:
    """0-based joint that leaves its position range (−1 for none)."""
    if limits.position_min is None and limits.position_max is None:
        return -1
    e = traj.extrema(0)
    ok = limits.within_position(e.low, tol=1e-12) & limits.within_position(e.high, tol=1e-12)
    bad = np.flatnonzero(~ok)
    return int(bad[0]) if bad.size else -1


def _verify_segments(traj: PiecewisePolynomial, seg_t: FloatArray, brakes: FloatArray, limits: JointLimits) -> None:
    """Verify every limit; a brake-first start segment (outside the limits by definition) is skipped."""
    if not np.any(brakes):
        verify_motion(traj, limits, what="double_s motion through waypoints")
        return
    # only the first segment can brake (every pass state is inside the limits): check the rest
    t0 = float(seg_t[0])
    k = traj.coeffs.shape[1] // seg_t.shape[0]
    rest = PiecewisePolynomial(traj.breaks[:, k:] - t0, traj.coeffs[:, k:])
    if rest.duration > 0.0:
        verify_motion(rest, limits, what="double_s motion through waypoints")
