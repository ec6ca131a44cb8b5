"""Overlapping trapezoidal velocity profiles (TVP) through via points.

[Rocco, p. 82] (after Siciliano et al., *Robotics*, §4.2.2). A chain of rest-to-rest
trapezoidal moves would stop at every via point; instead each next move starts before the
previous one ends, and the velocities add up (superposition): during the overlap one
profile ramps down while the next ramps up, so the robot does not stop, and it passes
near, not through, the via points. Every move is a symmetric trapezoid, synchronised over
the joints (one duration ``D_k`` and one ramp time ``τ_k`` per move, [Niku, §5.4]).

Timing:

* **times given** — one ramp time ``τ`` for all moves; the overlap at via point ``k`` is
  ``τ`` long and centred on ``t_k``, so move ``k`` runs from ``t_k − τ/2`` to
  ``t_{k+1} + τ/2`` (from 0 for the first, to ``t_n`` for the last) and the whole motion
  keeps the given duration. ``τ`` is the option ``accel_time``, or the smallest ramp that
  keeps every joint within its ``acceleration``, or by default half the longest ramp the
  times allow.
* **times from limits** — each move is the fastest synchronised trapezoid under the
  velocity and acceleration limits, and the next move starts ``min(τ_k, τ_{k+1})``
  before the previous ends (when the previous starts slowing down). Where a joint keeps
  its direction, the overlapping ramps partly cancel and stay within its limit; where it
  reverses, they add up, so the two moves around that via point plan that joint with half
  its acceleration limit each — the sum stays within the limit and no joint stops.
"""

from __future__ import annotations

import numpy as np

from ..errors import InvalidInput, LimitViolation
from ..limits import JointLimits
from ..timing import PiecewisePolynomial, rest_to_rest_duration
from ..validation import FloatArray
from .knots import Knots

__all__ = ["superpose_trapezoids", "max_accel_time", "overlap_accelerations", "tvp_given_times", "tvp_from_limits"]

_RTOL = 1e-9


def superpose_trapezoids(
    q0: FloatArray, h: FloatArray, start: FloatArray, duration: FloatArray, ramp: FloatArray
) -> PiecewisePolynomial:
    """Sum of symmetric trapezoidal moves, as one piecewise quadratic per joint.

    Parameters
    ----------
    q0 : ndarray, shape (dof,)
        Start position, rad.
    h : ndarray, shape (K, dof)
        Displacement of each move, rad.
    start, duration, ramp : ndarray, shape (K,)
        Start time, duration ``D_k`` and ramp (acceleration) time ``τ_k ≤ D_k/2`` of each
        move, s; starts and ends non-decreasing, at most two moves active at once.

    Returns
    -------
    PiecewisePolynomial
        Breakpoints at every ramp start and end; on each piece the position is ``q0`` plus
        the finished displacements plus the active moves' partial ones.
    """
    end = start + duration
    points = np.concatenate([start, start + ramp, end - ramp, end])
    breaks = np.sort(points)
    breaks = np.clip(breaks, 0.0, float(end[-1]))
    x = breaks[:-1]
    mid = 0.5 * (breaks[:-1] + breaks[1:])
    first = np.searchsorted(end, mid, side="right")
    last = np.searchsorted(start, mid, side="right")
    done = np.vstack([np.zeros((1, h.shape[1])), np.cumsum(h, axis=0)])
    c0 = q0 + done[np.minimum(first, h.shape[0])]
    c1 = np.zeros_like(c0)
    c2 = np.zeros_like(c0)
    cruise = h / (duration - ramp)[:, None]
    acc = cruise / ramp[:, None]
    width = int(np.max(last - first)) if last.size else 0
    for slot in range(width):  # at most two moves overlap: a loop over slots, not samples
        k = first + slot
        live = k < last
        kk = np.where(live, k, 0)
        xl = (x - start[kk])[:, None]
        tau, big_d = ramp[kk][:, None], duration[kk][:, None]
        v, a, hk = cruise[kk], acc[kk], h[kk]
        y = big_d - xl
        # phases by absolute time, against the same sums the breakpoints were made of
        up = (mid < (start + ramp)[kk])[:, None]
        down = (mid > (end - ramp)[kk])[:, None]
        p = np.where(up, 0.5 * a * xl * xl, np.where(down, hk - 0.5 * a * y * y, v * (xl - 0.5 * tau)))
        vel = np.where(up, a * xl, np.where(down, a * y, v))
        ac = np.where(up, a, np.where(down, -a, 0.0))
        mask = live[:, None]
        c0 += np.where(mask, p, 0.0)
        c1 += np.where(mask, vel, 0.0)
        c2 += np.where(mask, 0.5 * ac, 0.0)
    coeffs = np.stack([c0.T, c1.T, c2.T], axis=-1)
    return PiecewisePolynomial(breaks, coeffs)


def _given_times_layout(t: FloatArray, tau: float) -> tuple[FloatArray, FloatArray]:
    """Start times and durations of the moves for one ramp time ``tau`` (times given)."""
    n = t.shape[0]
    start = np.concatenate([[0.0], t[1:-1] - 0.5 * tau]) if n > 2 else np.zeros(1)
    end = np.concatenate([t[1:-1] + 0.5 * tau, [t[-1]]]) if n > 2 else t[-1:].copy()
    return start, end - start


def max_accel_time(t: FloatArray) -> float:
    """Longest common ramp time the knot times allow (every move ``D_k ≥ 2τ``), s."""
    big_t = np.diff(t)
    if big_t.shape[0] == 1:
        return 0.5 * float(big_t[0])
    bounds = [2.0 * big_t[0] / 3.0, 2.0 * big_t[-1] / 3.0]
    if big_t.shape[0] > 2:
        bounds.append(float(np.min(big_t[1:-1])))
    return float(min(bounds))


def overlap_accelerations(t: FloatArray, q: FloatArray, tau: float) -> FloatArray:
    """Largest acceleration per joint of the superposition for ramp time ``tau``, rad/s².

    The first and last ramps accelerate at ``V/τ``; in the overlap around via point ``k``
    the ramps add up to ``(V_k − V_{k−1})/τ``.
    """
    start, duration = _given_times_layout(t, tau)
    v = np.diff(q, axis=0) / (duration - tau)[:, None]
    steps = np.vstack([v[:1], np.diff(v, axis=0), -v[-1:]])
    return np.max(np.abs(steps), axis=0) / tau


def tvp_given_times(
    knots: Knots, *, accel_time: float | None = None, acceleration: FloatArray | None = None
) -> tuple[PiecewisePolynomial, dict[str, object]]:
    """Overlapping trapezoids through (near) knots at the given times.

    Parameters
    ----------
    knots : Knots
        Knot times (s) and points (rad).
    accel_time : float, optional
        The common ramp time ``τ``, s, ``0 < τ ≤`` :func:`max_accel_time`.
    acceleration : ndarray, shape (dof,), optional
        Acceleration bound per joint (rad/s²): ``τ`` is the smallest ramp meeting it.

    Raises
    ------
    InvalidInput
        ``accel_time`` longer than the knot times allow.
    LimitViolation
        No ramp time keeps the acceleration within ``acceleration``.
    """
    t, q = knots.t, knots.q
    tau_max = max_accel_time(t)
    if accel_time is not None:
        if accel_time > tau_max * (1.0 + _RTOL):
            raise InvalidInput(
                f"tvp: `accel_time` = {accel_time!r} s is longer than these knot times allow "
                f"({tau_max:.6g} s: each move must last at least twice its ramp) — hint: use a "
                "shorter `accel_time` or longer segments"
            )
        tau = min(accel_time, tau_max)
    elif acceleration is not None:
        ratio_at_max = overlap_accelerations(t, q, tau_max) / acceleration
        if np.any(ratio_at_max > 1.0 + _RTOL):
            j = int(np.argmax(ratio_at_max))
            raise LimitViolation(
                f"tvp: joint {j + 1} needs acceleration {float(ratio_at_max[j] * acceleration[j]):.6g} "
                f"even with the longest ramp these times allow ({tau_max:.6g} s), above its bound "
                f"{float(acceleration[j]):.6g} — hint: lengthen the segments or omit `times`"
            )
        lo, hi = 0.0, tau_max
        for _ in range(64):
            mid = 0.5 * (lo + hi)
            if np.all(overlap_accelerations(t, q, mid) <= acceleration):
                hi = mid
            else:
                lo = mid
        tau = hi
    else:
        tau = 0.5 * tau_max
    start, duration = _given_times_layout(t, tau)
    ramp = np.full(start.shape, tau)
    pp = superpose_trapezoids(q[0], np.diff(q, axis=0), start, duration, ramp)
    return pp, {"accel_time": tau, "starts": start, "durations": duration}


def _synchronised_moves(h: FloatArray, v: FloatArray, a: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Fastest synchronised trapezoid per move: durations ``D_k`` and ramp times ``τ_k``.

    ``v`` (dof,) and ``a`` (K, dof) are the velocity and acceleration bounds (per move).
    """
    ah = np.abs(h)
    big_d = np.max(rest_to_rest_duration(ah, v, a), axis=1)

    def window(d: FloatArray) -> tuple[FloatArray, FloatArray]:
        dd = d[:, None]
        disc = np.maximum(dd * dd - 4.0 * ah / a, 0.0)
        lo = np.max(0.5 * (dd - np.sqrt(disc)), axis=1)
        hi = np.min(np.minimum(dd - ah / v, 0.5 * dd), axis=1)
        return lo, hi

    lo_tau, hi_tau = window(big_d)
    bad = lo_tau > hi_tau * (1.0 + _RTOL)
    if bad.any():  # another joint's limits need a longer move: bisect on D
        d_lo, d_hi = big_d.copy(), big_d.copy()
        for _ in range(200):
            lo_tau, hi_tau = window(d_hi)
            grow = lo_tau > hi_tau * (1.0 + _RTOL)
            if not grow.any():
                break
            d_hi = np.where(grow, 2.0 * d_hi, d_hi)
        for _ in range(64):
            mid = 0.5 * (d_lo + d_hi)
            lo_tau, hi_tau = window(mid)
            ok = lo_tau <= hi_tau * (1.0 + _RTOL)
            d_hi = np.where(ok & bad, mid, d_hi)
            d_lo = np.where(ok | ~bad, d_lo, mid)
        big_d = np.where(bad, d_hi, big_d)
        lo_tau, _ = window(big_d)
    return big_d, lo_tau


def tvp_from_limits(q: FloatArray, limits: JointLimits) -> tuple[PiecewisePolynomial, FloatArray, dict[str, object]]:
    """Overlapping fastest synchronised trapezoids under ``limits``; knot passage times.

    Returns
    -------
    (PiecewisePolynomial, ndarray, dict)
        The trajectory, the knot times (s; via times are the centres of the overlaps)
        and details (``starts``, ``durations``, ``ramp_times``, ``overlaps``).
    """
    h = np.diff(q, axis=0)
    a = np.broadcast_to(limits.acceleration, h.shape).copy()
    reverse = np.sign(h[:-1]) * np.sign(h[1:]) < 0.0  # (K − 1, dof): joint turns at a via
    a[:-1] = np.where(reverse, 0.5 * a[:-1], a[:-1])
    a[1:] = np.where(reverse, 0.5 * limits.acceleration, a[1:])
    big_d, tau = _synchronised_moves(h, limits.velocity, a)
    still = np.flatnonzero(big_d <= 0.0)
    if still.size:
        k = int(still[0])
        raise InvalidInput(
            f"`points` rows {k} and {k + 1} are equal, so move {k} has no motion and the limits "
            "give it no duration — hint: remove the repeated knot, or give `times`"
        )
    vel = h / (big_d - tau)[:, None]
    acc = vel / tau[:, None]
    overlap = np.minimum(tau[:-1], tau[1:])
    summed = np.abs(acc[1:] - acc[:-1])  # both ramps active in the overlap
    clash = np.any(summed > limits.acceleration * (1.0 + _RTOL), axis=1)
    overlap = np.where(clash, 0.0, overlap)  # safety net; the halved budgets prevent it
    start = np.concatenate([[0.0], np.cumsum(big_d[:-1] - overlap)])
    # A move no longer than its two overlaps (a triangle between two via points) ends
    # exactly when the move after next starts; rounding of the running sum must not let
    # those two overlap by an ulp (three moves active: the accelerations would add up).
    for _ in range(start.shape[0]):
        end = start + big_d
        snapped = start.copy()
        snapped[2:] = np.maximum(start[2:], end[:-2])
        if np.array_equal(snapped, start):
            break
        start = snapped
    end = start + big_d
    pp = superpose_trapezoids(q[0], h, start, big_d, tau)
    t = np.concatenate([[0.0], end[:-1] - 0.5 * overlap, end[-1:]])
    return pp, t, {"starts": start, "durations": big_d, "ramp_times": tau, "overlaps": overlap}
