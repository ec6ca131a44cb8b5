"""Online trajectory generation: the next state of a jerk-limited motion, one control cycle at a time.

:class:`OnlineGenerator` is what a control loop calls every period: given the current
state and a target state it returns the state one period later on the time-optimal,
synchronised jerk-limited motion from the one to the other
(:func:`motionstack.timing.state_motion.plan_state_to_state`, the planner of
``point_to_point(..., v0=, a0=, v1=, a1=)``). Like Ruckig's ``Ruckig.update`` it plans
again whenever its input changes: a target that moves, or a current state that is not the
one it predicted (a measured state, a disturbance) — beyond ``tolerance``. Otherwise it
only advances along the motion it holds, which costs a few evaluations of cubics.

A start state above the limits (faster than the velocity limit, an acceleration beyond
its limit or one that would carry the velocity past it) is brought inside them first, at
the jerk limit (brake-first, as in Ruckig).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numba import njit
from numpy.typing import ArrayLike

from ..errors import InvalidInput, LimitViolation
from ..limits import JointLimits
from ..timing import (
    MAX_PROFILES,
    ONLINE_SYNC,
    WORK_SIZE,
    OnlineSync,
    PiecewisePolynomial,
    axis_solution,
    keep_in_range,
    plan_state_to_state,
    segments_to_coeffs,
)
from ..validation import (
    FloatArray,
    as_positive_scalar,
    as_vector,
    check_choice,
    check_finite_result,
)

__all__ = ["MotionState", "OnlineGenerator", "OnlineStep"]

DEFAULT_TOLERANCE = 1e-9  # rad, rad/s, rad/s²: a state or target this close is "the same"
_LIMIT_RTOL = 1e-12  # a target velocity/acceleration on its limit, to rounding


def _frozen(arr: FloatArray) -> FloatArray:
    arr = np.array(arr, dtype=np.float64)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, slots=True, eq=False)
class MotionState:
    """Position, velocity and acceleration of every joint at one instant.

    Parameters
    ----------
    position : array_like, shape (dof,)
        rad (or m).
    velocity, acceleration : array_like, shape (dof,), optional
        rad/s and rad/s² (default zero: at rest).

    Raises
    ------
    InvalidInput
        Not 1-D, no joint, NaN/inf, booleans or strings, or lengths that disagree.

    Examples
    --------
    >>> s = MotionState([0.0, 1.0], velocity=[0.5, 0.0])
    >>> s.dof, s.acceleration.tolist()
    (2, [0.0, 0.0])
    """

    position: FloatArray
    velocity: FloatArray | None = None
    acceleration: FloatArray | None = None
    dof: int = field(init=False)

    def __post_init__(self) -> None:
        p = as_vector("position", self.position)
        if p.shape[0] == 0:
            raise InvalidInput("`position` must give at least one joint, got none")
        n = p.shape[0]
        object.__setattr__(self, "position", _frozen(p))
        for name in ("velocity", "acceleration"):
            value = getattr(self, name)
            vec = np.zeros(n) if value is None else as_vector(name, value, size=n)
            object.__setattr__(self, name, _frozen(vec))
        object.__setattr__(self, "dof", n)

    def __repr__(self) -> str:
        def show(x: FloatArray) -> str:
            return np.array2string(x, precision=6, separator=", ")
        return (f"MotionState(position={show(self.position)}, velocity={show(self.velocity)}, "
                f"acceleration={show(self.acceleration)})")

    @classmethod
    def _trusted(cls, p: FloatArray, v: FloatArray, a: FloatArray) -> MotionState:
        """A state of arrays already checked (the generator's own output): no validation."""
        state = object.__new__(cls)
        for name, x in (("position", p), ("velocity", v), ("acceleration", a)):
            x.setflags(write=False)
            object.__setattr__(state, name, x)
        object.__setattr__(state, "dof", p.shape[0])
        return state

    def distance(self, other: MotionState) -> float:
        """Largest difference of position, velocity or acceleration over the joints (mixed units)."""
        return _distance(self.position, self.velocity, self.acceleration, other.position, other.velocity,
                         other.acceleration)


@njit(cache=True, error_model="numpy")
def _distance(p: FloatArray, v: FloatArray, a: FloatArray, q: FloatArray, w: FloatArray, b: FloatArray) -> float:
    """max |p − q|, |v − w|, |a − b| (NaN-free inputs)."""
    m = 0.0
    for i in range(p.shape[0]):
        m = max(m, abs(p[i] - q[i]), abs(v[i] - w[i]), abs(a[i] - b[i]))
    return m


@dataclass(frozen=True, slots=True, eq=False)
class OnlineStep:
    """What one :meth:`OnlineGenerator.update` gives.

    Attributes
    ----------
    state : MotionState
        The state one period after the current state.
    reached : bool
        ``state`` is the target state (the motion's duration has elapsed).
    replanned : bool
        This cycle planned a new motion (new target, or a current state off the prediction).
    time_remaining : float
        Time left on the motion after ``state``, s (0 once reached).
    """

    state: MotionState
    reached: bool
    replanned: bool
    time_remaining: float


class OnlineGenerator:
    """Jerk-limited online trajectory generation for a control loop (Ruckig's ``update``).

    Parameters
    ----------
    dof : int
        Number of joints (≥ 1).
    limits : JointLimits
        Velocity, acceleration and jerk limits (rad/s, rad/s², rad/s³); a position range,
        if given, must contain every target position (the motion toward it is not checked
        against the range, as in Ruckig).
    period : float, keyword-only
        Control period, s (default 1 ms).
    tolerance : float
        How far (rad, rad/s, rad/s²) the current state may be from the predicted one, and
        the target from the planned one, before the generator plans again (default 1e-9).
    sync : {"time", "none"}
        ``"time"`` (default): every joint reaches the target state at the same time;
        ``"none"``: each joint on its own time-optimal profile (Ruckig's
        ``Synchronization.No``), then continuing from its target state at constant
        acceleration.

    Attributes
    ----------
    sync : {"time", "none"}
        The synchronisation asked for (``synchronized`` tells whether the motion held is).
    replans : int
        Motions planned so far.
    fallbacks : int
        Plans whose joints could not all be timed to the common duration (a gap of the
        fixed-duration profiles, :mod:`motionstack.timing.fixed_duration_profile`): that
        motion runs unsynchronised; ``synchronized`` tells whether the one held is.

    Raises
    ------
    InvalidInput
        A ``dof`` that is not a positive integer, limits without velocity, acceleration
        or jerk or for another number of joints, a non-positive period or tolerance, an
        unknown ``sync``.

    Notes
    -----
    Each plan (``sync="time"``) is the synchronised time-optimal motion of
    :func:`~motionstack.joint.point_to_point` with boundary states: every joint reaches
    the target state at the same time, which is the slowest joint's minimum. Once it is
    reached, the state continues from the target state at constant acceleration (jerk
    0), as Ruckig's does: at rest for a target at rest. ``reached`` is set on the first
    cycle whose time is at or past the duration (Ruckig: past it).

    Examples
    --------
    >>> from motionstack import JointLimits
    >>> lim = JointLimits(velocity=[1.0, 1.0], acceleration=[2.0, 2.0], jerk=[20.0, 20.0])
    >>> otg = OnlineGenerator(2, lim, period=0.001)
    >>> state, target = MotionState([0.0, 0.0]), MotionState([0.5, -0.2])
    >>> cycles = 0
    >>> while True:
    ...     step = otg.update(state, target)
    ...     state, cycles = step.state, cycles + 1
    ...     if step.reached:
    ...         break
    >>> cycles, state.position.round(12).tolist()
    (1105, [0.5, -0.2])
    """

    def __init__(self, dof: int, limits: JointLimits, *, period: float = 1e-3,
                 tolerance: float = DEFAULT_TOLERANCE, sync: OnlineSync = "time") -> None:
        if isinstance(dof, bool) or not isinstance(dof, (int, np.integer)) or dof < 1:
            raise InvalidInput(f"`dof` must be a positive integer (joints), got {dof!r}")
        if not isinstance(limits, JointLimits):
            raise InvalidInput(f"`limits` must be a JointLimits, got {type(limits).__name__}")
        limits.require("velocity", "acceleration", "jerk")
        self.dof = int(dof)
        self.limits = limits.broadcast(self.dof)
        self.period = as_positive_scalar("period", period)
        self.tolerance = as_positive_scalar("tolerance", tolerance)
        self.sync = check_choice("sync", sync, ONLINE_SYNC)
        lim = self.limits
        self._lim = (lim.velocity_max, lim.velocity_min, lim.acceleration_max, lim.acceleration_min, lim.jerk)
        self._work = (np.empty(3), np.empty((MAX_PROFILES, 7)), np.empty((MAX_PROFILES, 7)), np.empty(MAX_PROFILES),
                      np.empty(5), np.empty(WORK_SIZE))  # the kernel's buffers, reused every plan
        self.replans = 0  # motions planned so far
        self.fallbacks = 0  # plans that could not be synchronised (each joint its own profile)
        self.reset()

    def reset(self) -> None:
        """Forget the current motion: the next :meth:`update` plans from its current state."""
        self._target: MotionState | None = None
        self._predicted: MotionState | None = None
        self._steps = 0
        self._duration = 0.0
        self.synchronized = self.sync == "time"
        self._starts = self._q = self._v = self._a = self._j = self._d = np.empty((self.dof, 0))
        self._ends = np.zeros(self.dof)

    # -- the current motion -----------------------------------------------------------
    @property
    def duration(self) -> float:
        """Duration of the motion held, s (0 before the first update)."""
        return self._duration

    @property
    def time(self) -> float:
        """Time of the last returned state on the motion held, s."""
        return self._steps * self.period

    @property
    def trajectory(self) -> PiecewisePolynomial | None:
        """The motion held, from the state it was planned at (``None`` before the first update).

        Its ``sample`` clamps to the target state after :attr:`duration`.
        """
        if self._target is None:
            return None
        tail = self._duration - self._ends  # a joint that ends early continues from its target state
        d = np.concatenate([self._d, tail[:, None]], axis=1)
        g = self._target
        q = np.concatenate([self._q, g.position[:, None]], axis=1)
        v = np.concatenate([self._v, g.velocity[:, None]], axis=1)
        a = np.concatenate([self._a, g.acceleration[:, None]], axis=1)
        jk = np.concatenate([self._j, np.zeros((self.dof, 1))], axis=1)
        breaks, coeffs = segments_to_coeffs(d, q, v, a, jk)
        breaks[:, -1] = self._duration
        breaks[:, :-1] = np.minimum(breaks[:, :-1], self._duration)
        return PiecewisePolynomial(breaks, coeffs)

    # -- one control cycle --------------------------------------------------------------
    def update(self, current: MotionState | ArrayLike, target: MotionState | ArrayLike) -> OnlineStep:
        """The state one period after ``current`` on the motion to ``target``.

        Parameters
        ----------
        current : MotionState or array_like, shape (dof,)
            The state now (a position alone: at rest). Any state, also one above the
            limits (the motion brakes into them first).
        target : MotionState or array_like, shape (dof,)
            The state to reach (a position alone: at rest), within the limits: inside the
            position range, ``|v| ≤ velocity``, ``|a| ≤ acceleration``.

        Returns
        -------
        OnlineStep
            The next state, whether it is the target, whether this cycle planned, the
            time remaining.

        Raises
        ------
        InvalidInput
            A state of another number of joints, NaN/inf.
        LimitViolation
            A target outside the limits, or one no jerk-limited profile reaches (joints
            numbered from 1).
        """
        current = _as_state("current", current, self.dof)
        target = _as_state("target", target, self.dof)
        replan = (self._target is None or self._predicted is None
                  or target.distance(self._target) > self.tolerance
                  or current.distance(self._predicted) > self.tolerance)
        if replan:
            self._check_target(target)
            self._replan(current, target)
        self._steps += 1
        t = self._steps * self.period
        state = self._state_at(t)
        self._predicted = state
        duration = self.duration
        return OnlineStep(state, t >= duration, replan, max(duration - t, 0.0))

    def _check_target(self, target: MotionState) -> None:
        lim = self.limits
        for name, value, lo, hi in (("velocity", target.velocity, lim.velocity_min, lim.velocity_max),
                                    ("acceleration", target.acceleration, lim.acceleration_min,
                                     lim.acceleration_max)):
            bad = np.flatnonzero((value > hi * (1 + _LIMIT_RTOL)) | (value < lo * (1 + _LIMIT_RTOL)))
            if bad.size:
                i = int(bad[0])
                if lim.asymmetric(name):
                    side = f"above its maximum {float(hi[i])!r}" if value[i] > 0 else f"below its minimum {float(lo[i])!r}"
                    raise LimitViolation(f"`target.{name}` of joint {i + 1} = {float(value[i])!r} is {side} — "
                                         "hint: a target state must lie within the limits")
                raise LimitViolation(
                    f"`target.{name}` of joint {i + 1} = {float(value[i])!r} exceeds its limit "
                    f"{float(hi[i])!r} — hint: a target state must lie within the limits")
        inside = lim.within_position(target.position)
        if not np.all(inside):
            i = int(np.flatnonzero(~inside)[0])
            lo = -np.inf if lim.position_min is None else float(lim.position_min[i])
            hi = np.inf if lim.position_max is None else float(lim.position_max[i])
            raise LimitViolation(
                f"`target.position` of joint {i + 1} = {float(target.position[i])!r} lies outside its "
                f"range [{lo!r}, {hi!r}] — hint: clamp the target to the joint range")

    def _replan(self, current: MotionState, target: MotionState) -> None:
        h = target.position - current.position
        v0, a0, v1, a1 = current.velocity, current.acceleration, target.velocity, target.acceleration
        self.synchronized = self.sync == "time"
        if self.synchronized:
            try:
                plan = plan_state_to_state(h, v0, a0, v1, a1, *self._lim, limits=self.limits)
            except LimitViolation:  # a joint that cannot last the common duration: each its own
                self.synchronized = False
                self.fallbacks += 1
            else:  # position limits planned: the fastest motion inside the ranges (or LimitViolation)
                plan = keep_in_range(plan, current.position, h, v0, a0, v1, a1, *self._lim, limits=self.limits)
                d, jk = plan.durations, plan.jerk
                ends = np.full(self.dof, plan.duration)
        if not self.synchronized:
            d, jk, ends = self._own_profiles(h, v0, a0, v1, a1)
        q = np.empty_like(d)
        v = np.empty_like(d)
        a = np.empty_like(d)
        qk, vk, ak = current.position, current.velocity, current.acceleration
        for k in range(d.shape[1]):  # a loop over the 9 segments, never over samples
            q[:, k], v[:, k], a[:, k] = qk, vk, ak
            dt, jj = d[:, k], jk[:, k]
            qk = qk + dt * (vk + dt * (0.5 * ak + dt * jj / 6.0))
            vk = vk + dt * (ak + 0.5 * dt * jj)
            ak = ak + dt * jj
        self._starts = np.concatenate([np.zeros((self.dof, 1)), np.cumsum(d[:, :-1], axis=1)], axis=1)
        self._q, self._v, self._a, self._j, self._d, self._ends = q, v, a, jk, d, ends
        self._duration = float(np.max(ends))
        self._target = target
        self._steps = 0
        self.replans += 1

    def _own_profiles(self, h: FloatArray, v0: FloatArray, a0: FloatArray, v1: FloatArray,
                      a1: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Each joint's own time-optimal profile (no synchronisation): segments (dof, 9), ends (dof,)."""
        d = np.zeros((self.dof, 9))
        jk = np.zeros((self.dof, 9))
        ends = np.zeros(self.dof)
        v_max, v_min, a_max, a_min, j = self._lim
        brake, out_t, out_j, out_dir, block, ws = self._work
        for k in range(self.dof):  # a loop over joints, each solved by the compiled kernel
            _, best = axis_solution(h[k], v0[k], a0[k], v1[k], a1[k], v_max[k], v_min[k], a_max[k], a_min[k], j[k],
                                    brake, out_t, out_j, out_dir, block, ws)
            if best == -1:
                raise LimitViolation(
                    f"joint {k + 1}: no jerk-limited profile reaches the target state (v1={float(v1[k])!r}, "
                    f"a1={float(a1[k])!r}) within the limits — limits {self.limits!r}")
            if best == -2:  # stays put
                continue
            d[k, 0], jk[k, 0], d[k, 1] = brake
            d[k, 2:], jk[k, 2:] = out_t[best], out_j[best]
            ends[k] = d[k].sum()
        return d, jk, ends

    def _state_at(self, t: float) -> MotionState:
        """The state at time ``t`` (s) on the motion held; past a joint's end, from its target
        state at constant acceleration (jerk 0)."""
        target = self._target
        if target is None:
            raise InvalidInput("the generator holds no motion: call update() first")
        out = np.empty((3, self.dof))
        ok = _evaluate(t, self._starts, self._q, self._v, self._a, self._j, self._ends, target.position,
                       target.velocity, target.acceleration, out)
        if not ok:
            check_finite_result("the online generator's next state", out,
                                cause=f"the motion to the target overflows — limits {self.limits!r}")
        return MotionState._trusted(out[0], out[1], out[2])

    def __repr__(self) -> str:
        return (f"OnlineGenerator(dof={self.dof}, period={self.period!r}, replans={self.replans}, "
                f"duration={self.duration:.6g} s, time={self.time:.6g} s)")


@njit(cache=True, error_model="numpy")
def _evaluate(t: float, starts: FloatArray, q: FloatArray, v: FloatArray, a: FloatArray, jk: FloatArray,
              ends: FloatArray, tp: FloatArray, tv: FloatArray, ta: FloatArray, out: FloatArray) -> bool:
    """Position, velocity, acceleration at ``t`` into ``out`` (3, dof); False if not finite.

    Per joint: the last segment starting at or before ``t`` (cubic from its start state
    and jerk), or past the joint's end the target state at constant acceleration.
    """
    ok = True
    for i in range(starts.shape[0]):
        if t >= ends[i]:
            d = t - ends[i]
            out[0, i] = tp[i] + d * (tv[i] + 0.5 * d * ta[i])
            out[1, i] = tv[i] + d * ta[i]
            out[2, i] = ta[i]
        else:
            k = 0
            while k + 1 < starts.shape[1] and starts[i, k + 1] <= t:
                k += 1
            d, jj = t - starts[i, k], jk[i, k]
            out[0, i] = q[i, k] + d * (v[i, k] + d * (0.5 * a[i, k] + d * jj / 6.0))
            out[1, i] = v[i, k] + d * (a[i, k] + 0.5 * d * jj)
            out[2, i] = a[i, k] + d * jj
        ok = ok and np.isfinite(out[0, i]) and np.isfinite(out[1, i]) and np.isfinite(out[2, i])
    return ok


def _as_state(name: str, value: MotionState | ArrayLike, dof: int) -> MotionState:
    state = value if isinstance(value, MotionState) else _position_state(name, value)
    if state.dof != dof:
        raise InvalidInput(f"wrong argument size: `{name}` has {state.dof} joints, the generator {dof} — "
                           f"hint: give one value per joint")
    return state


def _position_state(name: str, value: ArrayLike) -> MotionState:
    try:
        return MotionState(value)
    except InvalidInput as exc:
        raise InvalidInput(f"`{name}`: {exc}") from None
