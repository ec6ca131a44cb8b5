"""Compiled reduced-limit profile: one axis lasting exactly a given duration (state to state).

Every time-optimal or extremal profile under a *reduced* jerk (then acceleration) limit
is a valid profile under the real limits (its brake, if any, only moves the state inside
them). As the limit is reduced, each branch of extremal durations moves continuously —
the fastest grows, and the slower ones (the ends of the blocked intervals) move until two
branches meet and vanish — so together they sweep the durations that the cruise family
(:mod:`.cruise_kernel`) misses: acceleration plateaus below the limit, double-hump
accelerations, and the durations just below a blocked interval.

We tabulate the sorted distinct extremal durations on a grid of reductions (mildest
first), bracket ``duration`` on each branch and bisect. A branch that vanishes counts as
``+inf`` for the fastest and ``−inf`` for the others (its neighbour's side), so the
bisection also runs up to a fold; a result is kept only if it lasts the duration.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..validation import FloatArray
from .state_profiles import MAX_PROFILES, distinct_durations
from .state_sync import axis_solution

__all__ = ["BRANCHES", "scaled_limit_kernel"]

_BISECT = 100
BRANCHES = 4  # extremal-duration branches followed (the fastest and three slower ones)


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
def scaled_limit_kernel(pd: float, v0: float, a0: float, vf: float, af: float, duration: float, v_max: float,
                        v_min: float, a_max: float, a_min: float, j: float, grid_jerk: FloatArray,
                        grid_acc: FloatArray, seg_t: FloatArray, seg_j: FloatArray, brake: FloatArray,
                        out_t: FloatArray, out_j: FloatArray, out_dir: FloatArray, block: FloatArray,
                        ws: FloatArray) -> bool:
    """Nine segments (brake + profile) lasting exactly ``duration`` into ``seg_t``/``seg_j``; False if none.

    ``grid_jerk``/``grid_acc``: the reduction factors tried (ascending, ending at 1).
    """
    tol = 1e-9 * max(duration, 1.0)
    dur = np.empty(MAX_PROFILES)
    idx = np.empty(MAX_PROFILES, dtype=np.int64)
    for which in range(2):
        jerk = which == 0
        grid = grid_jerk if jerk else grid_acc
        n = grid.size
        g = np.empty((n, BRANCHES))
        for i in range(n):
            m = _branches(grid[i], jerk, pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, brake, out_t, out_j,
                          out_dir, block, ws, dur, idx)
            for r in range(BRANCHES):
                g[i, r] = _gap(r, m, dur, duration)
        for k in range(n - 2, -1, -1):  # prefer the mildest reduction
            for r in range(BRANCHES):
                a, b = g[k, r], g[k + 1, r]
                if not (a * b <= 0.0) or (np.isinf(a) and np.isinf(b)):
                    continue
                lo, hi, glo = grid[k], grid[k + 1], a
                for _ in range(_BISECT):
                    mid = 0.5 * (lo + hi)
                    m = _branches(mid, jerk, pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, brake, out_t,
                                  out_j, out_dir, block, ws, dur, idx)
                    gm = _gap(r, m, dur, duration)
                    if gm * glo <= 0.0:
                        hi = mid
                    else:
                        lo, glo = mid, gm
                    if hi - lo <= 1e-16 * hi:
                        break
                for s in (lo, hi):
                    m = _branches(s, jerk, pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, brake, out_t,
                                  out_j, out_dir, block, ws, dur, idx)
                    if r < m and abs(dur[r] - duration) <= tol:
                        best = idx[r]
                        seg_t[0], seg_t[1] = brake[0], brake[2]
                        seg_j[0], seg_j[1] = brake[1], 0.0
                        for q in range(7):
                            seg_t[2 + q] = out_t[best, q]
                            seg_j[2 + q] = out_j[best, q]
                        return True
    return False
