"""Time-optimal jerk-limited profiles from any state to any state, one axis (compiled, numba).

Problem: from ``(p0, v0, a0)`` to ``(p0 + pd, vf, af)`` under ``v_min ≤ q̇ ≤ v_max``,
``a_min ≤ q̈ ≤ a_max``, ``|q⃛| ≤ j``, in the shortest time. By Pontryagin's principle the
optimum is bang-bang in jerk with boundary arcs on the limits: seven constant-jerk
segments ``+j, 0, −j, 0, −j, 0, +j`` ("UDDU"), or the mirror image, where segment 2 lies
on ``a_max``, segment 4 on ``v_max`` (with zero acceleration) and segment 6 on ``a_min``
when they have positive length (Biagiotti & Melchiorri §3.4; Berscheid & Kröger, *Jerk-
limited Real-time Trajectory Generation with Arbitrary Target States*, RSS 2021 — the
paper behind Ruckig).

Which limits are reached names the case: ``VEL`` (cruise; each half then has a closed
form), ``ACC0_ACC1`` (both plateaus; a quadratic), ``ACC0``, ``ACC1`` and ``NONE`` (a
quartic each — coefficients derived with sympy, see ``tests/timing/derive_profile_polynomials.py``).
:func:`axis_profiles` solves every case in both directions and keeps each *valid*
profile (non-negative segments, limits held, the target state reached). The fastest is
the time-optimal one; the others bound the *blocked* durations (:func:`axis_block`):
with non-zero target states some durations above the minimum cannot be lasted exactly,
and they are the intervals between the other valid profiles' durations. A start state
that must brake first (:mod:`.brake`) gets its brake segments in front.

Everything here is plain Python compiled by numba (``cache=True``); each function's
``.py_func`` is the readable reference the tests run against the compiled kernel.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .brake import brake
from .jerk_roots import quadratic_roots_in, quartic_roots_in

__all__ = ["MAX_PROFILES", "WORK_SIZE", "axis_block", "axis_profiles", "check_profile", "distinct_durations"]

MAX_PROFILES = 24
WORK_SIZE = 2 * MAX_PROFILES  # scratch floats: a trial profile (14), the sorted durations (48)
# Tolerances of a valid profile (the same as Ruckig's): segments down to −T_EPS count as 0;
# the target state is reached to P_TOL / V_TOL / A_TOL; limits hold to LIM_TOL.
T_EPS = 1e-12
P_TOL = 1e-8
V_TOL = 1e-8
A_TOL = 1e-10
LIM_TOL = 1e-12
_SAME = 1e-12  # relative: two valid profiles whose durations agree this well are one


@njit(cache=True, error_model="numpy")
def check_profile(t: np.ndarray, jk: np.ndarray, v0: float, a0: float, pd: float, vf: float, af: float,
                  v_max: float, v_min: float, a_max: float, a_min: float) -> bool:
    """Clip ``t`` ≥ 0 in place and say whether the segments reach the target within the limits."""
    p = 0.0
    v = v0
    a = a0
    for i in range(7):
        ti = t[i]
        if not (ti >= -T_EPS):  # also rejects nan
            return False
        if ti < 0.0:
            ti = 0.0
            t[i] = 0.0
        ji = jk[i]
        a_end = a + ti * ji
        if (a > 0.0 and a_end < 0.0) or (a < 0.0 and a_end > 0.0):
            ts = -a / ji  # zero acceleration inside the segment: a velocity extremum
            vs = v + ts * (a + 0.5 * ji * ts)
            if vs > v_max + LIM_TOL or vs < v_min - LIM_TOL:
                return False
        p += ti * (v + ti * (0.5 * a + ti * ji / 6.0))
        v += ti * (a + 0.5 * ti * ji)
        a = a_end
        if a > a_max + LIM_TOL or a < a_min - LIM_TOL or v > v_max + LIM_TOL or v < v_min - LIM_TOL:
            return False
    return abs(p - pd) < P_TOL and abs(v - vf) < V_TOL and abs(a - af) < A_TOL


@njit(cache=True, error_model="numpy")
def _store(t: np.ndarray, jk: np.ndarray, sgn: float, out_t: np.ndarray, out_j: np.ndarray,
           out_dir: np.ndarray, n: int) -> int:
    if n >= MAX_PROFILES:
        return n
    for i in range(7):
        out_t[n, i] = t[i]
        out_j[n, i] = sgn * jk[i]
    out_dir[n] = sgn
    return n + 1


@njit(cache=True, error_model="numpy")
def _try(t: np.ndarray, jk: np.ndarray, sgn: float, pd: float, v0: float, a0: float, vf: float, af: float,
         v_max: float, v_min: float, a_max: float, a_min: float, out_t: np.ndarray, out_j: np.ndarray,
         out_dir: np.ndarray, n: int) -> int:
    if check_profile(t, jk, v0, a0, pd, vf, af, v_max, v_min, a_max, a_min):
        return _store(t, jk, sgn, out_t, out_j, out_dir, n)
    return n


@njit(cache=True, error_model="numpy")
def _zero(t: np.ndarray) -> None:
    for i in range(t.shape[0]):
        t[i] = 0.0


@njit(cache=True, error_model="numpy")
def _may_cover(pd: float, t_max: float, v_hi: float, v_lo: float) -> bool:
    """Whether a motion of at most ``t_max`` with velocity in ``[v_lo, v_hi]`` can cover ``pd``
    (with a margin far above the profile tolerances)."""
    v_hi = max(v_hi, 0.0) + 1e-9 * (abs(v_hi) + 1.0)
    v_lo = min(v_lo, 0.0) - 1e-9 * (abs(v_lo) + 1.0)
    return v_lo * t_max * (1.0 + 1e-9) - 1e-7 <= pd <= v_hi * t_max * (1.0 + 1e-9) + 1e-7


@njit(cache=True, error_model="numpy")
def _uddu(pd: float, v0: float, a0: float, vf: float, af: float, v_max: float, v_min: float, a_max: float,
          a_min: float, j: float, sgn: float, first_only: bool, out_t: np.ndarray, out_j: np.ndarray,
          out_dir: np.ndarray, n: int, t: np.ndarray, jk: np.ndarray) -> int:
    """Append the valid UDDU profiles (jerk ``+j`` first) of the problem; returns the new count.

    ``t`` and ``jk`` (7,) are scratch space for the trial profile.
    """
    _zero(t)
    jk[0], jk[1], jk[2], jk[3], jk[4], jk[5], jk[6] = j, 0.0, -j, 0.0, -j, 0.0, j
    dv = vf - v0
    j2 = j * j
    n0 = n
    # --- VEL: cruise at v_max; each half has a closed form ---------------------------------
    up2 = 0.5 * a0 * a0 + j * (v_max - v0)
    dn2 = 0.5 * af * af + j * (v_max - vf)
    if up2 >= 0.0 and dn2 >= 0.0:
        ap = math.sqrt(up2)
        if ap <= a_max:
            t[0], t[1], t[2] = (ap - a0) / j, 0.0, ap / j
        else:
            t[0], t[1], t[2] = (a_max - a0) / j, (v_max - v0 - a_max * a_max / j + 0.5 * a0 * a0 / j) / a_max, a_max / j
        an = math.sqrt(dn2)
        if an <= -a_min:
            t[4], t[5], t[6] = an / j, 0.0, (an + af) / j
        else:
            t[4], t[5], t[6] = -a_min / j, (vf - v_max + a_min * a_min / j - 0.5 * af * af / j) / a_min, (af - a_min) / j
        # positions of the two halves
        p = 0.0
        v = v0
        a = a0
        for i in (0, 1, 2, 4, 5, 6):
            if i == 4:
                v, a = v_max, 0.0
            ti = t[i]
            p += ti * (v + ti * (0.5 * a + ti * jk[i] / 6.0))
            v += ti * (a + 0.5 * ti * jk[i])
            a += ti * jk[i]
        t[3] = (pd - p) / v_max
        n = _try(t, jk, sgn, pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, out_t, out_j, out_dir, n)
        if first_only and n > n0:
            return n
    scale = (a_max - a_min) / j  # the longest jerk phase
    slack = 1e-12 * scale
    # Cheap exact pruning: a valid profile of a case lasts at most its jerk phases plus its
    # plateaus (each bounded by the velocity range it sweeps) and keeps its velocity within
    # [v_lo, v_hi]: the limits, the dips before the first and after the last zero crossing
    # of the acceleration, and — without an a_max (a_min) plateau — the end velocities or
    # the peak a +j/−j pair from the start (−j/+j pair to the end) can reach;
    # a displacement beyond what that can cover rules the case out before its polynomial
    # is solved.
    t_jerk = (max(a_max - a0, 0.0) + scale * j + max(af - a_min, 0.0)) / j
    t_plateau0 = (v_max - v_min) / a_max
    t_plateau1 = (v_max - v_min) / -a_min
    v_lo = max(v_min, min(v0 - 0.5 * min(a0, 0.0) ** 2 / j, vf - 0.5 * max(af, 0.0) ** 2 / j))
    v_rise = v0 + (2.0 * a_max * a_max - a0 * a0) / (2.0 * j) if a0 <= a_max else v_max  # no a_max plateau
    v_fall = vf + (2.0 * a_min * a_min - af * af) / (2.0 * j) if af >= a_min else v_max  # no a_min plateau
    # --- ACC0_ACC1: both plateaus (length x on a_max; a quadratic, so tried first) -------
    if _may_cover(pd, t_jerk + t_plateau0 + t_plateau1, v_max, v_lo):
        w = a_max - a_min
        c2 = -12.0 * a_max * j2 * w
        c1 = -12.0 * j * w * (-a0 * a0 + 2.0 * a_max * a_max - a_max * a_min + 2.0 * j * v0)
        c0 = (-3.0 * a0 ** 4 + 8.0 * a0 ** 3 * a_min + 12.0 * a0 * a0 * a_max * a_max - 24.0 * a0 * a0 * a_max * a_min
                + 6.0 * a0 * a0 * a_min * a_min + 12.0 * a0 * a0 * j * v0 - 24.0 * a0 * a_min * j * v0
                - 12.0 * a_max ** 4 + 24.0 * a_max ** 3 * a_min - 12.0 * a_max * a_max * a_min * a_min
                - 24.0 * a_max * a_max * j * v0 + 48.0 * a_max * a_min * j * v0 + 6.0 * a_min * a_min * af * af
                - 12.0 * a_min * a_min * j * (v0 + vf) - 8.0 * a_min * af ** 3 + 24.0 * a_min * af * j * vf
                - 24.0 * a_min * j2 * pd + 3.0 * af ** 4 - 12.0 * af * af * j * vf + 12.0 * j2 * (vf * vf - v0 * v0))
        # plateau lengths are bounded by the velocity range they can sweep
        top = (v_max - v_min) / a_max + 1.0
        m, r0, r1 = quadratic_roots_in(c2, c1, c0, -slack, top)
        roots = (r0, r1)
        for r in range(m):
            x = roots[r]
            _zero(t)
            t[0] = (a_max - a0) / j
            t[1] = x
            t[2] = w / j
            t[5] = (dv - a_max * x - ((a_max * a_max - a0 * a0) + w * (a_max + a_min) + (af * af - a_min * a_min))
                    / (2.0 * j)) / a_min
            t[6] = (af - a_min) / j
            n = _try(t, jk, sgn, pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, out_t, out_j, out_dir, n)
            if first_only and n > n0:
                return n
    # --- NONE: +j, −j (length x), +j ------------------------------------------------------
    if _may_cover(pd, t_jerk, min(v_max, max(v0, vf, min(v_rise, v_fall))), v_lo):
        k = 2.0 * j * dv + a0 * a0 - af * af
        c4 = 12.0 * j2 * j2
        c3 = 0.0
        c2 = 24.0 * j2 * (-a0 * a0 - af * af + 2.0 * j * (v0 + vf))
        c1 = -16.0 * j * (-a0 ** 3 + 3.0 * a0 * j * v0 + af ** 3 - 3.0 * af * j * vf + 3.0 * j2 * pd)
        c0 = -3.0 * k * k
        lo = max((a0 - af) / j, 0.0)
        m, r0, r1, r2, r3 = quartic_roots_in(c0, c1, c2, c3, c4, lo - slack, scale + slack)
        roots = (r0, r1, r2, r3)
        for r in range(m):
            x = roots[r]
            if x <= 0.0:
                continue
            s = k / (2.0 * j * x)
            u = 0.5 * (j * x + s)
            d = u - j * x
            _zero(t)
            t[0], t[2], t[6] = (u - a0) / j, x, (af - d) / j
            n = _try(t, jk, sgn, pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, out_t, out_j, out_dir, n)
            if first_only and n > n0:
                return n
    # --- ACC0: +j to a_max, plateau, −j (length x), +j ------------------------------------
    if _may_cover(pd, t_jerk + t_plateau0, min(v_max, max(v0, vf, v_fall)), v_lo):
        c4 = 12.0 * j2 * j2
        c3 = -24.0 * a_max * j2 * j
        c2 = 12.0 * j2 * (a_max * a_max - af * af + 2.0 * j * vf)
        c1 = 0.0
        c0 = (-3.0 * a0 ** 4 + 8.0 * a0 ** 3 * a_max - 6.0 * a0 * a0 * a_max * a_max + 12.0 * a0 * a0 * j * v0
                - 24.0 * a0 * a_max * j * v0 + 6.0 * a_max * a_max * af * af + 12.0 * a_max * a_max * j * (v0 - vf)
                - 8.0 * a_max * af ** 3 + 24.0 * a_max * af * j * vf - 24.0 * a_max * j2 * pd + 3.0 * af ** 4
                - 12.0 * af * af * j * vf + 12.0 * j2 * (vf * vf - v0 * v0))
        lo = max((a_max - af) / j, 0.0)
        m, r0, r1, r2, r3 = quartic_roots_in(c0, c1, c2, c3, c4, lo - slack, scale + slack)
        roots = (r0, r1, r2, r3)
        for r in range(m):
            x = roots[r]
            d = a_max - j * x
            _zero(t)
            t[0] = (a_max - a0) / j
            t[1] = (dv - ((a_max * a_max - a0 * a0) + (a_max * a_max - d * d) + (af * af - d * d)) / (2.0 * j)) / a_max
            t[2] = x
            t[6] = (af - d) / j
            n = _try(t, jk, sgn, pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, out_t, out_j, out_dir, n)
            if first_only and n > n0:
                return n
    # --- ACC1: +j (length x), −j to a_min, plateau, +j ------------------------------------
    if _may_cover(pd, t_jerk + t_plateau1, min(v_max, max(v0, vf, v_rise)), v_lo):
        c4 = -12.0 * j2 * j2
        c3 = -24.0 * j2 * j * (2.0 * a0 - a_min)
        c2 = -12.0 * j2 * (5.0 * a0 * a0 - 6.0 * a0 * a_min + a_min * a_min + 2.0 * j * v0)
        c1 = -24.0 * j * (a0 - a_min) * (a0 * a0 - a0 * a_min + 2.0 * j * v0)
        c0 = (-3.0 * a0 ** 4 + 8.0 * a0 ** 3 * a_min - 6.0 * a0 * a0 * a_min * a_min - 12.0 * a0 * a0 * j * v0
                + 24.0 * a0 * a_min * j * v0 + 6.0 * a_min * a_min * af * af - 12.0 * a_min * a_min * j * (v0 + vf)
                - 8.0 * a_min * af ** 3 + 24.0 * a_min * af * j * vf - 24.0 * a_min * j2 * pd + 3.0 * af ** 4
                - 12.0 * af * af * j * vf + 12.0 * j2 * (vf * vf - v0 * v0))
        lo = max((a_min - a0) / j, 0.0)
        m, r0, r1, r2, r3 = quartic_roots_in(c0, c1, c2, c3, c4, lo - slack, (a_max - a0) / j + slack)
        roots = (r0, r1, r2, r3)
        for r in range(m):
            x = roots[r]
            u = a0 + j * x
            _zero(t)
            t[0] = x
            t[2] = (u - a_min) / j
            t[5] = (dv - ((u * u - a0 * a0) + (u * u - a_min * a_min) + (af * af - a_min * a_min)) / (2.0 * j)) / a_min
            t[6] = (af - a_min) / j
            n = _try(t, jk, sgn, pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, out_t, out_j, out_dir, n)
            if first_only and n > n0:
                return n
    return n


@njit(cache=True, error_model="numpy")
def axis_profiles(pd: float, v0: float, a0: float, vf: float, af: float, v_max: float, v_min: float,
                  a_max: float, a_min: float, j: float, brake_out: np.ndarray, out_t: np.ndarray,
                  out_j: np.ndarray, out_dir: np.ndarray, ws: np.ndarray) -> int:
    """All valid extremal profiles of one axis after its brake; returns their count.

    ``brake_out = [t1, jerk1, t2]`` receives the brake (see :func:`~.brake.brake`);
    ``out_t``/``out_j`` (MAX_PROFILES, 7) the segment durations (s) and jerks (rad/s³) of
    each profile, from the state after the brake; ``out_dir`` its direction (±1); ``ws``
    scratch space of :data:`WORK_SIZE` floats.
    """
    brake(v0, a0, v_max, v_min, a_max, a_min, j, brake_out)
    tb1, jb, tb2 = brake_out[0], brake_out[1], brake_out[2]
    if tb1 > 0.0 or tb2 > 0.0:
        p = tb1 * (v0 + tb1 * (0.5 * a0 + tb1 * jb / 6.0))
        v = v0 + tb1 * (a0 + 0.5 * tb1 * jb)
        a = a0 + tb1 * jb
        p += tb2 * (v + 0.5 * tb2 * a)
        v += tb2 * a
        pd -= p
        v0, a0 = v, a
    rest_target = abs(vf) < 2.2e-16 and abs(af) < 2.2e-16
    t = ws[0:7]  # the trial profile's scratch, sliced once per axis (a view costs a refcount)
    jk = ws[7:14]
    n = 0
    if rest_target:
        # one valid profile (no blocked durations): search the direction of travel first
        first = 1.0 if pd >= 0.0 else -1.0
        for sgn in (first, -first):
            if sgn > 0:
                n = _uddu(pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, 1.0, True, out_t, out_j, out_dir, n, t, jk)
            else:
                n = _uddu(-pd, -v0, -a0, -vf, -af, -v_min, -v_max, -a_min, -a_max, j, -1.0, True,
                          out_t, out_j, out_dir, n, t, jk)
            if n > 0:
                return n
        return n
    n = _uddu(pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, 1.0, False, out_t, out_j, out_dir, n, t, jk)
    n = _uddu(-pd, -v0, -a0, -vf, -af, -v_min, -v_max, -a_min, -a_max, j, -1.0, False, out_t, out_j, out_dir, n, t, jk)
    return n


@njit(cache=True, error_model="numpy")
def distinct_durations(out_t: np.ndarray, n: int, ws: np.ndarray) -> int:
    """Sort the ``n`` profiles' durations: the distinct ones ascending into ``ws[:m]``, the
    index of a profile of each into ``ws[MAX_PROFILES + q]``; returns ``m``.

    Profiles that agree to rounding count once (insertion sort: ``n`` is small; indexing,
    not views, for speed).
    """
    off = MAX_PROFILES
    m = 0
    for i in range(n):
        d = 0.0
        for k in range(7):
            d += out_t[i, k]
        dup = False
        for q in range(m):
            if abs(ws[q] - d) <= _SAME * max(d, 1e-3):
                dup = True
                break
        if dup:
            continue
        q = m
        while q > 0 and ws[q - 1] > d:
            ws[q] = ws[q - 1]
            ws[off + q] = ws[off + q - 1]
            q -= 1
        ws[q] = d
        ws[off + q] = i
        m += 1
    return m


@njit(cache=True, error_model="numpy")
def axis_block(out_t: np.ndarray, out_dir: np.ndarray, n: int, t_brake: float, block: np.ndarray,
               ws: np.ndarray) -> int:
    """Minimum duration and blocked intervals of one axis from its ``n`` valid profiles.

    Writes ``block = [t_min, a_lo, a_hi, b_lo, b_hi]`` (s; durations strictly inside
    ``(a_lo, a_hi)`` or ``(b_lo, b_hi)`` cannot be lasted; ``inf`` where no interval) and
    returns the index of the fastest profile (−1 if none is valid). Profiles that agree to
    rounding count once. ``ws``: scratch space of :data:`WORK_SIZE` floats.
    """
    for i in range(5):
        block[i] = np.inf
    if n == 0:
        return -1
    m = distinct_durations(out_t, n, ws)
    off = MAX_PROFILES
    best = int(ws[off])
    block[0] = ws[0] + t_brake
    if m == 2:
        block[1] = ws[0] + t_brake
        block[2] = ws[1] + t_brake
    elif m == 3:
        block[1] = ws[1] + t_brake
        block[2] = ws[2] + t_brake
    elif m >= 4:
        # pair the slower profiles by direction where they share it, else in order
        o1, o2, o3, o4 = 1, 2, 3, 4 if m > 4 else 3
        d1, d2, d4 = out_dir[int(ws[off + o1])], out_dir[int(ws[off + o2])], out_dir[int(ws[off + o4])]
        if m > 4 and d1 != d2 and d1 == d4:
            o2, o4 = o4, o2
        block[1] = ws[o1] + t_brake
        block[2] = ws[o2] + t_brake
        block[3] = min(ws[o3], ws[o4]) + t_brake
        block[4] = max(ws[o3], ws[o4]) + t_brake
    return best
