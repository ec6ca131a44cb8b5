"""Compiled reduced-limit profile: one axis lasting exactly a given duration (state to state).

The same steps as the numpy reference
:func:`~.fixed_duration_profile.scaled_limit_profile_reference`: the time-optimal profile
under a reduced jerk (then acceleration) limit, the reduction bracketed on a grid and
bisected until the profile lasts the duration. The reference calls the compiled
per-axis solver :func:`~.state_sync.axis_solution` about 150 times from Python (≈ 1.4 ms);
here the loop runs compiled too. The grids are the reference's, passed in.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..validation import FloatArray
from .state_sync import axis_solution

__all__ = ["scaled_limit_kernel"]

_BISECT = 100


@njit(cache=True, error_model="numpy")
def _solve(s: float, jerk: bool, pd: float, v0: float, a0: float, vf: float, af: float, v_max: float,
           v_min: float, a_max: float, a_min: float, j: float, brake: FloatArray, out_t: FloatArray,
           out_j: FloatArray, out_dir: FloatArray, block: FloatArray, ws: FloatArray) -> tuple[float, int]:
    """Duration of the time-optimal profile with the jerk (or acceleration) limit scaled by ``s``,
    and its index in ``out_t`` (−1: none)."""
    jj = j * s if jerk else j
    am, an = (a_max, a_min) if jerk else (a_max * s, a_min * s)
    _, best = axis_solution(pd, v0, a0, vf, af, v_max, v_min, am, an, jj, brake, out_t, out_j, out_dir, block, ws)
    if best < 0:
        return np.nan, -1
    return block[0], best


@njit(cache=True, error_model="numpy")
def scaled_limit_kernel(pd: float, v0: float, a0: float, vf: float, af: float, duration: float, v_max: float,
                        v_min: float, a_max: float, a_min: float, j: float, grid_jerk: FloatArray,
                        grid_acc: FloatArray, seg_t: FloatArray, seg_j: FloatArray, brake: FloatArray,
                        out_t: FloatArray, out_j: FloatArray, out_dir: FloatArray, block: FloatArray,
                        ws: FloatArray) -> bool:
    """Nine segments (brake + profile) lasting exactly ``duration`` into ``seg_t``/``seg_j``; False if none."""
    tol = 1e-9 * max(duration, 1.0)
    for which in range(2):
        jerk = which == 0
        grid = grid_jerk if jerk else grid_acc
        n = grid.size
        g = np.empty(n)
        for i in range(n):
            d, _ = _solve(grid[i], jerk, pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, brake, out_t, out_j,
                          out_dir, block, ws)
            g[i] = d - duration
        for k in range(n - 2, -1, -1):  # prefer the mildest reduction
            if not g[k] * g[k + 1] <= 0.0:
                continue
            lo, hi, glo = grid[k], grid[k + 1], g[k]
            for _ in range(_BISECT):
                mid = 0.5 * (lo + hi)
                d, best = _solve(mid, jerk, pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, brake, out_t,
                                 out_j, out_dir, block, ws)
                if best < 0:
                    break
                gm = d - duration
                if gm * glo <= 0.0:
                    hi = mid
                else:
                    lo, glo = mid, gm
                if hi - lo <= 1e-16 * hi:
                    break
            for s in (lo, hi):
                d, best = _solve(s, jerk, pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, brake, out_t, out_j,
                                 out_dir, block, ws)
                if best >= 0 and abs(d - duration) <= tol:
                    seg_t[0], seg_t[1] = brake[0], brake[2]
                    seg_j[0], seg_j[1] = brake[1], 0.0
                    for m in range(7):
                        seg_t[2 + m] = out_t[best, m]
                        seg_j[2 + m] = out_j[best, m]
                    return True
    return False
