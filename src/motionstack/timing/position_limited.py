"""Position limits planned, not just checked: state-to-state motions that stay in each joint's range.

A time-optimal jerk-limited profile from a start state (:mod:`.state_motion`) can leave a
joint's range ``[position_min, position_max]``: a start velocity or acceleration toward
a limit, or a target near it, makes it overshoot (Ruckig's free version ignores position
limits). :func:`keep_in_range` replans such a motion:

1. **Per joint, the fastest profile that stays inside** (:func:`limited_optimum`). A
   time-optimal motion in the range either keeps clear of both ends — it is then one of
   the axis's extremal profiles, the fastest that stays inside — or it touches an end
   with zero velocity; it is then two time-optimal legs joined at the touch state, and
   its duration is minimised over the touch acceleration
   (:func:`~.position_excursion.best_touch`). The best of these is the joint's minimum.
2. **No profile can stay inside** when even the hardest brake — jerk at its limit toward
   the acceleration limit that turns the motion, then that acceleration — leaves the
   range (:func:`brake_reach`; every other jerk history has a higher velocity at every
   instant until it stops, hence a larger excursion), or when the target state, run
   backwards in time, must come from beyond an end: :class:`~motionstack.LimitViolation`
   naming the joint, the overshoot and a hint.
3. **Synchronisation**: the common duration is the smallest that every joint can last
   exactly inside its range. Joints whose own optimum stays inside keep their blocked
   intervals (:mod:`.state_sync`); a position-limited joint counts from its limited
   minimum with no blocked interval assumed, and every joint's profile of the common
   duration is checked to stay inside. A joint that cannot last it (its time-optimal
   legs, then the fixed-duration families on either leg, then a rest at a range end or
   at its natural stop with a dwell — a family that lasts any longer duration) moves
   the duration up: a geometric scan and a bisection (:data:`BISECT` steps) to the
   first duration it can last, then the next one no joint has blocked.

When the motion of :func:`~.state_motion.plan_state_to_state` stays inside, it is
returned unchanged (the durations stay Ruckig's).
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import LimitViolation
from ..limits import Binding, JointLimits
from ..validation import FloatArray
from .cruise_kernel import velocity_change
from .fixed_duration_profile import cruise_profile, scaled_limit_profile
from .position_excursion import LEG, SAME_STATE, best_touch, end_state, excursion, leg, polish
from .state_motion import StatePlan
from .state_profiles import MAX_PROFILES, WORK_SIZE
from .state_sync import axis_solution, sync_duration

__all__ = ["BISECT", "brake_reach", "keep_in_range", "limited_optimum", "position_tolerance"]

BISECT = 24  # bisection steps on a duration a stretched joint cannot last (relative 1e-7 of the scan step)
_SAME_T = 1e-12  # relative: a profile of "the" duration
_FIXED_T = 1e-9  # relative: how exactly a fixed-duration family lasts its duration (as cruise_profile)
_SCAN = 1e-4  # first relative step of the duration scan (doubling)
_ATTEMPTS = 40


def position_tolerance(p_min: float, p_max: float) -> float:
    """Slack (rad) on a joint's range: 1e-10 of its span (at least of 1 rad)."""
    span = p_max - p_min if math.isfinite(p_max - p_min) else max(abs(p_min) if math.isfinite(p_min) else 0.0,
                                                                  abs(p_max) if math.isfinite(p_max) else 0.0)
    return 1e-10 * max(1.0, span)


def brake_reach(v0: float, a0: float, a_max: float, a_min: float, j: float, side: float) -> float:
    """Least excursion (rad, relative to the start) toward ``side`` (+1 up, −1 down) any motion has.

    The hardest brake: jerk ``∓j`` until the acceleration reaches the limit that turns the
    motion (``a_min`` for +1, ``a_max`` for −1), then that acceleration. Its velocity is
    the lowest any admissible motion can have at every instant until it stops, so its
    highest position is the lowest highest position of any motion from ``(v0, a0)``.
    """
    if side < 0:
        return -brake_reach(-v0, -a0, -a_min, -a_max, j, 1.0)
    jj = -j if a0 > a_min else j
    t1 = abs(a0 - a_min) / j
    best = 0.0
    disc = a0 * a0 - 2.0 * jj * v0  # v(t) = v0 + a0 t + jj t²/2 = 0
    if disc >= 0.0:
        sq = math.sqrt(disc)
        for s in ((-a0 + sq) / jj, (-a0 - sq) / jj):
            if 0.0 < s < t1:
                best = max(best, s * (v0 + s * (0.5 * a0 + s * jj / 6.0)))
    p1 = t1 * (v0 + t1 * (0.5 * a0 + t1 * jj / 6.0))
    v1 = v0 + t1 * (a0 + 0.5 * t1 * jj)
    best = max(best, p1)
    if v1 > 0.0:
        tau = v1 / -a_min
        best = max(best, p1 + tau * (v1 + 0.5 * a_min * tau))
    return best


class _Scratch:
    """Scratch arrays of :func:`~.state_sync.axis_solution` (one set per planning call)."""

    def __init__(self) -> None:
        self.brake_out = np.empty(3)
        self.out_t = np.empty((MAX_PROFILES, 7))
        self.out_j = np.empty((MAX_PROFILES, 7))
        self.out_dir = np.empty(MAX_PROFILES)
        self.block = np.empty(5)
        self.ws = np.empty(WORK_SIZE)

    def args(self) -> tuple[np.ndarray, ...]:
        return self.brake_out, self.out_t, self.out_j, self.out_dir, self.block, self.ws


class _Axis:
    """One joint's problem in absolute positions (rad, rad/s, rad/s², rad/s³)."""

    def __init__(self, k: int, p0: float, pf: float, v0: float, a0: float, vf: float, af: float, v_max: float,
                 v_min: float, a_max: float, a_min: float, j: float, p_min: float, p_max: float) -> None:
        self.k, self.p0, self.pf, self.v0, self.a0, self.vf, self.af = k, p0, pf, v0, a0, vf, af
        self.lim = (v_max, v_min, a_max, a_min, j)
        self.p_min, self.p_max = p_min, p_max
        self.tol = position_tolerance(p_min, p_max)

    def inside(self, v0: float, a0: float, p_start: float, seg: FloatArray, jerk: FloatArray) -> bool:
        lo, hi, _ = excursion(v0, a0, seg, jerk, seg.shape[0])
        return p_start + lo >= self.p_min - self.tol and p_start + hi <= self.p_max + self.tol

    def leg(self, p_a: float, v_a: float, a_a: float, p_b: float, v_b: float, a_b: float,
            scratch: _Scratch) -> tuple[float, FloatArray, FloatArray]:
        seg, jerk = np.zeros(LEG), np.zeros(LEG)
        d = leg(p_b - p_a, v_a, a_a, v_b, a_b, *self.lim, self.p_min - p_a - self.tol, self.p_max - p_a + self.tol,
                seg, jerk, *scratch.args())
        return d, seg, jerk


def _two_legs(first: tuple[FloatArray, FloatArray], second: tuple[FloatArray, FloatArray]) -> tuple[FloatArray, FloatArray]:
    return np.concatenate([first[0], second[0]]), np.concatenate([first[1], second[1]])


def _pad(seg: FloatArray, jerk: FloatArray) -> tuple[FloatArray, FloatArray]:
    return np.concatenate([seg, np.zeros(LEG)]), np.concatenate([jerk, np.zeros(LEG)])


def limited_optimum(ax: _Axis, scratch: _Scratch) -> tuple[float, FloatArray, FloatArray, float]:
    """The fastest motion of ``ax`` inside its range: ``(duration, seg, jerk, a_touch)`` (2·LEG segments).

    ``a_touch`` is nan when the motion touches no end.

    Raises
    ------
    LimitViolation
        No motion from the start state, or none into the target state, stays in the range.
    """
    _check_reach(ax)
    d, s, jk = ax.leg(ax.p0, ax.v0, ax.a0, ax.pf, ax.vf, ax.af, scratch)
    best = (d, *_pad(s, jk), np.nan)
    touching = _touch(ax)
    if touching is not None and touching[0] < best[0]:
        best = touching
    if not best[0] < np.inf:
        raise LimitViolation(
            f"joint {ax.k + 1}: no jerk-limited motion from the start state (v0={ax.v0!r}, a0={ax.a0!r}) to the "
            f"target {ax.pf!r} (v1={ax.vf!r}, a1={ax.af!r}) stays in the range [{ax.p_min!r}, {ax.p_max!r}] — "
            "hint: lower the start velocity toward the limit or move the target away from it"
        )
    return best


def _touch(ax: _Axis) -> tuple[float, FloatArray, FloatArray, float] | None:
    """The fastest two-leg motion through a touch of either end of the range: ``(T, seg, jerk, a_c)``."""
    best = None
    for side, bound in ((1.0, ax.p_max), (-1.0, ax.p_min)):
        if not math.isfinite(bound):
            continue
        seg, jerk = np.zeros(2 * LEG), np.zeros(2 * LEG)
        t, a_c = best_touch(side, ax.p0, ax.pf, ax.v0, ax.a0, ax.vf, ax.af, *ax.lim, ax.p_min, ax.p_max, ax.tol,
                            seg, jerk)
        if t < np.inf and (best is None or t < best[0]):
            best = (t, seg, jerk, a_c)
    return best


def _check_reach(ax: _Axis) -> None:
    v_max, v_min, a_max, a_min, j = ax.lim
    for what, v, a in (("start", ax.v0, ax.a0), ("target", -ax.vf, ax.af)):
        # the target state run backwards in time: velocity reversed, acceleration kept
        for side, bound, name in ((1.0, ax.p_max, "position_max"), (-1.0, ax.p_min, "position_min")):
            if not math.isfinite(bound):
                continue
            p = ax.p0 if what == "start" else ax.pf
            reach = p + brake_reach(v, a, a_max, a_min, j, side)
            over = (reach - bound) * side
            if over > ax.tol:
                if what == "start":
                    raise LimitViolation(
                        f"joint {ax.k + 1}: even the hardest brake from the start state (q0={ax.p0!r}, v0={ax.v0!r}, "
                        f"a0={ax.a0!r}) reaches {reach:.9g}, {over:.3g} beyond {name} = {bound!r} — hint: lower "
                        "the start velocity/acceleration toward the limit or start farther from it"
                    )
                raise LimitViolation(
                    f"joint {ax.k + 1}: the target state (q1={ax.pf!r}, v1={ax.vf!r}, a1={ax.af!r}) can only be "
                    f"reached from beyond {name} = {bound!r} (by {over:.3g} at least) — hint: move "
                    "the target away from the limit or lower its velocity away from it"
                )


def _standard(ax: _Axis, big_t: float, scratch: _Scratch) -> tuple[FloatArray, FloatArray] | None:
    """A profile lasting ``big_t`` as :func:`~.state_motion.plan_state_to_state` builds it, if inside."""
    v_max, v_min, a_max, a_min, j = ax.lim
    h = ax.pf - ax.p0
    n, best = axis_solution(h, ax.v0, ax.a0, ax.vf, ax.af, *ax.lim, *scratch.args())
    if best == -1:
        return None
    seg, jerk = np.zeros(LEG), np.zeros(LEG)
    if best == -2:
        seg[-1] = big_t
        return _pad(seg, jerk) if ax.inside(ax.v0, ax.a0, ax.p0, seg, jerk) else None
    brk = scratch.brake_out.copy()
    tb = brk[0] + brk[2]
    seg[0], jerk[0], seg[1] = brk
    sums = scratch.out_t[:n].sum(axis=1) + tb
    for i in np.flatnonzero(np.abs(sums - big_t) <= _SAME_T * max(big_t, 1e-3)):
        seg[2:], jerk[2:] = scratch.out_t[i], scratch.out_j[i]
        if ax.inside(ax.v0, ax.a0, ax.p0, seg, jerk):
            return _pad(seg, jerk)
    p, v, a = _after(ax.v0, ax.a0, seg[:2], jerk[:2])
    part = cruise_profile(h - p, v, a, ax.vf, ax.af, big_t - tb, *ax.lim)
    if part is not None:
        seg[2:], jerk[2:] = part
        if ax.inside(ax.v0, ax.a0, ax.p0, seg, jerk):
            return _pad(seg, jerk)
    full = scaled_limit_profile(h, ax.v0, ax.a0, ax.vf, ax.af, big_t, *ax.lim)
    if full is not None and ax.inside(ax.v0, ax.a0, ax.p0, *full):
        return _pad(*full)
    return None


def _after(v0: float, a0: float, seg: FloatArray, jerk: FloatArray) -> tuple[float, float, float]:
    p, v, a = 0.0, v0, a0
    for t, jk in zip(seg, jerk, strict=True):
        p += t * (v + t * (0.5 * a + t * jk / 6.0))
        v += t * (a + 0.5 * t * jk)
        a += t * jk
    return p, v, a


def _cruise_leg(ax: _Axis, p_a: float, v_a: float, a_a: float, p_b: float, v_b: float, a_b: float,
                big_t: float) -> tuple[FloatArray, FloatArray] | None:
    """A leg lasting exactly ``big_t`` by the cruise family (brake first if needed), if inside."""
    if big_t <= 0.0:
        return None
    seg, jerk = np.zeros(LEG), np.zeros(LEG)
    part = cruise_profile(p_b - p_a, v_a, a_a, v_b, a_b, big_t, *ax.lim)
    if part is None:
        return None
    seg[2:], jerk[2:] = part
    return (seg, jerk) if ax.inside(v_a, a_a, p_a, seg, jerk) else None


class _Stretch:
    """Every way one joint lasts a given duration inside its range (cheapest first)."""

    def __init__(self, ax: _Axis, optimum: tuple[float, FloatArray, FloatArray, float] | None,
                 scratch: _Scratch) -> None:
        self.ax, self.optimum, self.scratch = ax, optimum, scratch
        self._rests: list[tuple[float, FloatArray, FloatArray, FloatArray, FloatArray]] | None = None
        self._touch: tuple = None  # type: ignore[assignment]

    def touch(self) -> tuple[float, FloatArray, FloatArray, float] | None:
        """The fastest two-leg motion through a touch of either range end, or None (computed once)."""
        if self._touch is None:
            self._touch = _touch(self.ax) or ()
        return self._touch or None

    def rests(self) -> list[tuple[float, FloatArray, FloatArray, FloatArray, FloatArray]]:
        """Rest states with a dwell: (least duration, leg 1, leg 2) through each, fastest first."""
        if self._rests is None:
            ax = self.ax
            stop = _natural_stop(ax)
            out = []
            for pc in {float(np.clip(stop, ax.p_min, ax.p_max)), ax.p_max, ax.p_min}:
                if not math.isfinite(pc):
                    continue
                d1, s1, j1 = ax.leg(ax.p0, ax.v0, ax.a0, pc, 0.0, 0.0, self.scratch)
                d2, s2, j2 = ax.leg(pc, 0.0, 0.0, ax.pf, ax.vf, ax.af, self.scratch)
                if d1 + d2 < np.inf:
                    out.append((d1 + d2, s1, j1, s2, j2))
            self._rests = sorted(out, key=lambda r: r[0])
        return self._rests

    def at(self, big_t: float) -> tuple[FloatArray, FloatArray] | None:
        ax = self.ax
        opt = self.optimum
        if opt is not None and abs(opt[0] - big_t) <= _SAME_T * max(big_t, 1e-3):
            return opt[1], opt[2]
        got = _standard(ax, big_t, self.scratch)
        if got is not None:
            return got
        if opt is None or math.isnan(opt[3]):
            opt = self.touch()  # a joint stretched out of its range: stretch a touch of the limit instead
        if opt is not None and big_t > opt[0] and not math.isnan(opt[3]):
            seg, jerk = opt[1], opt[2]
            t1 = float(seg[:LEG].sum())
            p1, v1, a1 = end_state(ax.v0, ax.a0, seg[:LEG], jerk[:LEG])
            pc = ax.p_max if abs(ax.p0 + p1 - ax.p_max) <= abs(ax.p0 + p1 - ax.p_min) else ax.p_min
            second = _cruise_leg(ax, ax.p0 + p1, v1, a1, ax.pf, ax.vf, ax.af, big_t - t1)
            if second is not None:
                return _two_legs((seg[:LEG], jerk[:LEG]), second)
            first = None
            if seg[0] == 0.0 and seg[1] == 0.0:  # the cruise family starts unbraked
                first = _cruise_leg(ax, ax.p0, ax.v0, ax.a0, pc, 0.0, opt[3], big_t - float(seg[LEG:].sum()))
            if first is not None:
                got = self._then(first, big_t, (pc, opt[3], seg[LEG:], jerk[LEG:]))
                if got is not None:
                    return got
        for d, s1, j1, _, _ in self.rests():
            if d > big_t:
                continue
            wait = big_t - d  # dwell at rest, then the second leg from where the first really ends
            p, v, a = end_state(ax.v0, ax.a0, s1, j1)
            p, v = p + wait * (v + 0.5 * a * wait), v + a * wait
            d2, s2, j2 = ax.leg(ax.p0 + p, v, a, ax.pf, ax.vf, ax.af, self.scratch)
            if s2[0] == 0.0 and s2[1] == 0.0 and abs(float(s1.sum()) + wait + d2 - big_t) <= _SAME_T * max(big_t, 1e-3):
                s2[0], j2[0] = wait, 0.0  # the wait takes the (empty) brake slot of the second leg
                return _two_legs((s1, j1), (s2, j2))
        return None

    def _then(self, first: tuple[FloatArray, FloatArray], big_t: float,
              nominal: tuple[float, float, FloatArray, FloatArray] | None = None) -> tuple[FloatArray, FloatArray] | None:
        """``first`` then the fastest in-range leg from where it really ends, if the sum lasts ``big_t``.

        ``nominal = (p, a, seg, jerk)``: the leg from the state ``(p, 0, a)`` ``first`` aims at, used
        when ``first`` ends there to :data:`~.position_excursion.SAME_STATE` and the two last ``big_t``.
        """
        ax = self.ax
        p, v, a = end_state(ax.v0, ax.a0, first[0], first[1])
        t1 = float(first[0].sum())
        tol = _FIXED_T * max(big_t, 1.0)
        if nominal is not None:
            pc, a_c, s2, j2 = nominal
            near = (abs(ax.p0 + p - pc) <= SAME_STATE * (1.0 + abs(pc)) and abs(v) <= SAME_STATE
                    and abs(a - a_c) <= SAME_STATE * (1.0 + abs(a_c)))
            if near and abs(t1 + float(s2.sum()) - big_t) <= tol:
                return np.concatenate([first[0], s2]), np.concatenate([first[1], j2])
        d2, s2, j2 = ax.leg(ax.p0 + p, v, a, ax.pf, ax.vf, ax.af, self.scratch)
        if not abs(t1 + d2 - big_t) <= tol:
            return None
        return np.concatenate([first[0], s2]), np.concatenate([first[1], j2])

    def least_dwell(self) -> float:
        """The least duration the rest-and-dwell family lasts (s); inf when it has none."""
        r = self.rests()
        return r[0][0] if r else np.inf


def _natural_stop(ax: _Axis) -> float:
    """Where the fastest stop from the start state (velocity and acceleration to zero) comes to rest."""
    scratch = _Scratch()
    axis_solution(0.0, ax.v0, ax.a0, 0.0, 0.0, *ax.lim, *scratch.args())
    brk = scratch.brake_out
    p, v, a = _after(ax.v0, ax.a0, np.array([brk[0], brk[2]]), np.array([brk[1], 0.0]))
    t1, t2, t3, sign = velocity_change(v, a, 0.0, ax.lim[2], ax.lim[3], ax.lim[4], False)
    jerk = sign * ax.lim[4]
    dp, _, _ = _after(v, a, np.array([t1, t2, t3]), np.array([jerk, 0.0, -jerk]))
    return ax.p0 + p + dp


def keep_in_range(plan: StatePlan, q0: FloatArray, h: FloatArray, v0: FloatArray, a0: FloatArray, v1: FloatArray,
                  a1: FloatArray, v_max: FloatArray, v_min: FloatArray, a_max: FloatArray, a_min: FloatArray,
                  j: FloatArray, *, limits: JointLimits, duration: float | None = None) -> StatePlan:
    """``plan`` itself when every joint stays in its range, else the fastest plan that does.

    Arrays shape (dof,), SI units; ``plan`` from :func:`~.state_motion.plan_state_to_state`
    for the same problem.

    Raises
    ------
    LimitViolation
        A joint (numbered from 1) no motion keeps in its range, or no common duration
        every joint can last inside its range.
    """
    dof = h.shape[0]
    p_min = np.full(dof, -np.inf) if limits.position_min is None else np.asarray(limits.position_min, dtype=float)
    p_max = np.full(dof, np.inf) if limits.position_max is None else np.asarray(limits.position_max, dtype=float)
    if not (np.any(np.isfinite(p_min)) or np.any(np.isfinite(p_max))):
        return plan
    axes = [_Axis(k, float(q0[k]), float(q0[k] + h[k]), float(v0[k]), float(a0[k]), float(v1[k]), float(a1[k]),
                  float(v_max[k]), float(v_min[k]), float(a_max[k]), float(a_min[k]), float(j[k]),
                  float(p_min[k]), float(p_max[k])) for k in range(dof)]
    if all(ax.inside(ax.v0, ax.a0, ax.p0, plan.durations[k], plan.jerk[k]) for k, ax in enumerate(axes)):
        return plan
    scratch = _Scratch()
    rows = np.empty((dof, 5))
    t_min = np.array(plan.min_durations, dtype=float)
    stretch = []
    for k, ax in enumerate(axes):
        n, best = axis_solution(ax.pf - ax.p0, ax.v0, ax.a0, ax.vf, ax.af, *ax.lim, *scratch.args())
        rows[k] = scratch.block
        optimum = None
        if best >= 0:
            brk = scratch.brake_out
            seg = np.concatenate([[brk[0], brk[2]], scratch.out_t[best]])
            jerk = np.concatenate([[brk[1], 0.0], scratch.out_j[best]])
            if not ax.inside(ax.v0, ax.a0, ax.p0, seg, jerk):
                optimum = limited_optimum(ax, scratch)
                t_min[k] = optimum[0]
                rows[k] = (optimum[0], np.nan, np.nan, np.nan, np.nan)
        stretch.append(_Stretch(ax, optimum, scratch))
    big_t = float(sync_duration(rows, 0.0 if duration is None else float(duration)))
    segs: list[tuple[FloatArray, FloatArray] | None] = [None] * dof
    for _ in range(_ATTEMPTS):
        segs = [s.at(big_t) for s in stretch]
        failed = [k for k, s in enumerate(segs) if s is None]
        if not failed:
            break
        big_t = float(sync_duration(rows, _first_lasting(stretch[failed[0]], big_t)))
    else:
        raise LimitViolation(f"no common duration every joint can last inside its position range — limits {limits!r}")
    durations = np.stack([s[0] for s in segs])  # type: ignore[index]
    jerk = np.stack([s[1] for s in segs])  # type: ignore[index]
    for k, ax in enumerate(axes):  # the fixed-duration families reach their targets to 1e-10: polish
        polish(ax.v0, ax.a0, durations[k], jerk[k], ax.pf - ax.p0, ax.vf, ax.af, big_t, ax.lim[2], ax.lim[3])
    slowest = int(np.argmax(t_min))
    binding = plan.binding
    if big_t > float(np.max(t_min)) * (1 + _SAME_T):
        binding = None if duration is not None else Binding("synchronization", None)
    elif stretch[slowest].optimum is not None:
        binding = Binding("position", slowest + 1)
    brake_time = durations[:, 0] + durations[:, 1]
    return StatePlan(durations, jerk, big_t, t_min, brake_time, binding)


def _first_lasting(s: _Stretch, big_t: float) -> float:
    """The first duration above ``big_t`` (s) the joint of ``s`` can last inside its range (scan, bisection)."""
    top = s.least_dwell()
    lo, step = big_t, _SCAN
    while True:
        hi = min(big_t * (1.0 + step), top)
        if s.at(hi) is not None:
            break
        if hi >= top:
            raise LimitViolation(f"joint {s.ax.k + 1} cannot last any duration above {big_t:.9g} s inside its "
                                 "position range")
        lo, step = hi, 2.0 * step
    for _ in range(BISECT):
        mid = 0.5 * (lo + hi)
        if s.at(mid) is not None:
            hi = mid
        else:
            lo = mid
    return hi
