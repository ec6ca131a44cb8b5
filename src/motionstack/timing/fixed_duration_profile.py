"""A jerk-limited profile of one axis lasting exactly a given duration (state to state).

When the axes of a motion are synchronised, every axis but the slowest must last longer
than its own minimum. An axis asked to last ``T`` (not a blocked duration) gets a
*cruise* profile: the fastest velocity change from its start state to a cruise velocity
``vc`` at zero acceleration, a cruise at ``vc``, and the fastest change from ``vc`` to its
target state. Its duration is continuous in ``vc``; we bracket ``T`` on a grid of ``vc``
over the velocity range and bisect, taking the solution with the largest ``|vc|`` (the
least cruise). Where the cruise family cannot last ``T`` exactly, a second family takes
the extremal profiles under *reduced* jerk (then acceleration) limits, on every branch of
extremal durations (:mod:`.scaled_limit_kernel`): they sweep the durations the cruise
family misses. Otherwise ``None`` (the caller raises).

:func:`cruise_profile_reference` is the readable version of the cruise family;
:func:`cruise_profile` and :func:`scaled_limit_profile` run compiled
(:mod:`.cruise_kernel`, :mod:`.scaled_limit_kernel`), since an online generator
re-plans every control cycle.
"""

from __future__ import annotations

import numpy as np

from ..validation import FloatArray
from .cruise_kernel import cruise_profile_kernel
from .scaled_limit_kernel import scaled_limit_kernel
from .state_profiles import MAX_PROFILES, WORK_SIZE

__all__ = ["cruise_profile", "cruise_profile_reference", "scaled_limit_profile", "velocity_change"]

_GRID = 257
_BISECT = 100


def velocity_change(v: FloatArray, a: FloatArray, vt: FloatArray, a_max: float, a_min: float, j: float,
                    *, to_state: bool = False) -> tuple[FloatArray, FloatArray]:
    """Fastest change between ``(v, a)`` and ``(vt, 0)``: durations and jerks, shape (..., 3).

    ``to_state=False``: from ``(v, a)`` to ``(vt, 0)``; ``True``: from ``(vt, 0)`` to
    ``(v, a)``. Segments: jerk ±j, a plateau on the acceleration limit, jerk ∓j.
    """
    v, a, vt = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in (v, a, vt)))
    if to_state:  # time reversal: (vt,0) → (v,a) is the reverse of (v,−a) → (vt,0), whose
        # accelerations are negated: bounded by [−a_max, −a_min] (matters for asymmetric limits)
        t, jk = velocity_change(v, -a, vt, -a_min, -a_max, j)
        return t[..., ::-1], jk[..., ::-1]
    up = vt >= v + a * np.abs(a) / (2.0 * j)
    s = np.where(up, 1.0, -1.0)
    # mirror down moves to up moves: (v, a, vt) → (−v, −a, −vt) with limits swapped
    am = np.where(up, a_max, -a_min)
    va, aa, vta = s * v, s * a, s * vt
    ap2 = 0.5 * aa * aa + j * (vta - va)
    ap = np.sqrt(np.maximum(ap2, 0.0))
    plateau = ap > am
    t1 = np.where(plateau, (am - aa) / j, (ap - aa) / j)
    t2 = np.where(plateau, (vta - va - am * am / j + 0.5 * aa * aa / j) / am, 0.0)
    t3 = np.where(plateau, am / j, ap / j)
    t = np.maximum(np.stack([t1, t2, t3], axis=-1), 0.0)
    jk = np.stack([s * j, 0.0 * s, -s * j], axis=-1)
    return t, jk


def _run(t: FloatArray, jk: FloatArray, p: FloatArray, v: FloatArray, a: FloatArray):
    for k in range(t.shape[-1]):
        d, jj = t[..., k], jk[..., k]
        p = p + d * (v + d * (0.5 * a + d * jj / 6.0))
        v = v + d * (a + 0.5 * d * jj)
        a = a + d * jj
    return p, v, a


def _family(pd: float, v0: float, a0: float, vf: float, af: float, vc: FloatArray, a_max: float, a_min: float,
            j: float) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    t1, j1 = velocity_change(v0, a0, vc, a_max, a_min, j)
    t2, j2 = velocity_change(vf, af, vc, a_max, a_min, j, to_state=True)
    p1, _, _ = _run(t1, j1, 0.0, v0, a0)
    p2, _, _ = _run(t2, j2, 0.0, vc, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        tc = (pd - p1 - p2) / vc
    dur = t1.sum(-1) + t2.sum(-1) + tc
    return dur, tc, t1, j1, np.stack([t2, j2])


def _zero_cruise(pd: float, v0: float, a0: float, vf: float, af: float, vc: FloatArray, gap: FloatArray,
                 a_max: float, a_min: float, j: float) -> FloatArray:
    """Cruise velocities where the two velocity changes alone cover ``pd`` (bisection)."""
    same = np.sign(vc[:-1]) == np.sign(vc[1:])
    br = np.flatnonzero(same & (gap[:-1] * gap[1:] <= 0.0))
    lo, hi, glo = vc[br], vc[br + 1], gap[br]
    for _ in range(_BISECT):
        mid = 0.5 * (lo + hi)
        _, tcm, _, _, _ = _family(pd, v0, a0, vf, af, mid, a_max, a_min, j)
        gm = tcm * mid
        left = gm * glo <= 0.0
        hi = np.where(left, mid, hi)
        lo = np.where(left, lo, mid)
        glo = np.where(left, glo, gm)
    # both ends: the one with tc ≥ 0 bounds the valid stretch
    return np.concatenate([lo, hi])


def cruise_profile(pd: float, v0: float, a0: float, vf: float, af: float, duration: float, v_max: float,
                   v_min: float, a_max: float, a_min: float, j: float) -> tuple[FloatArray, FloatArray] | None:
    """Seven segments (durations, jerks; shape (7,) each) lasting exactly ``duration``, or None.

    The start state must be inside the limits (after any brake) and the target reachable.
    Compiled (:func:`~.cruise_kernel.cruise_profile_kernel`); the same as
    :func:`cruise_profile_reference`.
    """
    t, jk = np.empty(7), np.empty(7)
    if not cruise_profile_kernel(float(pd), float(v0), float(a0), float(vf), float(af), float(duration),
                                 float(v_max), float(v_min), float(a_max), float(a_min), float(j), t, jk):
        return None
    return t, jk


def cruise_profile_reference(pd: float, v0: float, a0: float, vf: float, af: float, duration: float,
                             v_max: float, v_min: float, a_max: float, a_min: float,
                             j: float) -> tuple[FloatArray, FloatArray] | None:
    """The numpy reference of :func:`cruise_profile` (the same steps over arrays)."""
    g = np.linspace(0.0, 1.0, _GRID)[1:] ** 2
    vc = np.unique(np.concatenate([v_min * g[::-1], v_max * g, [v0, vf]]))
    vc = vc[(vc != 0.0) & (vc <= v_max) & (vc >= v_min)]
    # the zero-cruise peaks (tc = 0) end the valid stretches of the family: add them exactly
    _, tc, _, _, _ = _family(pd, v0, a0, vf, af, vc, a_max, a_min, j)
    vc = np.unique(np.concatenate([vc, _zero_cruise(pd, v0, a0, vf, af, vc, tc * vc, a_max, a_min, j)]))
    dur, tc, _, _, _ = _family(pd, v0, a0, vf, af, vc, a_max, a_min, j)
    g_ = np.where(tc >= -1e-12, dur - duration, np.nan)
    same_sign = np.sign(vc[:-1]) == np.sign(vc[1:])
    br = np.flatnonzero(same_sign & (g_[:-1] * g_[1:] <= 0.0))
    if br.size == 0:
        return None
    k = br[np.argmax(np.abs(vc[br]) + np.abs(vc[br + 1]))]
    lo, hi, glo = vc[k], vc[k + 1], g_[k]
    for _ in range(_BISECT):
        mid = 0.5 * (lo + hi)
        d, tcm, _, _, _ = _family(pd, v0, a0, vf, af, np.array([mid]), a_max, a_min, j)
        gm = d[0] - duration if tcm[0] >= -1e-12 else np.nan
        if not np.isfinite(gm):
            break
        if gm * glo <= 0.0:
            hi = mid
        else:
            lo, glo = mid, gm
        if hi - lo <= 1e-16 * max(abs(lo), abs(hi)):
            break
    best = None
    for x in (lo, hi, 0.5 * (lo + hi)):
        d, tcx, t1, j1, t2j2 = _family(pd, v0, a0, vf, af, np.array([x]), a_max, a_min, j)
        err = abs(d[0] - duration)
        if tcx[0] >= -1e-12 and (best is None or err < best[0]):
            t = np.concatenate([t1[0], [tcx[0]], t2j2[0, 0]])  # cruise from the position: exact end
            jk = np.concatenate([j1[0], [0.0], t2j2[1, 0]])
            best = (err, t, jk)
    if best is None or best[0] > 1e-9 * max(duration, 1.0) or best[1][3] < -1e-12:
        return None
    t = best[1]
    t[3] = max(t[3], 0.0)
    return t, best[2]


def _reduction_grids(af: float, a_max: float, a_min: float) -> tuple[FloatArray, FloatArray]:
    """The jerk and acceleration reduction factors tried first (48 each, up to 1)."""
    a_floor = max(abs(af) / a_max if af > 0 else abs(af) / -a_min, 0.0)
    return np.geomspace(1e-3, 1.0, 48), np.geomspace(max(a_floor, 1e-3) * (1 + 1e-9), 1.0, 48)


def scaled_limit_profile(pd: float, v0: float, a0: float, vf: float, af: float, duration: float, v_max: float,
                         v_min: float, a_max: float, a_min: float, j: float) -> tuple[FloatArray, FloatArray] | None:
    """Nine segments (brake + profile; durations, jerks) lasting exactly ``duration``, or None.

    An extremal profile under reduced jerk (then acceleration) limits, on any branch of
    extremal durations (:func:`~.scaled_limit_kernel.scaled_limit_kernel`, compiled).
    """
    grid_j, grid_a = _reduction_grids(af, a_max, a_min)
    seg_t, seg_j = np.empty(9), np.empty(9)
    if not scaled_limit_kernel(float(pd), float(v0), float(a0), float(vf), float(af), float(duration),
                               float(v_max), float(v_min), float(a_max), float(a_min), float(j), grid_j, grid_a,
                               seg_t, seg_j, np.empty(3), np.empty((MAX_PROFILES, 7)), np.empty((MAX_PROFILES, 7)),
                               np.empty(MAX_PROFILES), np.empty(5), np.empty(WORK_SIZE)):
        return None
    return seg_t, seg_j
