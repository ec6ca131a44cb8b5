"""Synchronised durations of jerk-limited state-to-state motions, many problems at once (numba).

Each axis's valid extremal profiles (:mod:`.state_profiles`) give its minimum duration
and the durations it cannot last exactly (at most two blocked open intervals). The
synchronised duration of a problem is the smallest duration, at least every axis's
minimum, that no axis has blocked — one of the axes' minima or the upper end of a
blocked interval (Berscheid & Kröger 2021, §IV; the same rule as Ruckig's).

:func:`batch_blocks` and :func:`batch_durations` loop over problems and axes in compiled
code: no Python loop per problem (:func:`batch_durations_parallel` splits large batches over
the cores). ``.py_func`` of each is the readable reference.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from .state_profiles import MAX_PROFILES, WORK_SIZE, axis_block, axis_profiles

__all__ = ["axis_solution", "batch_blocks", "batch_durations", "batch_durations_parallel", "sync_duration"]


@njit(cache=True, error_model="numpy")
def sync_duration(blocks: np.ndarray, t_start: float) -> float:
    """Smallest duration ≥ ``t_start`` and ≥ every axis's minimum that no axis has blocked.

    ``blocks`` (dof, 5) rows as :func:`~.state_profiles.axis_block` writes them (a row of
    nan is an axis that may last anything, e.g. one that stays put). Returns ``inf`` when
    none exists.
    """
    dof = blocks.shape[0]
    t_lo = t_start
    for k in range(dof):
        if blocks[k, 0] > t_lo:
            t_lo = blocks[k, 0]
    if not _blocked(blocks, t_lo):  # the common case: no allocation
        return t_lo
    cand = np.empty(3 * dof + 1)
    m = 0
    cand[m] = t_lo
    m += 1
    for k in range(dof):
        for c in (blocks[k, 2], blocks[k, 4]):
            if c >= t_lo and c < np.inf:
                cand[m] = c
                m += 1
    cand = np.sort(cand[:m])
    for i in range(m):
        if not _blocked(blocks, cand[i]):
            return cand[i]
    return np.inf


@njit(cache=True, error_model="numpy")
def _blocked(blocks: np.ndarray, t: float) -> bool:
    """Whether some axis cannot last exactly ``t``."""
    for k in range(blocks.shape[0]):
        if (blocks[k, 1] < t < blocks[k, 2]) or (blocks[k, 3] < t < blocks[k, 4]):
            return True
    return False


@njit(cache=True, error_model="numpy")
def _axis_block(pd: float, v0: float, a0: float, vf: float, af: float, v_max: float, v_min: float,
                a_max: float, a_min: float, j: float, brake_out: np.ndarray, out_t: np.ndarray,
                out_j: np.ndarray, out_dir: np.ndarray, block: np.ndarray, ws: np.ndarray) -> int:
    if pd == 0.0 and v0 == 0.0 and a0 == 0.0 and vf == 0.0 and af == 0.0:
        block[0] = 0.0
        for i in range(1, 5):
            block[i] = np.nan  # stays put: any duration
        return -2
    n = axis_profiles(pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, brake_out, out_t, out_j, out_dir, ws)
    return axis_block(out_t, out_dir, n, brake_out[0] + brake_out[2], block, ws)


@njit(cache=True, error_model="numpy")
def batch_blocks(h: np.ndarray, v0: np.ndarray, a0: np.ndarray, vf: np.ndarray, af: np.ndarray,
                 v_max: np.ndarray, v_min: np.ndarray, a_max: np.ndarray, a_min: np.ndarray,
                 j: np.ndarray) -> np.ndarray:
    """Blocks (P, dof, 5) of every axis of every problem (arrays (P, dof); limits (dof,))."""
    p, dof = h.shape
    out = np.empty((p, dof, 5))
    brake_out = np.empty(3)
    out_t = np.empty((MAX_PROFILES, 7))
    out_j = np.empty((MAX_PROFILES, 7))
    out_dir = np.empty(MAX_PROFILES)
    ws = np.empty(WORK_SIZE)
    for i in range(p):
        for k in range(dof):
            _axis_block(h[i, k], v0[i, k], a0[i, k], vf[i, k], af[i, k], v_max[k], v_min[k], a_max[k], a_min[k],
                        j[k], brake_out, out_t, out_j, out_dir, out[i, k], ws)
    return out


@njit(cache=True, error_model="numpy")
def _problem_duration(i: int, h: np.ndarray, v0: np.ndarray, a0: np.ndarray, vf: np.ndarray, af: np.ndarray,
                      v_max: np.ndarray, v_min: np.ndarray, a_max: np.ndarray, a_min: np.ndarray, j: np.ndarray,
                      blocks: np.ndarray, brake_out: np.ndarray, out_t: np.ndarray, out_j: np.ndarray,
                      out_dir: np.ndarray, ws: np.ndarray) -> float:
    """Synchronised duration of problem ``i`` (``inf`` where an axis has no valid profile)."""
    bad = False
    for k in range(h.shape[1]):
        # _axis_block spelled out: through the wrapper the loop runs ~25 % slower
        pd, s0, s1, e0, e1 = h[i, k], v0[i, k], a0[i, k], vf[i, k], af[i, k]
        if pd == 0.0 and s0 == 0.0 and s1 == 0.0 and e0 == 0.0 and e1 == 0.0:
            blocks[k, 0] = 0.0
            for q in range(1, 5):
                blocks[k, q] = np.nan  # stays put: any duration
            continue
        n = axis_profiles(pd, s0, s1, e0, e1, v_max[k], v_min[k], a_max[k], a_min[k], j[k], brake_out, out_t,
                          out_j, out_dir, ws)
        if axis_block(out_t, out_dir, n, brake_out[0] + brake_out[2], blocks[k], ws) == -1:
            bad = True
    return np.inf if bad else sync_duration(blocks, 0.0)


@njit(cache=True, error_model="numpy")
def batch_durations(h: np.ndarray, v0: np.ndarray, a0: np.ndarray, vf: np.ndarray, af: np.ndarray,
                    v_max: np.ndarray, v_min: np.ndarray, a_max: np.ndarray, a_min: np.ndarray,
                    j: np.ndarray) -> np.ndarray:
    """Synchronised duration (P,) of each problem; ``inf`` where an axis has no valid profile."""
    p, dof = h.shape
    out = np.empty(p)
    blocks = np.empty((dof, 5))
    brake_out = np.empty(3)
    out_t = np.empty((MAX_PROFILES, 7))
    out_j = np.empty((MAX_PROFILES, 7))
    out_dir = np.empty(MAX_PROFILES)
    ws = np.empty(WORK_SIZE)
    for i in range(p):
        out[i] = _problem_duration(i, h, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, blocks, brake_out, out_t,
                                   out_j, out_dir, ws)
    return out


#: Problems per parallel chunk: each chunk owns its scratch arrays.
_CHUNK = 256


@njit(cache=True, parallel=True, error_model="numpy")
def batch_durations_parallel(h: np.ndarray, v0: np.ndarray, a0: np.ndarray, vf: np.ndarray, af: np.ndarray,
                             v_max: np.ndarray, v_min: np.ndarray, a_max: np.ndarray, a_min: np.ndarray,
                             j: np.ndarray) -> np.ndarray:
    """:func:`batch_durations` over all cores (chunks of problems in parallel; same results)."""
    p, dof = h.shape
    out = np.empty(p)
    chunks = (p + _CHUNK - 1) // _CHUNK
    for c in prange(chunks):
        blocks = np.empty((dof, 5))
        brake_out = np.empty(3)
        out_t = np.empty((MAX_PROFILES, 7))
        out_j = np.empty((MAX_PROFILES, 7))
        out_dir = np.empty(MAX_PROFILES)
        ws = np.empty(WORK_SIZE)
        for i in range(c * _CHUNK, min(p, (c + 1) * _CHUNK)):
            out[i] = _problem_duration(i, h, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, blocks, brake_out,
                                       out_t, out_j, out_dir, ws)
    return out


@njit(cache=True, error_model="numpy")
def axis_solution(pd: float, v0: float, a0: float, vf: float, af: float, v_max: float, v_min: float,
                  a_max: float, a_min: float, j: float, brake_out: np.ndarray, out_t: np.ndarray,
                  out_j: np.ndarray, out_dir: np.ndarray, block: np.ndarray, ws: np.ndarray) -> tuple[int, int]:
    """One axis: its brake, valid profiles (count returned) and block; returns (count, fastest)."""
    if pd == 0.0 and v0 == 0.0 and a0 == 0.0 and vf == 0.0 and af == 0.0:
        _axis_block(pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, brake_out, out_t, out_j, out_dir, block, ws)
        return 0, -2
    n = axis_profiles(pd, v0, a0, vf, af, v_max, v_min, a_max, a_min, j, brake_out, out_t, out_j, out_dir, ws)
    best = axis_block(out_t, out_dir, n, brake_out[0] + brake_out[2], block, ws)
    return n, best
