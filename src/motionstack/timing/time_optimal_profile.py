"""Time-optimal velocity-change profiles: the engine behind trapezoidal and double-S motions.

Every rest-to-rest or velocity-to-velocity motion with zero boundary accelerations that is
time-optimal under ``|q̇| ≤ v``, ``|q̈| ≤ a``, ``|q⃛| ≤ j`` has the same shape: change the
velocity from ``v0`` to a *peak* velocity ``vp`` as fast as possible, cruise at ``vp`` for
``Tv ≥ 0``, then change from ``vp`` to ``v1`` as fast as possible (Biagiotti & Melchiorri,
*Trajectory Planning for Automatic Machines and Robots*, §3.4; Ruckig's UDDU/UDUD profiles
with zero boundary accelerations). A fastest velocity change by ``Δ`` lasts

    T(Δ) = a/j + Δ/a        if Δ ≥ a²/j   (acceleration limit reached: 3 segments)
    T(Δ) = 2·√(Δ/j)         otherwise      (triangular acceleration: 2 segments)

and covers ``(v_from + v_to)/2 · T(Δ)`` (its acceleration is symmetric). With ``j = ∞`` this
is the trapezoidal velocity profile. The peak ``vp`` is then a 1-D unknown: the motion lasts
``T(|vp−v0|) + T(|vp−v1|) + Tv`` with ``Tv = (h − D(vp))/vp``. We solve for it in closed form
rest to rest and by bracketing + bisection otherwise, vectorised over any number of
problems (arrays broadcast together), with no Python loop per problem.

Why not a library: Ruckig solves the general problem (non-zero accelerations) per call
from Python at a few µs; the batch form here is ~10–50× cheaper per problem and exact for
the cases motionstack plans. Ruckig is used to cross-check it in the tests and benchmarks.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from ..validation import FloatArray
from .rest_to_rest import rest_to_rest_duration

__all__ = [
    "change_time",
    "change_distance",
    "rest_to_rest_peak",
    "segments_to_coeffs",
    "PieceTable",
    "ProfileSegments",
    "ProfileShape",
    "RestToRestPeak",
    "solve_time_optimal",
    "solve_fixed_duration",
    "achievable_duration",
    "achievable_in",
    "DurationTable",
    "duration_table",
    "peak_nodes",
    "peak_roots",
    "profile_segments",
]

_BISECT_ITER = 56
_GRID = 8  # grid points per velocity sign when bracketing peaks


def change_time(dv: FloatArray, a: FloatArray, j: FloatArray) -> FloatArray:
    """Shortest time, s, to change velocity by ``|dv|`` from and to zero acceleration."""
    dv = np.abs(dv)
    with np.errstate(divide="ignore", invalid="ignore"):
        a_over_j = np.where(np.isinf(j), 0.0, a / j)
        long = a_over_j + dv / a
        short = 2.0 * np.sqrt(dv / j)
    return np.where(dv >= a * a_over_j, long, short)


def change_distance(v_from: FloatArray, v_to: FloatArray, a: FloatArray, j: FloatArray) -> FloatArray:
    """Distance covered by the fastest velocity change from ``v_from`` to ``v_to``."""
    return 0.5 * (v_from + v_to) * change_time(v_to - v_from, a, j)


class RestToRestPeak(NamedTuple):
    """Peak (cruise) velocity ``vp`` (rad/s, ≥ 0) and cruise time ``tv`` (s) of a rest-to-rest profile."""

    vp: FloatArray
    tv: FloatArray


class ProfileSegments(NamedTuple):
    """Seven constant-jerk segments, arrays of shape (..., 7): duration (s) and the start
    position (rad), velocity (rad/s), acceleration (rad/s²) and constant jerk (rad/s³)."""

    durations: FloatArray
    q: FloatArray
    v: FloatArray
    acc: FloatArray
    jerk: FloatArray


class PieceTable(NamedTuple):
    """Breakpoints (..., K + 1), s, and ascending local coefficients (..., K, w) of polynomial pieces."""

    breaks: FloatArray
    coeffs: FloatArray


def rest_to_rest_peak(h: FloatArray, v: FloatArray, a: FloatArray, j: FloatArray) -> RestToRestPeak:
    """Peak velocity and cruise time of the time-optimal rest-to-rest motion over ``|h|``.

    Closed form: with cruise iff ``v·T(v) ≤ |h|``; otherwise ``vp·T(vp) = |h|`` solved for
    the acceleration-limited branch (a quadratic) or the jerk-limited one (``vp^{3/2}``).
    Returns ``(vp, Tv)`` with ``vp ≥ 0``.
    """
    d = np.abs(h)
    with np.errstate(divide="ignore", invalid="ignore"):
        a_over_j = np.where(np.isinf(j), 0.0, a / j)
        d_full = v * change_time(v, a, j)
        cruise = d_full <= d
        tv = np.where(cruise, (d - d_full) / v, 0.0)
        # acceleration-limited: vp²/a + vp·a/j = d
        vp_acc = 0.5 * a * (-a_over_j + np.sqrt(a_over_j * a_over_j + 4.0 * d / a))
        # jerk-limited (no acceleration plateau): 2·vp^{3/2}/√j = d
        vp_jerk = np.cbrt(0.25 * d * d * j)
        vp_free = np.where(d >= 2.0 * a * a_over_j * a_over_j, vp_acc, vp_jerk)
    vp = np.where(cruise, v, np.where(d > 0.0, vp_free, 0.0))
    return RestToRestPeak(vp, tv)


@dataclass(frozen=True, slots=True)
class ProfileShape:
    """The solved shape of a peak-velocity profile (all arrays broadcast together).

    ``vp`` is the signed peak (cruise) velocity and ``tv`` the cruise time, s; the two
    velocity changes last ``change_time(vp − v0)`` and ``change_time(v1 − vp)``.
    """

    vp: FloatArray
    tv: FloatArray
    duration: FloatArray


def _signed_grid() -> FloatArray:
    """Peak-velocity grid in units of the limit: both signs, geometric then quadratic near 0."""
    g = np.unique(np.concatenate([np.geomspace(1e-9, 1e-2, 8), np.linspace(0.0, 1.0, _GRID + 1)[1:] ** 2]))
    return np.concatenate([-g[::-1], g])


def _duration_for_peak(h: FloatArray, v0: FloatArray, v1: FloatArray, vp: FloatArray, a: FloatArray,
                       j: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Duration and cruise time of the profile through peak ``vp`` (nan where Tv < 0)."""
    ta = change_time(vp - v0, a, j)
    td = change_time(v1 - vp, a, j)
    dist = 0.5 * (v0 + vp) * ta + 0.5 * (vp + v1) * td
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        tv = (h - dist) / vp
        return ta + td + tv, tv, ta + td, dist


def _peak_roots(h: FloatArray, v0: FloatArray, v1: FloatArray, a: FloatArray, j: FloatArray,
                v: FloatArray) -> FloatArray:
    """Peaks with zero cruise (``D(vp) = h``), as (..., R) arrays (nan where absent).

    ``D`` is continuous in ``vp``; we bracket sign changes of ``D − h`` on a grid over
    ``[−v, v]`` that includes the kinks of ``D`` and bisect every bracket at once.
    """
    shape = np.broadcast(h, v0, v1, a, j, v).shape
    h, v0, v1, a, j, v = (np.broadcast_to(x, shape)[..., None] for x in (h, v0, v1, a, j, v))
    g = _signed_grid()
    with np.errstate(invalid="ignore"):
        thr = np.where(np.isinf(j), 0.0, a * a / j)
    kinks = np.concatenate([v0, v1, v0 + thr, v0 - thr, v1 + thr, v1 - thr], axis=-1)
    kinks = np.clip(kinks, -v, v)
    nodes = np.sort(np.concatenate([g * v, kinks], axis=-1), axis=-1)
    f = change_distance(v0, nodes, a, j) + change_distance(nodes, v1, a, j) - h
    sign_change = (f[..., :-1] * f[..., 1:] <= 0.0) & (nodes[..., 1:] > nodes[..., :-1])
    lo = nodes[..., :-1]
    hi = nodes[..., 1:]
    flo = f[..., :-1]
    idx = np.nonzero(sign_change)
    lo_b, hi_b, flo_b = lo[idx], hi[idx], flo[idx]
    hb, v0b, v1b, ab, jb = (x[..., 0][idx[:-1]] for x in (h, v0, v1, a, j))
    for _ in range(_BISECT_ITER):
        mid = 0.5 * (lo_b + hi_b)
        fm = change_distance(v0b, mid, ab, jb) + change_distance(mid, v1b, ab, jb) - hb
        left = (fm * flo_b) <= 0.0
        hi_b = np.where(left, mid, hi_b)
        lo_b = np.where(left, lo_b, mid)
        flo_b = np.where(left, flo_b, fm)
    # Keep the best of the final bracket's ends and middle: where a root sits exactly on a
    # kink (vp = v0 or v1, a zero-length velocity change) the end is exact, while the
    # middle would be off by one ulp — and T(Δ) ~ √Δ turns one ulp into ~1e-8 s.
    mid = 0.5 * (lo_b + hi_b)
    cands = np.stack([lo_b, hi_b, mid])
    fc = np.abs(change_distance(v0b, cands, ab, jb) + change_distance(cands, v1b, ab, jb) - hb)
    best = np.take_along_axis(cands, np.argmin(fc, axis=0)[None], axis=0)[0]
    roots = np.full(sign_change.shape, np.nan)
    roots[idx] = best
    return roots


def peak_roots(h: ArrayLike, v0: ArrayLike, v1: ArrayLike, v: ArrayLike, a: ArrayLike, j: ArrayLike) -> FloatArray:
    """Zero-cruise peaks (``D(vp) = h``) of each problem, shape (..., R), nan-padded.

    Pass the result to :func:`solve_time_optimal` and :func:`peak_nodes` to compute it once.
    """
    h, v0, v1, v, a, j = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in (h, v0, v1, v, a, j)))
    return _peak_roots(h, v0, v1, a, j, v)


def solve_time_optimal(h: ArrayLike, v0: ArrayLike, v1: ArrayLike, v: ArrayLike, a: ArrayLike, j: ArrayLike, *,
                       roots: FloatArray | None = None) -> ProfileShape:
    """Time-optimal peak-velocity profile for displacement ``h`` from ``v0`` to ``v1``.

    Parameters are arrays broadcast together (any shape): displacement ``h`` (rad),
    boundary velocities ``v0, v1`` with ``|v0|, |v1| ≤ v`` (rad/s), limits ``v, a > 0`` and
    ``j > 0`` (``j = inf`` gives the trapezoidal profile). Inputs are not validated here.
    """
    h, v0, v1, v, a, j = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in (h, v0, v1, v, a, j)))
    rest = np.all(v0 == 0.0) and np.all(v1 == 0.0)
    if rest:
        vp, tv = rest_to_rest_peak(h, v, a, j)
        vp = np.copysign(vp, h)
        return ProfileShape(vp, tv, rest_to_rest_duration(h, v, a, j=j))
    best_t = np.full(h.shape, np.inf)
    best_vp = np.zeros(h.shape)
    best_tv = np.zeros(h.shape)
    # cruising at ±v, or at a boundary velocity (one velocity change only: exact where the
    # zero-cruise root would sit on the √Δ kink of a vanishing velocity change)
    for peak in (v, -v, v0, v1):
        dur, tv, _, _ = _duration_for_peak(h, v0, v1, peak, a, j)
        ok = (peak != 0.0) & (tv >= 0.0) & (dur < best_t)
        best_t = np.where(ok, dur, best_t)
        best_vp = np.where(ok, peak, best_vp)
        best_tv = np.where(ok, tv, best_tv)
    if roots is None:
        roots = _peak_roots(h, v0, v1, a, j, v)
    e = (..., None)
    dur_r = change_time(roots - v0[e], a[e], j[e]) + change_time(v1[e] - roots, a[e], j[e])
    dur_r = np.where(np.isnan(roots), np.inf, dur_r)
    k = np.argmin(dur_r, axis=-1)[..., None]
    dur_c = np.take_along_axis(dur_r, k, axis=-1)[..., 0]
    vp_c = np.take_along_axis(roots, k, axis=-1)[..., 0]
    ok = dur_c < best_t
    best_t = np.where(ok, dur_c, best_t)
    best_vp = np.where(ok, vp_c, best_vp)
    best_tv = np.where(ok, 0.0, best_tv)
    # Zero displacement between equal velocities is a motion of zero length.
    trivial = (h == 0.0) & (v0 == v1) & (v0 == 0.0)
    best_t = np.where(trivial, 0.0, best_t)
    best_vp = np.where(trivial, 0.0, best_vp)
    best_tv = np.where(trivial, 0.0, best_tv)
    return ProfileShape(best_vp, best_tv, best_t)


def peak_nodes(h: ArrayLike, v0: ArrayLike, v1: ArrayLike, v: ArrayLike, a: ArrayLike, j: ArrayLike, *,
               roots: FloatArray | None = None) -> FloatArray:
    """Candidate peaks (…, M) for fixed-duration searches, sorted (inf-padded).

    Both signs, dense near zero, the exact zero-cruise roots, and ``±ε·v`` next to zero
    where the cruise time (and so the duration) grows without bound.
    """
    h, v0, v1, v, a, j = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in (h, v0, v1, v, a, j)))
    grid = _signed_grid()
    if roots is None:
        roots = _peak_roots(h, v0, v1, a, j, v)
    nodes = np.concatenate([grid * v[..., None], roots], axis=-1)
    return np.sort(np.where(np.isnan(nodes), np.inf, nodes), axis=-1)


def _node_durations(h: FloatArray, v0: FloatArray, v1: FloatArray, a: FloatArray, j: FloatArray,
                    nodes: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    e = (..., None)
    dur, tv, _, _ = _duration_for_peak(h[e], v0[e], v1[e], nodes, a[e], j[e])
    valid = np.isfinite(nodes) & (tv >= -1e-12) & np.isfinite(dur)
    pair = valid[..., :-1] & valid[..., 1:] & ((nodes[..., :-1] < 0) == (nodes[..., 1:] < 0))
    return dur, valid, pair


@dataclass(frozen=True, slots=True, eq=False)
class DurationTable:
    """Durations reachable by each problem's peak-velocity profiles, as intervals.

    ``lo[..., m]``–``hi[..., m]`` is the duration range swept between two neighbouring
    candidate peaks of one continuous family (±inf where none), ``single`` the durations
    at the candidate peaks themselves. Independent of the duration asked for, so one
    table serves every iteration of a synchronisation search.
    """

    lo: FloatArray
    hi: FloatArray
    single: FloatArray


def duration_table(h: ArrayLike, v0: ArrayLike, v1: ArrayLike, v: ArrayLike, a: ArrayLike, j: ArrayLike, *,
                   nodes: FloatArray | None = None) -> DurationTable:
    """The :class:`DurationTable` of each problem (arrays broadcast together)."""
    h, v0, v1, v, a, j = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in (h, v0, v1, v, a, j)))
    if nodes is None:
        nodes = peak_nodes(h, v0, v1, v, a, j)
    dur, valid, pair = _node_durations(h, v0, v1, a, j, nodes)
    d0, d1 = dur[..., :-1], dur[..., 1:]
    lo = np.where(pair, np.minimum(d0, d1), np.inf)
    hi = np.where(pair, np.maximum(d0, d1), -np.inf)
    return DurationTable(lo, hi, np.where(valid, dur, np.inf))


def achievable_duration(h: ArrayLike, v0: ArrayLike, v1: ArrayLike, v: ArrayLike, a: ArrayLike, j: ArrayLike,
                        t_min: ArrayLike, *, nodes: FloatArray | None = None,
                        table: DurationTable | None = None) -> FloatArray:
    """Smallest duration ``≥ t_min`` that a peak-velocity profile can last exactly.

    Durations of profiles with non-zero boundary velocities form a union of intervals
    (some durations are *blocked*). Returns an array of the broadcast input shape.
    ``nodes`` (from :func:`peak_nodes`) or ``table`` (from :func:`duration_table`) may be
    passed to reuse them across calls.
    """
    if table is None:
        table = duration_table(h, v0, v1, v, a, j, nodes=nodes)
    return achievable_in(table, t_min)


def achievable_in(table: DurationTable, t_min: ArrayLike) -> FloatArray:
    """Smallest duration ``≥ t_min`` (s) in the achievable durations ``table``, per problem."""
    t_min = np.broadcast_to(np.asarray(t_min, dtype=np.float64), table.single.shape[:-1])
    e = (..., None)
    contains = (table.lo <= t_min[e]) & (table.hi >= t_min[e])
    above = np.where(table.lo > t_min[e], table.lo, np.inf)
    single = np.where(table.single >= t_min[e], table.single, np.inf)
    nxt = np.minimum(np.min(above, axis=-1), np.min(single, axis=-1))
    return np.where(np.any(contains, axis=-1), t_min, nxt)


def solve_fixed_duration(h: ArrayLike, v0: ArrayLike, v1: ArrayLike, v: ArrayLike, a: ArrayLike, j: ArrayLike,
                         duration: ArrayLike, *, nodes: FloatArray | None = None) -> ProfileShape:
    """A peak-velocity profile lasting exactly ``duration`` (≥ the time-optimal one).

    Picks, among the profiles of that duration, the one with the largest peak (the least
    cruise). Rest to rest every duration above the minimum is possible; with boundary
    velocities it must be achievable (see :func:`achievable_duration`). Entries where no
    profile lasts exactly ``duration`` are nan.
    """
    h, v0, v1, v, a, j, duration = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in (h, v0, v1, v, a, j, duration)))
    if nodes is None:
        nodes = peak_nodes(h, v0, v1, v, a, j)
    dur, valid, pair = _node_durations(h, v0, v1, a, j, nodes)
    g = dur - duration[..., None]
    bracket = pair & (g[..., :-1] * g[..., 1:] <= 0.0)
    has = np.any(bracket, axis=-1)
    score = np.where(bracket, np.abs(nodes[..., 1:]) + np.abs(nodes[..., :-1]), -np.inf)
    k = np.argmax(score, axis=-1)[..., None]
    lo = np.take_along_axis(nodes[..., :-1], k, axis=-1)[..., 0]
    hi = np.take_along_axis(nodes[..., 1:], k, axis=-1)[..., 0]
    glo = np.take_along_axis(g[..., :-1], k, axis=-1)[..., 0]
    lo = np.where(has, lo, 0.5)
    hi = np.where(has, hi, 1.0)
    for _ in range(_BISECT_ITER):
        mid = 0.5 * (lo + hi)
        dm, _, _, _ = _duration_for_peak(h, v0, v1, mid, a, j)
        gm = dm - duration
        left = (gm * glo) <= 0.0
        hi = np.where(left, mid, hi)
        lo = np.where(left, lo, mid)
        glo = np.where(left, glo, gm)
    vp = 0.5 * (lo + hi)
    # take the cruise time that makes the duration exact (bisection leaves ~1e-16 s)
    ta = change_time(vp - v0, a, j)
    td = change_time(v1 - vp, a, j)
    tv = np.maximum(duration - ta - td, 0.0)
    vp = np.where(has, vp, np.nan)
    return ProfileShape(vp, tv, np.where(has, ta + td + tv, np.nan))


def profile_segments(q0: ArrayLike, v0: ArrayLike, v1: ArrayLike, vp: ArrayLike, tv: ArrayLike, a: ArrayLike,
                     j: ArrayLike) -> ProfileSegments:
    """Seven constant-jerk segments of a peak-velocity profile (arrays of shape (..., 7)).

    Returns ``(durations, q, v, acc, jerk)``: each segment's duration and its starting
    position, velocity, acceleration and (constant) jerk. With ``j = inf`` the jerk
    segments have zero length and the acceleration steps (trapezoidal profile).
    """
    q0, v0, v1, vp, tv, a, j = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in (q0, v0, v1, vp, tv, a, j)))

    def phase(v_from: FloatArray, v_to: FloatArray) -> tuple[tuple[FloatArray, ...], ...]:
        dv = v_to - v_from
        s = np.sign(dv)
        mag = np.abs(dv)
        with np.errstate(divide="ignore", invalid="ignore"):
            a_over_j = np.where(np.isinf(j), 0.0, a / j)
            plateau = mag >= a * a_over_j
            tj = np.where(plateau, a_over_j, np.sqrt(mag / j))
            tj = np.where(np.isfinite(tj), tj, 0.0)
            tc = np.where(plateau, mag / a - a_over_j, 0.0)
            ap = np.where(plateau, a, j * tj)
            ap = np.where(np.isfinite(ap), ap, a)
        ap = np.where(mag > 0.0, ap, 0.0)
        with np.errstate(invalid="ignore"):  # 0·inf where the trapezoid has no jerk phase
            jerk = np.where(tj > 0.0, s * j, 0.0)
        durs = (tj, np.maximum(tc, 0.0), tj)
        accs = (np.zeros_like(ap), s * ap, s * ap)
        jerks = (jerk, np.zeros_like(jerk), -jerk)
        return durs, accs, jerks

    d1, a1, j1 = phase(v0, vp)
    d2, a2, j2 = phase(vp, v1)
    zero = np.zeros_like(vp)
    durations = np.stack([*d1, tv, *d2], axis=-1)
    acc = np.stack([*a1, zero, *a2], axis=-1)
    jerk = np.stack([*j1, zero, *j2], axis=-1)
    # integrate position and velocity exactly across the segments
    q = np.empty_like(durations)
    v = np.empty_like(durations)
    qk, vk = q0, v0
    for k in range(7):
        q[..., k] = qk
        v[..., k] = vk
        d = durations[..., k]
        ak, jk = acc[..., k], jerk[..., k]
        qk = qk + d * (vk + d * (0.5 * ak + d * jk / 6.0))
        vk = vk + d * (ak + 0.5 * d * jk)
    return ProfileSegments(durations, q, v, acc, jerk)


def segments_to_coeffs(durations: FloatArray, q: FloatArray, v: FloatArray, acc: FloatArray,
                       jerk: FloatArray) -> PieceTable:
    """Breakpoints (..., 8) and ascending cubic coefficients (..., 7, 4) of the segments.

    The breakpoints are the running sums of the durations, rounded so that no piece is
    longer than its segment: a jerk phase of 1e-7 s that ends at t ≈ 10 s would otherwise
    gain up to half an ulp of 10 s (≈ 1e-15 s, a relative 1e-8 of the phase), and its
    acceleration ``j·length`` would overshoot the limit by that much.
    """
    breaks = np.zeros(durations.shape[:-1] + (durations.shape[-1] + 1,))
    for k in range(durations.shape[-1]):  # a loop over the 7 segments, never over problems
        start, d = breaks[..., k], durations[..., k]
        end = start + d
        end = np.where(end - start > d, np.nextafter(end, -np.inf), end)
        breaks[..., k + 1] = np.maximum(end, start)
    coeffs = np.stack([q, v, 0.5 * acc, jerk / 6.0], axis=-1)
    return PieceTable(breaks, coeffs)
