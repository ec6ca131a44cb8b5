"""Pass states at waypoints that make a jerk-limited motion through them near time-optimal.

A motion through waypoints is a chain of state-to-state segments: segment ``i``
goes from waypoint ``i`` with pass state ``(v_i, a_i)`` to waypoint ``i + 1`` with
``(v_{i+1}, a_{i+1})``, synchronised and time-optimal
(:func:`~motionstack.timing.state_sync.batch_durations`). The total time is the sum of
the segment durations, so a pass state only moves the two segments beside it.

:class:`PassStateSpace` maps free coordinates ``u ∈ [-1, 1]`` to pass states that every
jerk-limited profile can leave and reach inside the limits (``|a| ≤ a_max`` and
``|v| + a²/(2 j) ≤ v_max``: a state with more velocity "in the direction of its
acceleration" would have to overshoot the velocity limit). :func:`optimise_pass_states`
starts from a few heuristic states (rest; the direction-consistent passes of the
stop-at-every-waypoint timing) and runs a batched coordinate pattern search on the exact
total time: each sweep evaluates every ± step of every free coordinate of every other
waypoint (two segments each) in one compiled batch, applies the best move per waypoint
and adapts the step per coordinate. The objective is the exact synchronised duration,
not a smoothed surrogate; how close it gets to the optimum is measured in
``bench/waypoints.py`` (against differential evolution and a lower bound).
"""

from __future__ import annotations

import numpy as np

from ..timing import batch_durations
from ..validation import FloatArray

__all__ = ["PassStateSpace", "heuristic_starts", "optimise_pass_states", "total_durations"]

_EDGE = 1e-9  # relative margin inside the leave-and-reach set of pass states
_STEP0 = 0.5  # initial pattern step, in units of the coordinate range [-1, 1]
_STEP_TOL = 1e-5  # pattern search stops when every step is below this
_MAX_SWEEPS = 600
_GAIN = 1e-12  # s: a move must gain at least this much to count


class PassStateSpace:
    """The free pass velocities/accelerations of a waypoint chain as coordinates in [-1, 1].

    Parameters
    ----------
    h : ndarray, shape (S, dof)
        Displacement of each of the S = W + 1 segments, rad.
    start, end : tuple of ndarray, shape (dof,)
        ``(v, a)`` at the start and at the end, rad/s and rad/s².
    vel_given, acc_given : ndarray, shape (W, dof)
        Given pass velocities (rad/s) and accelerations (rad/s²); NaN where free.
    v, a, j : ndarray, shape (dof,)
        Velocity, acceleration and jerk limits (symmetric: the pass states stay within ±v, ±a).
    signed : tuple of ndarray, optional
        ``(v_max, v_min, a_max, a_min, j)`` the segments are planned with (asymmetric
        limits); default the symmetric ones.
    """

    def __init__(self, h: FloatArray, start: tuple[FloatArray, FloatArray], end: tuple[FloatArray, FloatArray],
                 vel_given: FloatArray, acc_given: FloatArray, v: FloatArray, a: FloatArray, j: FloatArray,
                 signed: tuple[FloatArray, ...] | None = None) -> None:
        self.h = np.ascontiguousarray(h, dtype=np.float64)
        self.start, self.end = start, end
        self.v, self.a, self.j = v, a, j
        self.vel_given, self.acc_given = vel_given, acc_given
        self.free = np.stack([np.isnan(vel_given), np.isnan(acc_given)], axis=-1)  # (W, dof, 2)
        w_cap = np.minimum(a, np.sqrt(2.0 * j * v))
        v_known = np.where(np.isnan(vel_given), 0.0, np.abs(vel_given))
        self.acc_cap = np.minimum(w_cap, np.sqrt(2.0 * j * np.maximum(v - v_known, 0.0))) * (1.0 - _EDGE)
        self.lims = [np.ascontiguousarray(x, dtype=np.float64) for x in (v, -v, a, -a, j)]
        if signed is not None:  # the segments plan with the signed bounds; pass states stay inside ±v, ±a
            self.lims = [np.ascontiguousarray(x, dtype=np.float64) for x in signed]
        self.signed = signed

    def pinned(self, rows: list[int], joints: int | slice) -> PassStateSpace:
        """The same space with the free pass states of waypoint ``rows``, ``joints`` fixed at rest."""
        vel, acc = self.vel_given.copy(), self.acc_given.copy()
        for given in (vel, acc):
            block = given[rows, joints]
            given[rows, joints] = np.where(np.isnan(block), 0.0, block)
        return PassStateSpace(self.h, self.start, self.end, vel, acc, self.v, self.a, self.j, self.signed)

    @property
    def shape(self) -> tuple[int, int, int]:
        """(W, dof, 2): waypoints, joints, (velocity, acceleration)."""
        return self.free.shape  # type: ignore[return-value]

    def states(self, u: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Pass velocities and accelerations (..., W, dof) of coordinates ``u`` (..., W, dof, 2)."""
        acc = np.where(self.free[..., 1], u[..., 1] * self.acc_cap, self.acc_given)
        room = np.maximum(self.v - acc * acc / (2.0 * self.j), 0.0) * (1.0 - _EDGE)
        vel = np.where(self.free[..., 0], u[..., 0] * room, self.vel_given)
        return vel, acc

    def chain(self, u: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Velocities and accelerations at every point (C, W + 2, dof), start and end included."""
        vel, acc = self.states(u)
        c, dof = vel.shape[0], vel.shape[-1]
        full_v = np.empty((c, vel.shape[1] + 2, dof))
        full_a = np.empty_like(full_v)
        full_v[:, 0], full_a[:, 0] = self.start
        full_v[:, -1], full_a[:, -1] = self.end
        full_v[:, 1:-1], full_a[:, 1:-1] = vel, acc
        return full_v, full_a

    def segment_durations(self, full_v: FloatArray, full_a: FloatArray, seg: FloatArray) -> FloatArray:
        """Synchronised durations (C,) of segment ``seg[c]`` of chain ``c`` (one batch)."""
        r = np.arange(full_v.shape[0])
        return batch_durations(np.ascontiguousarray(self.h[seg]), full_v[r, seg], full_a[r, seg],
                               full_v[r, seg + 1], full_a[r, seg + 1], *self.lims)


def total_durations(space: PassStateSpace, u: FloatArray) -> FloatArray:
    """Total time (C,) of candidate coordinates ``u`` (C, W, dof, 2), s; ``inf`` if unsolvable."""
    full_v, full_a = space.chain(u)
    c, s = u.shape[0], space.h.shape[0]
    seg = np.tile(np.arange(s), c)
    rows = np.repeat(np.arange(c), s)
    t = batch_durations(np.ascontiguousarray(space.h[seg]), np.ascontiguousarray(full_v[rows, seg]),
                        np.ascontiguousarray(full_a[rows, seg]), np.ascontiguousarray(full_v[rows, seg + 1]),
                        np.ascontiguousarray(full_a[rows, seg + 1]), *space.lims)
    return t.reshape(c, s).sum(axis=1)


def heuristic_starts(space: PassStateSpace) -> FloatArray:
    """Candidate start coordinates (C, W, dof, 2): rest, and direction-consistent passes.

    Each joint passes a waypoint where it keeps its direction at a multiple of the lower
    of its mean velocities over the two stop-at-every-waypoint segments beside it (0 where
    it reverses or stays), clipped to the limit.
    """
    w, dof, _ = space.shape
    zero = np.zeros((1, w, dof, 2))
    if w == 0:
        return zero
    full_v, full_a = space.chain(zero)
    s = space.h.shape[0]
    t_stop = space.segment_durations(np.repeat(full_v, s, axis=0), np.repeat(full_a, s, axis=0), np.arange(s))
    with np.errstate(divide="ignore", invalid="ignore"):
        mean = np.where(t_stop[:, None] > 0.0, space.h / t_stop[:, None], 0.0)
    h_in, h_out = space.h[:-1], space.h[1:]
    same = (np.sign(h_in) == np.sign(h_out)) & (h_in != 0.0)
    speed = np.minimum(np.abs(mean[:-1]), np.abs(mean[1:]))
    out = [zero[0]]
    for factor in (1.0, 1.5, 2.0):
        u = np.zeros((w, dof, 2))
        u[..., 0] = np.where(same, np.sign(h_in) * np.minimum(factor * speed / space.v, 1.0), 0.0)
        out.append(u)
    return np.stack(out)


def optimise_pass_states(space: PassStateSpace, *, starts: FloatArray | None = None, max_sweeps: int = _MAX_SWEEPS,
                         step_tol: float = _STEP_TOL) -> tuple[FloatArray, float]:
    """Coordinates ``u`` (W, dof, 2) of near time-optimal pass states and their total time (s).

    A batched coordinate pattern search on the exact total time from the best of
    ``starts`` (C, W, dof, 2) — by default the heuristic ones of :func:`heuristic_starts`,
    rest at every waypoint among them, so the result is never slower than stopping.
    """
    starts = heuristic_starts(space) if starts is None else np.asarray(starts, dtype=np.float64)
    totals = total_durations(space, starts)
    best = int(np.argmin(totals))
    u = starts[best].copy()
    w, dof, _ = space.shape
    free_idx = np.argwhere(space.free)  # (n, 3): waypoint, joint, component
    if w == 0 or free_idx.shape[0] == 0:
        return u, float(totals[best])
    step = np.where(space.free, _STEP0, 0.0)
    for sweep in range(max_sweeps):
        active = free_idx[(free_idx[:, 0] % 2 == sweep % 2) & (step[tuple(free_idx.T)] >= step_tol)]
        if active.shape[0] == 0:
            if step.max() < step_tol:
                break
            continue
        _pattern_sweep(space, u, step, active)
    full_v, full_a = space.chain(u[None])
    s = space.h.shape[0]
    t = space.segment_durations(np.repeat(full_v, s, axis=0), np.repeat(full_a, s, axis=0), np.arange(s))
    return u, float(np.sum(t))


def _pattern_sweep(space: PassStateSpace, u: FloatArray, step: FloatArray, active: np.ndarray) -> None:
    """One sweep over the free coordinates ``active`` (waypoints of one parity): in place."""
    n = active.shape[0]
    wps = np.unique(active[:, 0])
    cand = np.broadcast_to(u, (2 * n + wps.shape[0],) + u.shape).copy()
    i, k, m = active.T
    sign = np.concatenate([np.ones(n), -np.ones(n)])
    rows = np.arange(2 * n)
    ii, kk, mm = np.tile(i, 2), np.tile(k, 2), np.tile(m, 2)
    cand[rows, ii, kk, mm] = np.clip(cand[rows, ii, kk, mm] + sign * step[ii, kk, mm], -1.0, 1.0)
    wp_of = np.concatenate([ii, wps])  # the waypoint each candidate moves (bases last)
    full_v, full_a = space.chain(cand)
    # waypoint w (0-based) sits between segment w (before) and w + 1 (after)
    local = space.segment_durations(full_v, full_a, wp_of) + space.segment_durations(full_v, full_a, wp_of + 1)
    base = dict(zip(wps.tolist(), local[2 * n:].tolist(), strict=True))
    moved = local[:2 * n]
    gain = np.array([base[int(x)] for x in ii]) - moved
    improved = np.zeros(u.shape, dtype=bool)
    for wp in wps:  # a loop over waypoints (≤ W/2), not samples
        sel = np.flatnonzero((ii == wp) & (gain > _GAIN))
        if sel.size:
            c = int(sel[np.argmax(gain[sel])])
            u[ii[c], kk[c], mm[c]] = cand[c, ii[c], kk[c], mm[c]]
            improved[ii[c], kk[c], mm[c]] = True
    hit = improved[i, k, m]
    moved_wp = np.isin(i, [int(x) for x in wps if improved[int(x)].any()])
    step[i[hit], k[hit], m[hit]] = np.minimum(2.0 * step[i[hit], k[hit], m[hit]], 1.0)
    shrink = ~hit & ~moved_wp
    step[i[shrink], k[shrink], m[shrink]] *= 0.5
