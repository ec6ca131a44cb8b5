"""Multi-axis jerk-limited motion from any state to any state, synchronised in time.

Each axis: its brake (:mod:`.brake`), its valid extremal profiles and blocked durations
(:mod:`.state_profiles`, compiled). The motion lasts the smallest duration every axis can
last exactly (:func:`~.state_sync.sync_duration`); the axis that sets it keeps the profile
of that duration, and every other axis gets a profile lasting exactly as long
(:func:`~.fixed_duration_profile.cruise_profile`). The result is a piecewise-cubic
:class:`~.piecewise.PiecewisePolynomial` of nine pieces per axis (two brake pieces, seven
profile segments).
"""

from __future__ import annotations

import numpy as np

from ..errors import LimitViolation
from ..limits import Binding, JointLimits
from ..validation import FloatArray
from .fixed_duration_profile import cruise_profile, scaled_limit_profile
from .piecewise import PiecewisePolynomial
from .state_profiles import MAX_PROFILES, WORK_SIZE
from .state_sync import axis_solution, sync_duration
from .time_optimal_profile import segments_to_coeffs

__all__ = ["StatePlan", "plan_state_to_state"]

_SAME_T = 1e-12  # relative: a profile of "the" duration


class StatePlan:
    """Per-axis segments of a synchronised state-to-state motion (arrays (dof, 9)).

    ``durations`` (s), ``jerk`` (rad/s³); ``duration`` the common duration (s);
    ``min_durations`` each axis's own minimum (s); ``brake_time`` each axis's brake (s);
    ``binding`` the limit that set the duration (a :class:`~motionstack.limits.Binding`,
    joint from 1; ``None`` for a given duration or no motion).
    """

    __slots__ = ("durations", "jerk", "duration", "min_durations", "brake_time", "binding")

    def __init__(self, durations: FloatArray, jerk: FloatArray, duration: float, min_durations: FloatArray,
                 brake_time: FloatArray, binding: Binding | None) -> None:
        self.durations = durations
        self.jerk = jerk
        self.duration = duration
        self.min_durations = min_durations
        self.brake_time = brake_time
        self.binding = binding

    def trajectory(self, q0: FloatArray, v0: FloatArray, a0: FloatArray) -> PiecewisePolynomial:
        """The piecewise-cubic trajectory of these segments from ``(q0, v0, a0)``."""
        d = self.durations
        q = np.empty_like(d)
        v = np.empty_like(d)
        acc = np.empty_like(d)
        qk, vk, ak = (np.asarray(x, dtype=np.float64).copy() for x in (q0, v0, a0))
        for k in range(d.shape[1]):  # a loop over the 9 segments, never over samples
            q[:, k], v[:, k], acc[:, k] = qk, vk, ak
            t, jk = d[:, k], self.jerk[:, k]
            qk = qk + t * (vk + t * (0.5 * ak + t * jk / 6.0))
            vk = vk + t * (ak + 0.5 * t * jk)
            ak = ak + t * jk
        breaks, coeffs = segments_to_coeffs(d, q, v, acc, self.jerk)
        breaks[:, -1] = self.duration
        breaks[:, :-1] = np.minimum(breaks[:, :-1], self.duration)
        return PiecewisePolynomial(breaks, coeffs)


def _shape_binding(t: FloatArray) -> str:
    if t[3] > 0.0:
        return "velocity"
    if t[1] > 0.0 or t[5] > 0.0:
        return "acceleration"
    return "jerk"


def plan_state_to_state(h: FloatArray, v0: FloatArray, a0: FloatArray, v1: FloatArray, a1: FloatArray,
                        v_max: FloatArray, v_min: FloatArray, a_max: FloatArray, a_min: FloatArray, j: FloatArray,
                        *, duration: float | None = None, limits: JointLimits | None = None) -> StatePlan:
    """Segments of the time-optimal synchronised motion (all arrays shape (dof,)).

    Raises
    ------
    LimitViolation
        An axis whose target state no profile reaches within the limits, or that cannot
        last the common duration exactly (joints numbered from 1; the limits' repr given).
    """
    dof = h.shape[0]
    brake_out = np.empty(3)
    out_t = np.empty((MAX_PROFILES, 7))
    out_j = np.empty((MAX_PROFILES, 7))
    out_dir = np.empty(MAX_PROFILES)
    ws = np.empty(WORK_SIZE)
    blocks = np.empty((dof, 5))
    profiles = []
    for k in range(dof):  # a loop over axes: each axis's case analysis is compiled
        n, best = axis_solution(h[k], v0[k], a0[k], v1[k], a1[k], v_max[k], v_min[k], a_max[k], a_min[k], j[k],
                                brake_out, out_t, out_j, out_dir, blocks[k], ws)
        if best == -1:
            raise LimitViolation(
                f"joint {k + 1}: no jerk-limited profile reaches the target state (v1={float(v1[k])!r}, "
                f"a1={float(a1[k])!r}) within the limits — hint: a target velocity and acceleration "
                f"must be reachable without exceeding the velocity limit; limits {limits!r}"
            )
        profiles.append((n, best, brake_out.copy(), out_t[:n].copy(), out_j[:n].copy()))
    t_min = np.where(np.isnan(blocks[:, 1]) & (blocks[:, 0] == 0.0), 0.0, blocks[:, 0])
    t_sync = float(sync_duration(blocks, 0.0 if duration is None else float(duration)))
    if not np.isfinite(t_sync):
        raise LimitViolation(f"no common duration for the joints' state-to-state profiles — limits {limits!r}")
    durations = np.zeros((dof, 9))
    jerk = np.zeros((dof, 9))
    brake_time = np.zeros(dof)
    slowest = int(np.argmax(t_min))
    binding: Binding | None = None
    for k, (_n, best, brk, pt, pj) in enumerate(profiles):
        if best == -2:  # stays put
            durations[k, 8] = t_sync
            continue
        tb = brk[0] + brk[2]
        brake_time[k] = tb
        durations[k, 0], jerk[k, 0], durations[k, 1] = brk[0], brk[1], brk[2]
        sums = pt.sum(axis=1) + tb
        match = np.flatnonzero(np.abs(sums - t_sync) <= _SAME_T * max(t_sync, 1e-3))
        if match.size:
            i = int(match[0]) if best not in match else best
            durations[k, 2:], jerk[k, 2:] = pt[i], pj[i]
        else:
            p, v, a = _after_brake(h[k], v0[k], a0[k], brk)
            seg = cruise_profile(h[k] - p, v, a, v1[k], a1[k], t_sync - tb, v_max[k], v_min[k], a_max[k],
                                 a_min[k], j[k])
            if seg is None:
                full = scaled_limit_profile(h[k], v0[k], a0[k], v1[k], a1[k], t_sync, v_max[k], v_min[k],
                                            a_max[k], a_min[k], j[k])
                if full is not None:
                    durations[k], jerk[k] = full
                    brake_time[k] = full[0][0] + full[0][1]
                    seg = (full[0][2:], full[1][2:])
            if seg is None:
                raise LimitViolation(
                    f"joint {k + 1} cannot be timed to last exactly {t_sync:.9g} s from its start state to "
                    f"its target state — limits {limits!r}"
                )
            durations[k, 2:], jerk[k, 2:] = seg
        if k == slowest:
            binding = Binding(_shape_binding(durations[k, 2:]), k + 1)
    if duration is not None and t_sync > float(np.max(t_min)) * (1 + _SAME_T):
        binding = None  # a given duration
    elif t_sync > float(np.max(t_min)) * (1 + _SAME_T):
        binding = Binding("synchronization", None)
    return StatePlan(durations, jerk, t_sync, t_min, brake_time, binding)


def _after_brake(h: float, v0: float, a0: float, brk: FloatArray) -> tuple[float, float, float]:
    t1, jb, t2 = brk
    p = t1 * (v0 + t1 * (0.5 * a0 + t1 * jb / 6.0))
    v = v0 + t1 * (a0 + 0.5 * t1 * jb)
    a = a0 + t1 * jb
    p += t2 * (v + 0.5 * t2 * a)
    v += t2 * a
    return p, v, a
