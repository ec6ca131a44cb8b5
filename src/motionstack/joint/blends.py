"""Linear segments with parabolic blends (LSPB) through via points.

[Rocco, p. 81], [Niku, §5.5.4] (after Craig, *Introduction to Robotics*, §7.3). Straight segments
join the knots; around each via point a parabola of constant acceleration ``±a_j`` blends
one slope into the next, centred on the via time. The path passes *near*, not through,
the via points: at the via time the position differs by ``a·w²/8`` (``w`` the blend
width). Per joint ``j``, with durations ``T_k`` and displacements ``h_k``:

* first segment: blend from rest, ``w_1 = T_1 − √(T_1² − 2|h_1|/a)``,
  slope ``V_1 = h_1/(T_1 − w_1/2)``;
* last segment likewise, ending at rest: ``w_n = T − √(T² − 2|h|/a)``, ``V = h/(T − w_n/2)``;
* inner segments: slope ``V_k = h_k/T_k``; blend at knot ``k``: ``w_k = |V_k − V_{k−1}|/a``;
* each straight part lasts ``T_k − w_k/2 − w_{k+1}/2`` (the whole end blends count at the
  first and last segment) and must not be negative — else the acceleration is too low.

With two knots it is the symmetric trapezoid, ``w = (T − √(T² − 4|h|/a))/2``.

**Exact via points** ([Niku, Fig. 5.9]): to pass *through* a via point ``B``, two pseudo via
points ``D`` and ``E`` are placed on a straight line through ``B`` at ``t_B ∓ δ``
(``δ`` a quarter of the shorter adjacent segment), with the line's slope from the sign
rule of [Rocco, p. 69] (the mean of the adjacent slopes, or 0 where the motion reverses).
The LSPB through the augmented knots then has ``B`` on the straight part between the
blends at ``D`` and ``E``, provided those blends are at most ``2δ`` wide.
"""

from __future__ import annotations

import numpy as np

from ..errors import LimitViolation
from ..timing import PiecewisePolynomial
from ..validation import FloatArray
from .cubic import heuristic_velocities
from .knots import Knots

__all__ = [
    "DEFAULT_ACCEL_FACTOR",
    "default_blend_acceleration",
    "exact_via_knots",
    "lspb",
    "lspb_widths",
    "minimum_blend_acceleration",
]

#: Default blend acceleration, as a multiple of the smallest one for which the blends fit.
DEFAULT_ACCEL_FACTOR = 2.0
_FIT_RTOL = 1e-12  # s (relative to the segment), slack on "blends fit in the segment"


def lspb_widths(t: FloatArray, q: FloatArray, accel: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Blend widths (n, dof), segment slopes (n − 1, dof) and straight durations (n − 1, dof).

    Infeasible timings show as NaN widths (square root of a negative number) or negative
    straight durations; nothing is raised here.
    """
    big_t = np.diff(t)[:, None]
    h = np.diff(q, axis=0)
    n = q.shape[0]
    ah = np.abs(h)
    w = np.empty_like(q)
    with np.errstate(invalid="ignore", divide="ignore"):
        if n == 2:
            wb = 0.5 * (big_t[0] - np.sqrt(big_t[0] ** 2 - 4.0 * ah[0] / accel))
            w[0] = w[1] = wb
            slope = h / (big_t - wb)
        else:
            w[0] = big_t[0] - np.sqrt(big_t[0] ** 2 - 2.0 * ah[0] / accel)
            w[-1] = big_t[-1] - np.sqrt(big_t[-1] ** 2 - 2.0 * ah[-1] / accel)
            slope = h / big_t
            slope[0] = h[0] / (big_t[0] - 0.5 * w[0])
            slope[-1] = h[-1] / (big_t[-1] - 0.5 * w[-1])
            w[1:-1] = np.abs(np.diff(slope, axis=0)) / accel
    first = np.full((n - 1, 1), 0.5)
    last = np.full((n - 1, 1), 0.5)
    first[0] = 1.0
    last[-1] = 1.0
    straight = big_t - first * w[:-1] - last * w[1:]
    return w, slope, straight


def _feasible(t: FloatArray, q: FloatArray, accel: FloatArray, delta: FloatArray | None) -> FloatArray:
    """Per joint: do the blends fit (and, for exact vias, leave each via on a line)?"""
    w, _, straight = lspb_widths(t, q, accel)
    tol = _FIT_RTOL * float(t[-1])
    ok = np.all(np.isfinite(w), axis=0) & np.all(straight >= -tol, axis=0)
    if delta is not None:
        ok &= _via_clear(w, delta, tol)
    return ok


def _via_clear(w: FloatArray, delta: FloatArray, tol: float) -> FloatArray:
    """Exact-via check on augmented knots: blends at D (odd rows) and E stay within 2δ."""
    d_rows = w[1:-1:2]
    e_rows = w[2:-1:2]
    lim = 2.0 * delta[:, None] + tol
    return np.all(d_rows <= lim, axis=0) & np.all(e_rows <= lim, axis=0)


def minimum_blend_acceleration(t: FloatArray, q: FloatArray, *, delta: FloatArray | None = None) -> FloatArray:
    """Smallest acceleration per joint (rad/s²) for which every blend fits, shape (dof,).

    Found by bisection on the feasibility of :func:`lspb_widths` (monotone in the
    acceleration: a stronger blend is a shorter one). A joint that does not move needs 0.
    """
    big_t = np.diff(t)[:, None]
    h = np.abs(np.diff(q, axis=0))
    moving = np.any(h > 0.0, axis=0)
    hi = np.max(4.0 * h / big_t**2, axis=0)
    hi = np.where(moving, hi, 1.0)
    for _ in range(200):
        ok = _feasible(t, q, hi, delta) | ~moving
        if ok.all():
            break
        hi = np.where(ok, hi, 2.0 * hi)
    lo = np.zeros_like(hi)
    for _ in range(64):
        mid = 0.5 * (lo + hi)
        ok = _feasible(t, q, np.where(moving, mid, 1.0), delta)
        hi = np.where(ok, mid, hi)
        lo = np.where(ok, lo, mid)
    return np.where(moving, hi, 0.0)


def default_blend_acceleration(knots: Knots, *, exact_via: bool = False) -> FloatArray:
    """Default blend acceleration per joint: :data:`DEFAULT_ACCEL_FACTOR` × the smallest that fits.

    A joint that does not move gets 1 (its blends have zero width anyway).
    """
    t, q, delta = knots.t, knots.q, None
    if exact_via and q.shape[0] > 2:
        t, q, delta = exact_via_knots(t, q)
    need = minimum_blend_acceleration(t, q, delta=delta)
    return np.where(need > 0.0, DEFAULT_ACCEL_FACTOR * need, 1.0)


def exact_via_knots(t: FloatArray, q: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Augmented knots with pseudo via points D, E around each via point ([Niku, Fig. 5.9]).

    Returns
    -------
    (t_aug, q_aug, delta)
        Times (2n − 2,), points (2n − 2, dof) and the offsets ``δ_k`` (n − 2,), s.
    """
    n = q.shape[0]
    if n < 3:
        return t, q, np.zeros(0)
    big_t = np.diff(t)
    delta = 0.25 * np.minimum(big_t[:-1], big_t[1:])
    slope = heuristic_velocities(t, q)[1:-1]
    m = 2 * n - 2
    t_aug = np.empty(m)
    q_aug = np.empty((m, q.shape[1]))
    t_aug[0], t_aug[-1] = t[0], t[-1]
    q_aug[0], q_aug[-1] = q[0], q[-1]
    t_aug[1:-1:2] = t[1:-1] - delta
    t_aug[2:-1:2] = t[1:-1] + delta
    q_aug[1:-1:2] = q[1:-1] - slope * delta[:, None]
    q_aug[2:-1:2] = q[1:-1] + slope * delta[:, None]
    return t_aug, q_aug, delta


def lspb(knots: Knots, accel: FloatArray, *, exact_via: bool = False) -> tuple[PiecewisePolynomial, dict[str, FloatArray]]:
    """The LSPB through (near) the knots with blend acceleration ``accel`` per joint.

    Parameters
    ----------
    knots : Knots
        Knot times (s) and points (rad), ``n ≥ 2``.
    accel : ndarray, shape (dof,)
        Blend acceleration magnitude per joint, rad/s², > 0.
    exact_via : bool
        Pass exactly through the via points ([Niku, Fig. 5.9] pseudo via points).

    Returns
    -------
    (PiecewisePolynomial, dict)
        ``2m − 1`` quadratic pieces per joint (``m`` the number of knots used, with the
        pseudo via points), and details: ``blend_widths`` (m, dof) s, ``slopes``
        (m − 1, dof) rad/s, and for ``exact_via`` the pseudo knots ``pseudo_times``,
        ``pseudo_points``.

    Raises
    ------
    LimitViolation
        The blends do not fit at these knot times with this acceleration (naming the
        joint, the segment and the smallest acceleration that fits).
    """
    t, q = knots.t, knots.q
    delta = None
    info: dict[str, FloatArray] = {}
    if exact_via and q.shape[0] > 2:
        t, q, delta = exact_via_knots(t, q)
        info["pseudo_times"], info["pseudo_points"] = t, q
    w, slope, straight = lspb_widths(t, q, accel)
    tol = _FIT_RTOL * float(t[-1])
    ok = np.all(np.isfinite(w), axis=0) & np.all(straight >= -tol, axis=0)
    clear = ok if delta is None else ok & _via_clear(w, delta, tol)
    if not clear.all():
        j = int(np.flatnonzero(~clear)[0])
        need = minimum_blend_acceleration(t, q[:, j : j + 1], delta=delta)[0]
        where = ""
        if not ok[j]:
            bad = ~np.isfinite(w[:, j])
            seg = int(np.flatnonzero(bad)[0]) if bad.any() else int(np.argmin(straight[:, j]))
            seg = min(seg, q.shape[0] - 2)
            where = f" in segment {seg}"
            if delta is not None:
                where += " of the knots with pseudo via points"
        else:
            where = " around a via point (it would not lie on a straight part)"
        raise LimitViolation(
            f"lspb: the parabolic blends of joint {j + 1} do not fit{where} with acceleration "
            f"{float(accel[j]):.6g}; these knot times need at least {need:.6g} — hint: raise "
            f"`acceleration[{j}]` or lengthen the segments"
        )
    w = np.where(np.isfinite(w), w, 0.0)
    n, dof = q.shape
    # Blend k spans [t_k − c_k w_k, t_k − c_k w_k + w_k], c = 0 first, 1 last, ½ inside.
    c = np.full((n, 1), 0.5)
    c[0], c[-1] = 0.0, 1.0
    start = t[:, None] - c * w
    end = start + w
    breaks = np.empty((dof, 2 * n))
    breaks[:, 0::2] = start.T
    breaks[:, 1::2] = end.T
    breaks[:, 0], breaks[:, -1] = 0.0, t[-1]
    breaks = np.minimum(np.maximum.accumulate(breaks, axis=1), t[-1])  # rounding only
    # Straight line k passes through q_k at t_k (the first through q_1 at w_1/2).
    anchor = t[:-1, None] + np.where(np.arange(n - 1)[:, None] == 0, 0.5 * w[:1], 0.0)

    def line(k: slice, at: FloatArray) -> FloatArray:
        return q[:-1][k] + slope[k] * (at - anchor[k])

    v_in = np.vstack([np.zeros((1, dof)), slope])
    v_out = np.vstack([slope, np.zeros((1, dof))])
    # Every blend changes the velocity by exactly ``accel·w`` (w = |Δv|/a inside; the end
    # blends' quadratic gives the same), so its acceleration is ±accel — not (Δv)/w,
    # which loses digits to cancellation for narrow blends.
    acc = np.where(w > 0.0, np.sign(v_out - v_in) * np.broadcast_to(accel, (dof,)), 0.0)
    blend_q = np.empty((n, dof))
    blend_q[0] = q[0]
    blend_q[1:] = line(slice(None), start[1:])
    line_q = line(slice(None), end[:-1])
    coeffs = np.zeros((dof, 2 * n - 1, 3))
    coeffs[:, 0::2, 0] = blend_q.T
    coeffs[:, 0::2, 1] = v_in.T
    coeffs[:, 0::2, 2] = 0.5 * acc.T
    coeffs[:, 1::2, 0] = line_q.T
    coeffs[:, 1::2, 1] = slope.T
    info.update(blend_widths=w, slopes=slope)
    return PiecewisePolynomial(breaks, coeffs), info
