"""Compiled cruise profile: one axis lasting exactly a given duration (state to state).

The cruise family of :mod:`.fixed_duration_profile`: the fastest velocity change from the
start state to a cruise velocity ``vc`` at zero acceleration, a cruise, the fastest change
to the target state. A grid of cruise velocities, the zero-cruise nodes by bisection, then
a bisection of the bracket with the largest ``|vc|``; on scalars for numba (some tens of
microseconds per axis, what makes re-planning a synchronised motion every control cycle
— :class:`motionstack.joint.OnlineGenerator` — possible). ``.py_func`` is the readable
reference the tests run against the kernel.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..validation import FloatArray

__all__ = ["cruise_profile_kernel", "velocity_change"]

_GRID = 257
_BISECT = 100


@njit(cache=True, error_model="numpy")
def velocity_change(v: float, a: float, vt: float, a_max: float, a_min: float, j: float,
            to_state: bool) -> tuple[float, float, float, float]:
    """Fastest change (v, a) → (vt, 0) (or (vt, 0) → (v, a) with ``to_state``): the three
    durations and the sign of the first jerk (jerks ``s·j, 0, −s·j``; reversed with ``to_state``).

    Scalars only (no array arguments: passing arrays costs reference counting per call).
    """
    if to_state:  # the time reversal of (v, −a) → (vt, 0), whose accelerations are negated:
        a = -a    # bounded by [−a_max, −a_min] (matters for asymmetric limits)
        a_max, a_min = -a_min, -a_max
    up = vt >= v + a * abs(a) / (2.0 * j)
    s = 1.0 if up else -1.0
    am = a_max if up else -a_min
    va, aa, vta = s * v, s * a, s * vt
    ap2 = 0.5 * aa * aa + j * (vta - va)
    ap = math.sqrt(max(ap2, 0.0))
    if ap > am:
        t1, t2, t3 = (am - aa) / j, (vta - va - am * am / j + 0.5 * aa * aa / j) / am, am / j
    else:
        t1, t2, t3 = (ap - aa) / j, 0.0, ap / j
    t1, t2, t3 = max(t1, 0.0), max(t2, 0.0), max(t3, 0.0)
    if to_state:
        return t3, t2, t1, -s
    return t1, t2, t3, s


@njit(cache=True, error_model="numpy")
def _travel(ta: float, tb: float, tc: float, ja: float, jc: float, v: float, a: float) -> float:
    """Distance covered by three segments of jerks ``ja, 0, jc`` from velocity ``v``, acceleration ``a``."""
    p = 0.0
    for d, jj in ((ta, ja), (tb, 0.0), (tc, jc)):
        p = p + d * (v + d * (0.5 * a + d * jj / 6.0))
        v = v + d * (a + 0.5 * d * jj)
        a = a + d * jj
    return p


@njit(cache=True, error_model="numpy")
def _family(pd: float, v0: float, a0: float, vf: float, af: float, vc: float, a_max: float, a_min: float,
            j: float) -> tuple[float, float]:
    """Duration and cruise time of the cruise profile at cruise velocity ``vc``."""
    a1, a2, a3, s1 = velocity_change(v0, a0, vc, a_max, a_min, j, False)
    b1, b2, b3, s2 = velocity_change(vf, af, vc, a_max, a_min, j, True)
    p1 = _travel(a1, a2, a3, s1 * j, -s1 * j, v0, a0)
    p2 = _travel(b1, b2, b3, s2 * j, -s2 * j, vc, 0.0)
    tc = (pd - p1 - p2) / vc
    return a1 + a2 + a3 + (b1 + b2 + b3) + tc, tc


@njit(cache=True, error_model="numpy")
def cruise_profile_kernel(pd: float, v0: float, a0: float, vf: float, af: float, duration: float, v_max: float,
                          v_min: float, a_max: float, a_min: float, j: float, out_t: FloatArray,
                          out_j: FloatArray) -> bool:
    """Seven segments lasting exactly ``duration`` into ``out_t``/``out_j`` (7,); False if none."""
    g = np.linspace(0.0, 1.0, _GRID)[1:] ** 2
    n_g = g.size
    base = np.empty(2 * n_g)  # ascending already: v_min·g from −|v_min| up to 0⁻, then v_max·g
    for i in range(n_g):
        base[i] = v_min * g[n_g - 1 - i]
        base[n_g + i] = v_max * g[i]
    extra = (min(v0, vf), max(v0, vf))
    vc = np.empty(base.size + 2)  # merged in order, each value once, nonzero and within the range
    n, e, b = 0, 0, 0
    while b < base.size or e < 2:
        if e < 2 and (b >= base.size or extra[e] < base[b]):
            x = extra[e]
            e += 1
        else:
            x = base[b]
            b += 1
        if x != 0.0 and x <= v_max and x >= v_min and (n == 0 or x != vc[n - 1]):
            vc[n] = x
            n += 1
    vc = vc[:n]
    gap = np.empty(n)
    dur = np.empty(n)
    tcs = np.empty(n)
    for i in range(n):
        dur[i], tcs[i] = _family(pd, v0, a0, vf, af, vc[i], a_max, a_min, j)
        gap[i] = tcs[i] * vc[i]
    # the zero-cruise nodes (tc = 0) end the valid stretches of the family
    nodes = []
    for i in range(n - 1):
        if np.sign(vc[i]) == np.sign(vc[i + 1]) and gap[i] * gap[i + 1] <= 0.0:
            lo, hi, glo = vc[i], vc[i + 1], gap[i]
            for _ in range(_BISECT):
                mid = 0.5 * (lo + hi)
                if mid == lo or mid == hi:  # converged to adjacent floats: further steps change nothing
                    break
                _, tcm = _family(pd, v0, a0, vf, af, mid, a_max, a_min, j)
                gm = tcm * mid
                if gm * glo <= 0.0:
                    hi = mid
                else:
                    lo, glo = mid, gm
            nodes.append(lo)
            nodes.append(hi)
    # the grid and the nodes in order, each value once (the grid's values are kept, not
    # recomputed); the grid is sorted, the few nodes are sorted by insertion, then merged
    m = len(nodes)
    nv, nd, nt = np.empty(m), np.empty(m), np.empty(m)
    for i in range(m):
        x = nodes[i]
        d, tc = _family(pd, v0, a0, vf, af, x, a_max, a_min, j)
        k = i
        while k > 0 and nv[k - 1] > x:
            nv[k], nd[k], nt[k] = nv[k - 1], nd[k - 1], nt[k - 1]
            k -= 1
        nv[k], nd[k], nt[k] = x, d, tc
    grid_v = vc
    vc, gd = np.empty(n + m), np.empty(n + m)
    c, e, b = 0, 0, 0
    while b < n or e < m:
        if e < m and (b >= n or nv[e] < grid_v[b]):
            x, d, tc = nv[e], nd[e], nt[e]
            e += 1
        else:
            x, d, tc = grid_v[b], dur[b], tcs[b]
            b += 1
        if c and x == vc[c - 1]:
            continue
        vc[c] = x
        gd[c] = d - duration if tc >= -1e-12 else np.nan
        c += 1
    n = c
    k, best_w = -1, -1.0
    for i in range(n - 1):
        if np.sign(vc[i]) == np.sign(vc[i + 1]) and gd[i] * gd[i + 1] <= 0.0:
            w = abs(vc[i]) + abs(vc[i + 1])
            if w > best_w:
                k, best_w = i, w
    if k < 0:
        return False
    lo, hi, glo = vc[k], vc[k + 1], gd[k]
    for _ in range(_BISECT):
        mid = 0.5 * (lo + hi)
        d, tcm = _family(pd, v0, a0, vf, af, mid, a_max, a_min, j)
        gm = d - duration if tcm >= -1e-12 else np.nan
        if not np.isfinite(gm):
            break
        if gm * glo <= 0.0:
            hi = mid
        else:
            lo, glo = mid, gm
        if hi - lo <= 1e-16 * max(abs(lo), abs(hi)):
            break
    best_err, best_x = np.inf, 0.0
    for x in (lo, hi, 0.5 * (lo + hi)):
        d, tcx = _family(pd, v0, a0, vf, af, x, a_max, a_min, j)
        err = abs(d - duration)
        if tcx >= -1e-12 and err < best_err:
            best_err, best_x = err, x
    if best_err < np.inf:
        d, tcx = _family(pd, v0, a0, vf, af, best_x, a_max, a_min, j)
        a1, a2, a3, s1 = velocity_change(v0, a0, best_x, a_max, a_min, j, False)
        b1, b2, b3, s2 = velocity_change(vf, af, best_x, a_max, a_min, j, True)
        out_t[0], out_t[1], out_t[2], out_t[3], out_t[4], out_t[5], out_t[6] = a1, a2, a3, tcx, b1, b2, b3
        out_j[0], out_j[1], out_j[2], out_j[3] = s1 * j, 0.0, -s1 * j, 0.0
        out_j[4], out_j[5], out_j[6] = s2 * j, 0.0, -s2 * j
    if not best_err <= 1e-9 * max(duration, 1.0) or out_t[3] < -1e-12:
        return False
    out_t[3] = max(out_t[3], 0.0)
    return True
