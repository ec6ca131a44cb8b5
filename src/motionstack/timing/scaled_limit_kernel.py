"""Compiled reduced-limit profile: one axis lasting exactly a given duration (state to state).

Every time-optimal or extremal profile under a *reduced* jerk (then acceleration) limit
is a valid profile under the real limits (its brake, if any, only moves the state inside
them). As the limit is reduced, each branch of extremal durations moves continuously —
the fastest grows, and the slower ones (the ends of the blocked intervals) move until two
branches meet and vanish — so together they sweep the durations that the cruise family
(:mod:`.cruise_kernel`) misses: acceleration plateaus below the limit, double-hump
accelerations, and the durations just below a blocked interval.

We walk a grid of reductions from the mildest, with the sorted distinct extremal durations
at each, and bracket ``duration`` on a branch: regula falsi where the same branches are
present at both ends of the bracket, bisection where some appear or vanish (a vanished
branch counts as ``+inf`` for the fastest and ``−inf`` for the others, its neighbour's
side, so such a bracket may also end at a fold). A result is kept only if it lasts the
duration (to 1e-12 s per second of it).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..validation import FloatArray
from .state_profiles import MAX_PROFILES, distinct_durations
from .state_sync import axis_solution

__all__ = ["BRANCHES", "GRID", "scaled_limit_kernel"]

_BISECT = 100
BRANCHES = 4  # extremal-duration branches followed (the fastest and three slower ones)
GRID = 48  # reduction factors per family


@njit(cache=True, error_model="numpy")
def _branches(s: float, jerk: bool, pd: float, v0: float, a0: float, vf: float, af: float, v_max: float,
              v_min: float, a_max: float, a_min: float, j: float, brake: FloatArray, out_t: FloatArray,
              out_j: FloatArray, out_dir: FloatArray, block: FloatArray, ws: FloatArray, dur: FloatArray,
              idx: np.ndarray) -> int:
    """Sorted distinct durations (brake included) of the extremal profiles with the jerk (or
    acceleration) limit scaled by ``s`` into ``dur``/``idx`` (profile rows); returns their count."""
    jj = j * s if jerk else j
    am, an = (a_max, a_min) if jerk else (a_max * s, a_min * s)
    n, best = axis_solution(pd, v0, a0, vf, af, v_max, v_min, am, an, jj, brake, out_t, out_j, out_dir, block, ws)
    if best < 0:
        return 0
    tb = brake[0] + brake[2]
    m = distinct_durations(out_t, n, ws)
    for q in range(m):
        dur[q] = ws[q] + tb
        idx[q] = int(ws[MAX_PROFILES + q])
    return m


@njit(cache=True, error_model="numpy")
def _gap(r: int, m: int, dur: FloatArray, duration: float) -> float:
    """Branch ``r``'s duration minus ``duration``; a vanished branch: +inf (fastest), −inf (others)."""
    if r < m:
        return dur[r] - duration
    return np.inf if r == 0 else -np.inf


@njit(cache=True, error_model="numpy")
def _solve_branch(lo: float, hi: float, glo: float, ghi: float, m_lo: int, m_hi: int, r: int, jerk: bool,
                  pd: float, v0: float, a0: float, vf: float, af: float, duration: float, v_max: float, v_min: float,
                  a_max: float, a_min: float, j: float, seg_t: FloatArray, seg_j: FloatArray, brake: FloatArray,
                  out_t: FloatArray, out_j: FloatArray, out_dir: FloatArray, block: FloatArray, ws: FloatArray,
                  dur: FloatArray, idx: np.ndarray) -> bool:
    """Find the reduction in ``[lo, hi]`` (gaps ``glo``, ``ghi`` of opposite signs) at which
    branch ``r`` lasts ``duration``; write the nine segments and return True if found (False:
    the bracket ended at a fold).

    ``m_lo``/``m_hi``: the number of branches at the ends. While they differ (a fold or a
    branch's birth inside), bisection, which may close in on the fold (then stopped early);
    once the same branches are at both ends, Illinois regula falsi, a few steps, since a
    branch's duration is smooth in the reduction.
    """
    tol = 1e-12 * max(duration, 1.0)
    side = 0
    for _ in range(_BISECT):
        smooth = m_lo == m_hi
        mid = 0.5 * (lo + hi)
        if smooth and ghi != glo:
            mid = (lo * ghi - hi * glo) / (ghi - glo)
            if not lo < mid < hi:
                mid = 0.5 * (lo + hi)
        m = _branches(mid, jerk, pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, brake, out_t, out_j, out_dir,
                      block, ws, dur, idx)
        gm = _gap(r, m, dur, duration)
        if r < m and abs(gm) <= tol:
            best = idx[r]
            seg_t[0], seg_t[1] = brake[0], brake[2]
            seg_j[0], seg_j[1] = brake[1], 0.0
            for q in range(7):
                seg_t[2 + q] = out_t[best, q]
                seg_j[2 + q] = out_j[best, q]
            return True
        if smooth and r >= m:
            return False  # a branch vanished inside: not the bracket it looked like
        if gm * glo <= 0.0:
            hi, ghi, m_hi = mid, gm, m
            if side == -1 and smooth:
                glo *= 0.5  # Illinois: halve the stale end's weight
            side = -1
        else:
            lo, glo, m_lo = mid, gm, m
            if side == 1 and smooth:
                ghi *= 0.5
            side = 1
        if hi - lo <= 1e-16 * hi:
            break
        if m_lo != m_hi and hi - lo <= 1e-7 * hi and not abs(gm) <= 1e-6 * max(duration, 1.0):
            break  # closing in on a fold, not a root
    return False


@njit(cache=True, error_model="numpy")
def _plausible(g: FloatArray, i: int, r: int) -> bool:
    """Whether branch ``r`` may cross zero between grid rows ``i`` and ``i + 1`` where branches
    meet at a fold: two branches that meet approach each other, so a branch whose slower
    (faster) neighbour is on its own side of zero at the row where both exist is unlikely
    to reach zero before the fold. An ordering hint only: every bracket is still tried."""
    k = i if np.isfinite(g[i, r]) else i + 1
    x = g[k, r]
    if r >= 1 and np.isfinite(g[k, r - 1]) and x > 0.0 and g[k, r - 1] > 0.0:
        return False
    if r + 1 < g.shape[1] and np.isfinite(g[k, r + 1]) and x < 0.0 and g[k, r + 1] < 0.0:
        return False
    return True


@njit(cache=True, error_model="numpy")
def scaled_limit_kernel(pd: float, v0: float, a0: float, vf: float, af: float, duration: float, v_max: float,
                        v_min: float, a_max: float, a_min: float, j: float, seg_t: FloatArray,
                        seg_j: FloatArray, brake: FloatArray, out_t: FloatArray, out_j: FloatArray,
                        out_dir: FloatArray, block: FloatArray, ws: FloatArray) -> bool:
    """Nine segments (brake + profile) lasting exactly ``duration`` into ``seg_t``/``seg_j``; False if none.

    The reduction factors tried: :data:`GRID` geometric steps from 1e-3 (the jerk) or from
    the least acceleration factor that still reaches the target acceleration, up to 1. The
    grid is walked from the mildest reduction and each bracket solved as it appears:
    regula falsi where the same branches are at both ends, else bisection (a vanished
    branch counts +inf for the fastest, −inf for the others), stopped early when it closes
    in on a fold rather than a root.
    """
    dur = np.empty(MAX_PROFILES)
    idx = np.empty(MAX_PROFILES, dtype=np.int64)
    a_floor = max(af / a_max if af > 0 else af / a_min, 0.0)
    n = GRID
    grid = np.empty(n)
    for which in range(2):
        jerk = which == 0
        lo = 1e-3 if jerk else max(a_floor, 1e-3) * (1 + 1e-9)
        for i in range(n):  # geometric, ascending, the last exactly 1
            grid[i] = lo ** (1.0 - i / (n - 1))
        g = np.empty((n, BRANCHES))
        count = np.empty(n, dtype=np.int64)
        for i in range(n - 1, -1, -1):
            m = _branches(grid[i], jerk, pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, brake, out_t, out_j,
                          out_dir, block, ws, dur, idx)
            count[i] = m
            for r in range(BRANCHES):
                g[i, r] = _gap(r, m, dur, duration)
            if i == n - 1:
                continue
            smooth = count[i] == count[i + 1]
            for q in range(2 * BRANCHES):
                r = q % BRANCHES
                if (q >= BRANCHES) != (not smooth and not _plausible(g, i, r)):
                    continue  # across a fold: the plausible brackets first, the others after
                a, b = g[i, r], g[i + 1, r]
                if a * b <= 0.0 and not (np.isinf(a) and np.isinf(b)) and _solve_branch(
                        grid[i], grid[i + 1], a, b, count[i], count[i + 1], r, jerk, pd, v0, a0, vf, af, duration,
                        v_max, v_min, a_max, a_min, j, seg_t, seg_j, brake, out_t, out_j, out_dir, block, ws, dur, idx):
                    return True
    return False
