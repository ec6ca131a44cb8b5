"""Position excursions of jerk-limited profiles, and the fastest ones that stay in a range (numba).

A profile of constant-jerk segments is piecewise cubic in position; its extreme
positions lie at the segment ends or where the (quadratic) velocity vanishes inside a
segment, so :func:`excursion` gives them exactly. :func:`leg` keeps, of every valid
extremal profile of one axis (:func:`~.state_sync.axis_solution`: the time-optimal one
and the slower ones), the fastest whose excursion stays inside a position range.

A time-optimal motion that must stay in ``[p_min, p_max]`` either keeps clear of both
ends — then it is locally unconstrained, hence one of the extremal profiles — or it
*touches* one end at an instant ``t_c`` with zero velocity and an acceleration pointing
back into the range, ``(p_max, 0, a_c ≤ 0)`` (or ``(p_min, 0, a_c ≥ 0)``). Both halves are
then time-optimal for their own ends (the principle of optimality), so the motion is two
*legs* joined at the touch state and its duration ``T(a_c)`` is minimised over the touch
acceleration (:func:`touch` and :func:`best_touch`: a grid over ``a_c`` and a golden-
section refinement of the best bracket).

Everything is compiled with numba (``cache=True``); each ``.py_func`` is the reference.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .state_profiles import MAX_PROFILES, WORK_SIZE
from .state_sync import axis_solution

__all__ = ["LEG", "SAME_STATE", "TOUCH_GRID", "best_touch", "end_state", "excursion", "leg", "polish", "touch"]

LEG = 9  # segments of one leg: two brake segments and seven profile segments
TOUCH_GRID = 49  # touch accelerations scanned before the golden-section refinement
SAME_STATE = 1e-13  # a leg ending this close to the touch state (rad, rad/s, rad/s²) may continue from it exactly
_GOLDEN = 0.6180339887498949
_REFINE = 90  # golden-section steps: the bracket shrinks to 1e-19 of the grid step


@njit(cache=True, error_model="numpy")
def excursion(v0: float, a0: float, t: np.ndarray, jk: np.ndarray, m: int) -> tuple[float, float, float]:
    """Lowest and highest position (relative to the start) over ``m`` segments, and the end position.

    Segment ``i`` lasts ``t[i]`` (s) with constant jerk ``jk[i]`` (rad/s³), from velocity
    ``v0`` (rad/s) and acceleration ``a0`` (rad/s²).
    """
    p = 0.0
    v = v0
    a = a0
    lo = 0.0
    hi = 0.0
    for i in range(m):
        ti = t[i]
        if ti <= 0.0:
            continue
        ji = jk[i]
        if ji != 0.0:  # v + a s + ji s²/2 = 0
            disc = a * a - 2.0 * ji * v
            if disc >= 0.0:
                sq = math.sqrt(disc)
                q = -(a + math.copysign(sq, a)) if a != 0.0 else sq
                r1 = q / ji
                r2 = 2.0 * v / q if q != 0.0 else r1
                for s in (r1, r2):
                    if 0.0 < s < ti:
                        ps = p + s * (v + s * (0.5 * a + s * ji / 6.0))
                        lo = min(lo, ps)
                        hi = max(hi, ps)
        elif a != 0.0:
            s = -v / a
            if 0.0 < s < ti:
                ps = p + s * (v + 0.5 * a * s)
                lo = min(lo, ps)
                hi = max(hi, ps)
        p += ti * (v + ti * (0.5 * a + ti * ji / 6.0))
        v += ti * (a + 0.5 * ti * ji)
        a += ti * ji
        lo = min(lo, p)
        hi = max(hi, p)
    return lo, hi, p


@njit(cache=True, error_model="numpy")
def polish(v0: float, a0: float, t: np.ndarray, jk: np.ndarray, pd: float, vf: float, af: float,
           total: float = -1.0, a_max: float = np.inf, a_min: float = -np.inf) -> None:
    """Newton steps on the segment durations so the segments end exactly at ``(pd, vf, af)`` (in place).

    The profile solvers accept a target missed by up to 1e-8/1e-10; two or three
    minimum-norm steps over the non-empty segments bring it to rounding. With
    ``total ≥ 0`` the durations are also made to sum to ``total`` (s). The column of
    segment ``i`` is ``∂(p, v, a)_end/∂t_i = (v_i + a_i R + j_i R²/2, a_i + j_i R, j_i)``
    with ``(v_i, a_i)`` the state at the end of the segment and ``R`` the time after it
    (and 1 for the sum). A jerk segment that ends on an acceleration limit keeps its
    length (the plateau after it stays on the limit). Nothing changes where a step is
    not a rounding (above 1e-6 of the duration) or would empty a segment.
    """
    m = t.shape[0]
    rows = 4 if total >= 0.0 else 3
    for _ in range(4):
        p = 0.0
        v = v0
        a = a0
        vs = np.empty(m)
        acc = np.empty(m)
        for i in range(m):
            ti = t[i]
            p += ti * (v + ti * (0.5 * a + ti * jk[i] / 6.0))
            v += ti * (a + 0.5 * ti * jk[i])
            a += ti * jk[i]
            vs[i] = v
            acc[i] = a
        res = np.array([pd - p, vf - v, af - a, total - t.sum() if rows == 4 else 0.0])[:rows]
        if (abs(res[0]) <= 1e-16 * (1.0 + abs(pd)) and abs(res[1]) <= 1e-16 * (1.0 + abs(vf))
                and abs(res[2]) <= 1e-16 * (1.0 + abs(af)) and (rows == 3 or abs(res[3]) <= 1e-16 * total)):
            return
        on_limit = (jk != 0.0) & ((acc >= a_max * (1.0 - 1e-9)) | (acc <= a_min * (1.0 - 1e-9)))
        cols = np.flatnonzero((t > 0.0) & ~on_limit)
        if cols.size < rows:
            return
        jac = np.empty((rows, cols.size))
        rest = 0.0
        c = cols.size - 1
        for i in range(m - 1, -1, -1):
            if t[i] > 0.0 and not on_limit[i]:
                jac[0, c] = vs[i] + acc[i] * rest + 0.5 * jk[i] * rest * rest
                jac[1, c] = acc[i] + jk[i] * rest
                jac[2, c] = jk[i]
                if rows == 4:
                    jac[3, c] = 1.0
                c -= 1
            rest += t[i]
        step = np.linalg.lstsq(jac, res)[0]
        if np.sum(np.abs(step)) > 1e-6 * (1.0 + t.sum()):
            return  # not a rounding: leave the solver's profile alone
        for q in range(cols.size):
            if t[cols[q]] + step[q] < 0.0:
                return
        for q in range(cols.size):
            t[cols[q]] += step[q]


@njit(cache=True, error_model="numpy")
def leg(pd: float, v0: float, a0: float, vf: float, af: float, v_max: float, v_min: float, a_max: float,
        a_min: float, j: float, lo: float, hi: float, seg: np.ndarray, jerk: np.ndarray,
        brake_out: np.ndarray, out_t: np.ndarray, out_j: np.ndarray, out_dir: np.ndarray, block: np.ndarray,
        ws: np.ndarray) -> float:
    """Fastest valid profile from ``(0, v0, a0)`` to ``(pd, vf, af)`` staying in ``[lo, hi]`` (rad).

    Writes its :data:`LEG` segments into ``seg`` (s) and ``jerk`` (rad/s³) and returns its
    duration (s); ``inf`` (``seg`` untouched) when no valid profile stays in the range.
    The other arrays are scratch space as for :func:`~.state_sync.axis_solution`.
    """
    n, best = axis_solution(pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, brake_out, out_t, out_j,
                            out_dir, block, ws)
    if best == -2:  # stays put
        for k in range(LEG):
            seg[k] = 0.0
            jerk[k] = 0.0
        return 0.0 if lo <= 0.0 <= hi else np.inf
    cand_t = np.empty(LEG)
    cand_j = np.zeros(LEG)
    cand_t[0], cand_j[0], cand_t[1] = brake_out[0], brake_out[1], brake_out[2]
    best_d = np.inf
    for i in range(n):
        d = cand_t[0] + cand_t[1]
        for k in range(7):
            cand_t[2 + k] = out_t[i, k]
            cand_j[2 + k] = out_j[i, k]
            d += out_t[i, k]
        if d >= best_d:
            continue
        low, high, _ = excursion(v0, a0, cand_t, cand_j, LEG)
        if low >= lo and high <= hi:
            best_d = d
            for k in range(LEG):
                seg[k] = cand_t[k]
                jerk[k] = cand_j[k]
    if best_d < np.inf:
        polish(v0, a0, seg, jerk, pd, vf, af, -1.0, a_max, a_min)
        best_d = 0.0
        for k in range(LEG):
            best_d += seg[k]
    return best_d


@njit(cache=True, error_model="numpy")
def end_state(v0: float, a0: float, t: np.ndarray, jk: np.ndarray) -> tuple[float, float, float]:
    """Position (relative), velocity and acceleration after the segments ``t``/``jk``."""
    p = 0.0
    v = v0
    a = a0
    for i in range(t.shape[0]):
        ti = t[i]
        p += ti * (v + ti * (0.5 * a + ti * jk[i] / 6.0))
        v += ti * (a + 0.5 * ti * jk[i])
        a += ti * jk[i]
    return p, v, a


@njit(cache=True, error_model="numpy")
def touch(side: float, a_c: float, p0: float, pf: float, v0: float, a0: float, vf: float, af: float,
          v_max: float, v_min: float, a_max: float, a_min: float, j: float, p_min: float, p_max: float,
          tol: float, seg: np.ndarray, jerk: np.ndarray, brake_out: np.ndarray, out_t: np.ndarray,
          out_j: np.ndarray, out_dir: np.ndarray, block: np.ndarray, ws: np.ndarray) -> float:
    """Duration (s) of the fastest two-leg motion through the touch state ``(p_end, 0, a_c)``.

    ``side`` +1 touches ``p_max``, −1 touches ``p_min``; each leg is the fastest valid
    profile that stays in ``[p_min − tol, p_max + tol]``. The second leg starts from the
    state the first one really ends in (its rounding is not carried to the target).
    Writes 2·:data:`LEG` segments into ``seg``/``jerk``; returns ``inf`` when a leg has none.
    """
    pc = p_max if side > 0 else p_min
    d1 = leg(pc - p0, v0, a0, 0.0, a_c, v_max, v_min, a_max, a_min, j, p_min - p0 - tol, p_max - p0 + tol,
             seg[:LEG], jerk[:LEG], brake_out, out_t, out_j, out_dir, block, ws)
    if not d1 < np.inf:
        return np.inf
    p1, v1, a1 = end_state(v0, a0, seg[:LEG], jerk[:LEG])
    p1 += p0
    d2 = leg(pf - p1, v1, a1, vf, af, v_max, v_min, a_max, a_min, j, p_min - p1 - tol, p_max - p1 + tol,
             seg[LEG:], jerk[LEG:], brake_out, out_t, out_j, out_dir, block, ws)
    if abs(p1 - pc) <= SAME_STATE * (1.0 + abs(pc)) and abs(v1) <= SAME_STATE and abs(a1 - a_c) <= SAME_STATE * (
            1.0 + abs(a_c)):
        # the solver can lose a profile for a start a rounding off the exact touch state: try that too
        s2 = np.empty(LEG)
        j2 = np.empty(LEG)
        d2n = leg(pf - pc, 0.0, a_c, vf, af, v_max, v_min, a_max, a_min, j, p_min - pc - tol, p_max - pc + tol,
                  s2, j2, brake_out, out_t, out_j, out_dir, block, ws)
        if d2n < d2:
            d2 = d2n
            seg[LEG:] = s2
            jerk[LEG:] = j2
    return d1 + d2


@njit(cache=True, error_model="numpy")
def best_touch(side: float, p0: float, pf: float, v0: float, a0: float, vf: float, af: float, v_max: float,
               v_min: float, a_max: float, a_min: float, j: float, p_min: float, p_max: float, tol: float,
               seg: np.ndarray, jerk: np.ndarray) -> tuple[float, float]:
    """Fastest two-leg motion touching one end of the range: ``(duration, a_c)``; segments in ``seg``/``jerk``.

    The touch acceleration ranges over the values that point back into the range and
    leave the velocity inside its limits (``a_c²/(2j) ≤ |v_lim|``); ``(inf, nan)`` when no
    touch works.
    """
    brake_out = np.empty(3)
    out_t = np.empty((MAX_PROFILES, 7))
    out_j = np.empty((MAX_PROFILES, 7))
    out_dir = np.empty(MAX_PROFILES)
    block = np.empty(5)
    ws = np.empty(WORK_SIZE)
    tmp_s = np.empty(2 * LEG)
    tmp_j = np.empty(2 * LEG)
    if side > 0:
        lo_a, hi_a = max(a_min, -math.sqrt(2.0 * j * -v_min)), 0.0
    else:
        lo_a, hi_a = 0.0, min(a_max, math.sqrt(2.0 * j * v_max))
    grid = np.linspace(lo_a, hi_a, TOUCH_GRID)
    vals = np.empty(TOUCH_GRID)
    for i in range(TOUCH_GRID):
        vals[i] = touch(side, grid[i], p0, pf, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, p_min, p_max, tol,
                        tmp_s, tmp_j, brake_out, out_t, out_j, out_dir, block, ws)
    i_best = int(np.argmin(vals))
    best_t, best_a = vals[i_best], grid[i_best]
    if not best_t < np.inf:
        # a feasible touch may hide between two grid points next to an infeasible stretch: none here
        return np.inf, np.nan
    a = grid[max(i_best - 1, 0)]
    b = grid[min(i_best + 1, TOUCH_GRID - 1)]
    x1 = b - _GOLDEN * (b - a)
    x2 = a + _GOLDEN * (b - a)
    f1 = touch(side, x1, p0, pf, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, p_min, p_max, tol,
               tmp_s, tmp_j, brake_out, out_t, out_j, out_dir, block, ws)
    f2 = touch(side, x2, p0, pf, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, p_min, p_max, tol,
               tmp_s, tmp_j, brake_out, out_t, out_j, out_dir, block, ws)
    for _ in range(_REFINE):
        if f1 <= f2:
            b, x2, f2 = x2, x1, f1
            x1 = b - _GOLDEN * (b - a)
            f1 = touch(side, x1, p0, pf, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, p_min, p_max, tol,
                       tmp_s, tmp_j, brake_out, out_t, out_j, out_dir, block, ws)
        else:
            a, x1, f1 = x1, x2, f2
            x2 = a + _GOLDEN * (b - a)
            f2 = touch(side, x2, p0, pf, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, p_min, p_max, tol,
                       tmp_s, tmp_j, brake_out, out_t, out_j, out_dir, block, ws)
        if b - a <= 1e-15 * max(abs(a), abs(b), 1.0):
            break
    for x, f in ((x1, f1), (x2, f2)):
        if f < best_t:
            best_t, best_a = f, x
    touch(side, best_a, p0, pf, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, p_min, p_max, tol,
          seg, jerk, brake_out, out_t, out_j, out_dir, block, ws)
    return best_t, best_a
