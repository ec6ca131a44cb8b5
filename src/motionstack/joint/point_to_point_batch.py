"""Synchronised durations of many point-to-point problems at once (no loop per problem).

Rest to rest in closed form, one joint at a time over all problems
(:func:`~motionstack.timing.rest_to_rest.rest_to_rest_duration` on contiguous
rows with scalar limits: numpy is several times slower broadcasting a 7-vector over
(P, 7) than running 7 passes over P contiguous values). With boundary velocities, the
time-optimal profile of every joint of every problem and the smallest duration all of
a problem's joints can last exactly
(:func:`~motionstack.timing.profile_synchronization.common_duration`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput, LimitViolation
from ..limits import JointLimits
from ..timing import (
    LAW_NAMES,
    LAWS,
    PROFILE_LAWS,
    TINY_MOTION,
    LawChoice,
    batch_blocks,
    batch_durations,
    batch_durations_parallel,
    common_duration,
    duration_table,
    peak_nodes,
    peak_roots,
    profile_limits,
    rest_to_rest_duration,
    signed_profile_limits,
    solve_time_optimal,
)
from ..validation import FloatArray, as_float_array, check_choice

__all__ = ["point_to_point_durations"]

#: Batches of at least this many state-to-state problems run on all cores (below it, waking
#: the threads costs more than it saves).
_PARALLEL_FROM = 1024


def point_to_point_durations(
    q0: ArrayLike,
    q1: ArrayLike,
    *,
    limits: JointLimits,
    law: LawChoice = "double_s",
    v0: ArrayLike | None = None,
    v1: ArrayLike | None = None,
    a0: ArrayLike | None = None,
    a1: ArrayLike | None = None,
) -> FloatArray:
    """Synchronised durations of many point-to-point problems at once.

    Parameters
    ----------
    q0, q1 : array_like, shape (P, dof)
        Start and goal of each problem, rad.
    limits : JointLimits
        The same limits for every problem (dof entries). With asymmetric velocity or
        acceleration bounds, ``double_s`` durations are those of the signed bounds (the
        compiled state-to-state kernel, even rest to rest), the other laws' those of the
        symmetric ``limits.velocity``/``limits.acceleration`` (conservative), as
        :func:`~motionstack.joint.point_to_point` plans them.
    law : str
        As for :func:`~motionstack.joint.point_to_point`.
    v0, v1 : array_like, shape (P, dof), optional
        Boundary velocities (``trapezoidal`` and ``double_s`` only), rad/s. With
        ``double_s`` a start velocity may exceed the limit (the motion brakes first).
    a0, a1 : array_like, shape (P, dof), optional
        Boundary accelerations (``double_s`` only), rad/s². With a start or target state
        the durations are Ruckig's (to ~1e-13 s): each joint's time-optimal extremal
        profiles and blocked durations, compiled (numba), no Python loop per problem.

    Position limits are not part of these durations: where a time-optimal profile would
    leave a joint's range, :func:`~motionstack.joint.point_to_point` plans a slower one that
    stays inside, so its duration can be longer than the batch's.

    Returns
    -------
    ndarray, shape (P,)
        The duration of each problem, s: the slowest joint's time-optimal duration, raised
        where a joint with boundary velocities cannot last exactly that long.

    Raises
    ------
    InvalidInput
        Shapes that disagree, NaN/inf, an unknown law, boundary velocities with a
        normalised law, missing limits.
    LimitViolation
        A boundary velocity above its limit (``trapezoidal``; for ``double_s`` a target
        velocity or acceleration above its limit), or a target state no profile reaches
        (problem and joint numbered from 1).

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack import JointLimits
    >>> lim = JointLimits(velocity=[1.0, 1.0], acceleration=[1.0, 1.0])
    >>> point_to_point_durations(np.zeros((2, 2)), [[3.0, 1.0], [1.0, 0.0]], limits=lim, law="trapezoidal")
    array([4., 2.])
    """
    law = check_choice("law", law, LAW_NAMES)
    q0 = as_float_array("q0", q0, ndim=2)
    q1 = as_float_array("q1", q1, ndim=2)
    if q1.shape != q0.shape:
        raise InvalidInput(f"wrong argument size: `q1` expected shape {q0.shape}, got {q1.shape}")
    if not isinstance(limits, JointLimits):
        raise InvalidInput(f"`limits` must be a JointLimits, got {type(limits).__name__}")
    p, dof = q0.shape
    if dof == 0:
        raise InvalidInput("`q0` must give at least one joint per problem, got shape (P, 0)")
    limits = limits.broadcast(dof)
    with np.errstate(over="ignore", invalid="ignore"):
        h = q1 - q0
        overflow = not np.isfinite(np.sum(h)) and not np.all(np.isfinite(h))
    if overflow:
        raise InvalidInput("`q0`/`q1` are too far apart for floating point: `q1 − q0` is not finite")
    has_vel = v0 is not None or v1 is not None
    has_acc = a0 is not None or a1 is not None
    if has_acc and law != "double_s":
        raise InvalidInput(f"batch durations with boundary accelerations `a0`/`a1` need 'double_s', got {law!r}")
    if law == "double_s" and (has_vel or has_acc or limits.is_asymmetric):
        return _state_to_state_durations(h, v0, a0, v1, a1, limits)
    if law not in PROFILE_LAWS:
        if has_vel:
            raise InvalidInput(f"batch durations with boundary velocities need 'trapezoidal' or 'double_s', got {law!r}")
        limits.require("velocity", "acceleration")
        lw = LAWS[law]
        h = np.where(np.abs(h) < TINY_MOTION, 0.0, h)
        t = np.maximum(np.abs(h) * lw.peak_velocity / limits.velocity,
                       np.sqrt(np.abs(h) * lw.peak_acceleration / limits.acceleration))
        if limits.jerk is not None:
            t = np.maximum(t, np.cbrt(np.abs(h) * lw.peak_jerk / limits.jerk))
        return t.max(axis=1)
    v, a, j = profile_limits(limits, law)
    if not has_vel:
        rows = h.T  # (dof, P)
        out = np.zeros(p)
        for k in range(dof):  # a loop over joints, never over problems
            np.maximum(out, rest_to_rest_duration(rows[k], float(v[k]), float(a[k]), j=float(j[k])), out=out)
        return out
    h = np.where(np.abs(h) < TINY_MOTION, 0.0, h)
    v0a = np.zeros_like(h) if v0 is None else as_float_array("v0", v0, ndim=2)
    v1a = np.zeros_like(h) if v1 is None else as_float_array("v1", v1, ndim=2)
    for name, arr in (("v0", v0a), ("v1", v1a)):
        if arr.shape != h.shape:
            raise InvalidInput(f"wrong argument size: `{name}` expected shape {h.shape}, got {arr.shape}")
    bad = np.argwhere((np.abs(v0a) > v * (1 + 1e-12)) | (np.abs(v1a) > v * (1 + 1e-12)))
    if bad.size:
        i, k = (int(x) for x in bad[0])
        raise LimitViolation(f"problem {i + 1}: boundary velocity of joint {k + 1} exceeds its limit {float(v[k])!r}")
    roots = peak_roots(h, v0a, v1a, v, a, j)  # shared by both searches below
    t_joint = solve_time_optimal(h, v0a, v1a, v, a, j, roots=roots).duration
    table = duration_table(h, v0a, v1a, v, a, j, nodes=peak_nodes(h, v0a, v1a, v, a, j, roots=roots))
    still = (h == 0.0) & (v0a == 0.0) & (v1a == 0.0)
    return common_duration(t_joint, still, table)


def _state_to_state_durations(h: FloatArray, v0: ArrayLike | None, a0: ArrayLike | None, v1: ArrayLike | None,
                              a1: ArrayLike | None, limits: JointLimits) -> FloatArray:
    """Double-S durations from start states to target states (compiled kernel), signed bounds."""
    v_max, v_min, a_max, a_min, j = signed_profile_limits(limits, law="double_s")
    h = np.where(np.abs(h) < TINY_MOTION, 0.0, h)
    states = []
    for name, arr in (("v0", v0), ("a0", a0), ("v1", v1), ("a1", a1)):
        x = np.zeros_like(h) if arr is None else as_float_array(name, arr, ndim=2)
        if x.shape != h.shape:
            raise InvalidInput(f"wrong argument size: `{name}` expected shape {h.shape}, got {x.shape}")
        states.append(np.ascontiguousarray(x))
    v0a, a0a, v1a, a1a = states
    for name, arr, hi, lo in (("v1", v1a, v_max, v_min), ("a1", a1a, a_max, a_min)):
        above, below = arr > hi * (1 + 1e-12), arr < lo * (1 + 1e-12)
        bad = np.argwhere(above | below)
        if bad.size:
            i, k = (int(x) for x in bad[0])
            if not limits.is_asymmetric:
                raise LimitViolation(f"problem {i + 1}: `{name}` of joint {k + 1} = {float(arr[i, k])!r} exceeds its "
                                     f"limit {float(hi[k])!r} — hint: a target state must lie within the limits")
            side, bound = ("above its maximum", hi[k]) if above[i, k] else ("below its minimum", lo[k])
            raise LimitViolation(f"problem {i + 1}: `{name}` of joint {k + 1} = {float(arr[i, k])!r} is {side} "
                                 f"{float(bound)!r} — hint: a target state must lie within the limits")
    lims = [np.ascontiguousarray(x, dtype=np.float64) for x in (v_max, v_min, a_max, a_min, j)]
    kernel = batch_durations_parallel if h.shape[0] >= _PARALLEL_FROM else batch_durations
    out = kernel(np.ascontiguousarray(h), v0a, a0a, v1a, a1a, *lims)
    bad = np.flatnonzero(~np.isfinite(out))
    if bad.size:
        i = int(bad[0])
        blocks = batch_blocks(h[i:i + 1], v0a[i:i + 1], a0a[i:i + 1], v1a[i:i + 1], a1a[i:i + 1], *lims)[0]
        k = int(np.flatnonzero(~np.isfinite(blocks[:, 0]))[0]) if np.any(~np.isfinite(blocks[:, 0])) else 0
        raise LimitViolation(f"problem {i + 1}: no jerk-limited profile of joint {k + 1} reaches its target state "
                             f"(v1={float(v1a[i, k])!r}, a1={float(a1a[i, k])!r}) within the limits {limits!r}")
    return out
