"""Compiled cruise profile: one axis lasting exactly a given duration (state to state).

The same algorithm, step for step, as the numpy reference
:func:`~.fixed_duration_profile.cruise_profile_reference` (a grid of cruise velocities,
the zero-cruise nodes by bisection, then a bisection of the bracket with the largest
``|vc|``), written on scalars for numba: the reference costs about 80 ms per axis in
numpy call overhead, this kernel some tens of microseconds — what makes re-planning a
synchronised motion every control cycle (:class:`motionstack.joint.OnlineGenerator`)
possible. Tested against the reference in ``tests/timing/test_cruise_kernel.py``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..validation import FloatArray

__all__ = ["cruise_profile_kernel"]

_GRID = 257
_BISECT = 100


@njit(cache=True, error_model="numpy")
def _change(v: float, a: float, vt: float, a_max: float, a_min: float, j: float, out_t: FloatArray,
            out_j: FloatArray, to_state: bool) -> None:
    """Fastest change (v, a) → (vt, 0) (or (vt, 0) → (v, a) with ``to_state``), into out_t/out_j (3,)."""
    if to_state:
        a = -a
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
        out_t[0], out_t[1], out_t[2] = t3, t2, t1
        out_j[0], out_j[1], out_j[2] = -s * j, 0.0, s * j
    else:
        out_t[0], out_t[1], out_t[2] = t1, t2, t3
        out_j[0], out_j[1], out_j[2] = s * j, 0.0, -s * j


@njit(cache=True, error_model="numpy")
def _travel(t: FloatArray, jk: FloatArray, v: float, a: float) -> float:
    p = 0.0
    for k in range(3):
        d, jj = t[k], jk[k]
        p = p + d * (v + d * (0.5 * a + d * jj / 6.0))
        v = v + d * (a + 0.5 * d * jj)
        a = a + d * jj
    return p


@njit(cache=True, error_model="numpy")
def _family(pd: float, v0: float, a0: float, vf: float, af: float, vc: float, a_max: float, a_min: float,
            j: float, t1: FloatArray, j1: FloatArray, t2: FloatArray, j2: FloatArray) -> tuple[float, float]:
    """Duration and cruise time of the cruise profile at ``vc`` (segments into t1/j1, t2/j2)."""
    _change(v0, a0, vc, a_max, a_min, j, t1, j1, False)
    _change(vf, af, vc, a_max, a_min, j, t2, j2, True)
    p1 = _travel(t1, j1, v0, a0)
    p2 = _travel(t2, j2, vc, 0.0)
    tc = (pd - p1 - p2) / vc
    return t1[0] + t1[1] + t1[2] + (t2[0] + t2[1] + t2[2]) + tc, tc


@njit(cache=True, error_model="numpy")
def cruise_profile_kernel(pd: float, v0: float, a0: float, vf: float, af: float, duration: float, v_max: float,
                          v_min: float, a_max: float, a_min: float, j: float, out_t: FloatArray,
                          out_j: FloatArray) -> bool:
    """Seven segments lasting exactly ``duration`` into ``out_t``/``out_j`` (7,); False if none."""
    t1, j1, t2, j2 = np.empty(3), np.empty(3), np.empty(3), np.empty(3)
    g = np.linspace(0.0, 1.0, _GRID)[1:] ** 2
    raw = np.empty(2 * g.size + 2)
    n_g = g.size
    for i in range(n_g):
        raw[i] = v_min * g[n_g - 1 - i]
        raw[n_g + i] = v_max * g[i]
    raw[2 * n_g], raw[2 * n_g + 1] = v0, vf
    raw = np.unique(raw)
    vc = raw[(raw != 0.0) & (raw <= v_max) & (raw >= v_min)]
    n = vc.size
    gap = np.empty(n)
    for i in range(n):
        _, tc = _family(pd, v0, a0, vf, af, vc[i], a_max, a_min, j, t1, j1, t2, j2)
        gap[i] = tc * vc[i]
    # the zero-cruise nodes (tc = 0) end the valid stretches of the family
    nodes = []
    for i in range(n - 1):
        if np.sign(vc[i]) == np.sign(vc[i + 1]) and gap[i] * gap[i + 1] <= 0.0:
            lo, hi, glo = vc[i], vc[i + 1], gap[i]
            for _ in range(_BISECT):
                mid = 0.5 * (lo + hi)
                if mid == lo or mid == hi:  # converged to adjacent floats: further steps change nothing
                    break
                _, tcm = _family(pd, v0, a0, vf, af, mid, a_max, a_min, j, t1, j1, t2, j2)
                gm = tcm * mid
                if gm * glo <= 0.0:
                    hi = mid
                else:
                    lo, glo = mid, gm
            nodes.append(lo)
            nodes.append(hi)
    if len(nodes):
        both = np.empty(n + len(nodes))
        both[:n] = vc
        for i in range(len(nodes)):
            both[n + i] = nodes[i]
        vc = np.unique(both)
        n = vc.size
    gd = np.empty(n)
    for i in range(n):
        d, tc = _family(pd, v0, a0, vf, af, vc[i], a_max, a_min, j, t1, j1, t2, j2)
        gd[i] = d - duration if tc >= -1e-12 else np.nan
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
        d, tcm = _family(pd, v0, a0, vf, af, mid, a_max, a_min, j, t1, j1, t2, j2)
        gm = d - duration if tcm >= -1e-12 else np.nan
        if not np.isfinite(gm):
            break
        if gm * glo <= 0.0:
            hi = mid
        else:
            lo, glo = mid, gm
        if hi - lo <= 1e-16 * max(abs(lo), abs(hi)):
            break
    best_err = np.inf
    for x in (lo, hi, 0.5 * (lo + hi)):
        d, tcx = _family(pd, v0, a0, vf, af, x, a_max, a_min, j, t1, j1, t2, j2)
        err = abs(d - duration)
        if tcx >= -1e-12 and err < best_err:
            best_err = err
            out_t[0], out_t[1], out_t[2], out_t[3] = t1[0], t1[1], t1[2], tcx
            out_t[4], out_t[5], out_t[6] = t2[0], t2[1], t2[2]
            out_j[0], out_j[1], out_j[2], out_j[3] = j1[0], j1[1], j1[2], 0.0
            out_j[4], out_j[5], out_j[6] = j2[0], j2[1], j2[2]
    if not best_err <= 1e-9 * max(duration, 1.0) or out_t[3] < -1e-12:
        return False
    out_t[3] = max(out_t[3], 0.0)
    return True
