"""Time-optimal path parameterisation (TOPP-RA) with a guarantee at every 1 ms sample.

``time_optimal(path, limits, robot=…)`` times a fixed geometric path ``q(s)`` as fast as
the joint velocity, acceleration, torque (with actuator torque–speed curves) and TCP
speed limits allow, then — when jerk is limited — smooths the law (:mod:`.jerk`).

Method
------
1. The path's derivatives on a uniform grid of ``grid + 1`` nodes; every constraint's
   path form ``a·s̈ + b·ṡ² + c ∈ [lower, upper]`` (torques from three RNEA calls per node).
2. Reachability analysis (:mod:`.reachability`): backward controllable sets, forward
   greedy pass; the per-stage LP in ``(s̈, ṡ²)`` is solved exactly in closed form.
3. **Repair.** The grid holds the constraints at the nodes only; the returned trajectory
   is sampled every ``verify_period`` (1 ms) and evaluated by the constraint layer (the nodes
   hold exactly by construction). Where a sample exceeds a limit by a ratio ``r > 1``, that limit is shrunk by
   ``1/r`` at the two nodes of the sample's interval and the passes are run again (the
   path dynamics are not recomputed). The result is verified; it never violates a limit
   at a checked sample (``rtol`` 1e-9).

4. **Jerk** (:mod:`.jerk`): a sparse LP below the profile of step 3 with a continuous
   ``s̈``, a conservative linearisation of the jerk, a quintic law; its distance to the
   optimum is bounded a posteriori by :attr:`TimeOptimalResult.optimality_gap`.

Infeasible problems raise :class:`~motionstack.LimitViolation` naming ``s``, the joint
and the constraint.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..budget import check_sample_budget, sample_count
from ..errors import InvalidInput, LimitViolation
from ..limits import (
    LIMIT_RTOL,
    Binding,
    ConstraintReport,
    JointTorqueConstraint,
    PathForm,
    TcpConstraint,
)
from ..trajectory import TrajectoryResult
from ..validation import FloatArray, as_scalar
from .jerk import jerk_limited
from .path import JointPath, PathGeometry, as_path
from .problem import gather_constraints, is_jerk, needs_tcp
from .reachability import (
    NEXT_LOWER,
    NEXT_UPPER,
    NO_ROW,
    X_NONNEGATIVE,
    controllable_sets,
    forward_pass,
)
from .retimed import RetimedTrajectory, constant_acceleration_law
from .stages import StackedForms, stack_forms

__all__ = ["MAX_GRID", "BindingSpan", "TimeOptimalResult", "time_optimal"]

_MAX_REPAIRS = 12
#: Most grid intervals: each is a variable of the reachability passes (10⁵ take seconds).
MAX_GRID = 100_000
_LINEARISATIONS = 3
_REPAIR_MARGIN = 1e-7  # shrink a bit more than the measured excess, so one repair usually suffices


@dataclass(frozen=True, slots=True)
class BindingSpan:
    """A run of grid intervals along which the same limit binds.

    Attributes
    ----------
    binding : Binding
        The limit (joint numbered from 1) and its largest fraction on the run (``≈ 1``
        where it sets the path speed).
    s0, s1 : float
        Where the run starts and ends, in the path parameter ``s``.

    Examples
    --------
    >>> BindingSpan(Binding("velocity", 2, 1.0), 0.25, 0.5).describe()
    'joint 2 velocity on s ∈ [0.25, 0.5]'
    """

    binding: Binding
    s0: float
    s1: float

    def describe(self) -> str:
        """One phrase: ``"joint 2 velocity on s ∈ [0.25, 0.5]"``."""
        return f"{self.binding.label} on s ∈ [{self.s0:.3g}, {self.s1:.3g}]"


@dataclass(frozen=True, slots=True, eq=False)
class TimeOptimalResult(TrajectoryResult):
    """A time-optimal timing of a path: the timed trajectory itself, and what was computed about it.

    It is a :class:`~motionstack.Trajectory` (``duration`` in s, ``dof``, ``sample(t)``:
    those of ``trajectory``).

    Attributes
    ----------
    trajectory : RetimedTrajectory
        The joint trajectory ``q(s(t))``.
    s : ndarray, shape (N + 1,)
        The grid of the path parameter.
    sd : ndarray, shape (N + 1,)
        Path speed ``ṡ`` at the grid nodes (1/s).
    sdd : ndarray, shape (N,) or (N + 1,)
        Path acceleration ``s̈`` on each interval (at the nodes for a jerk-limited law), 1/s².
    binding_spans : tuple of BindingSpan
        Which limit binds where: consecutive grid intervals on which the same limit is
        the closest to its bound, in order along ``s``, covering the whole path.
    report : ConstraintReport
        Every constraint evaluated on the verification samples (``report.worst ≤ 1``;
        ``report.peak_values()``, ``report.peak_fractions()``, ``report.binding``).
    repairs : int
        How many times limits were shrunk locally to repair overshoot between nodes.
    lower_bound : float
        The time-optimal duration without the jerk limit on the same grid: a lower bound on
        every timing that respects the limits (up to the grid's discretisation error, about
        1e-5 relative at ``grid = 1000``); equal to ``duration`` without a jerk limit, s.
    warnings : tuple of str
        What the caller should know about this timing (empty when nothing).
    """

    trajectory: RetimedTrajectory
    s: FloatArray
    sd: FloatArray
    sdd: FloatArray
    binding_spans: tuple[BindingSpan, ...]
    report: ConstraintReport
    repairs: int
    lower_bound: float
    warnings: tuple[str, ...] = ()

    @property
    def optimality_gap(self) -> float:
        """``duration / lower_bound − 1``: how far from optimal at most (0 without jerk)."""
        return self.duration / self.lower_bound - 1.0


def _binding_spans(stack: StackedForms, ratio: FloatArray, s: FloatArray) -> tuple[BindingSpan, ...]:
    """Runs of intervals whose largest ratio ``ratio`` (N, M) belongs to the same column."""
    arg = np.argmax(ratio, axis=1)
    fraction = ratio[np.arange(len(arg)), arg]
    starts = np.flatnonzero(np.r_[True, arg[1:] != arg[:-1]])
    ends = np.r_[starts[1:], len(arg)]
    peaks = np.maximum.reduceat(fraction, starts)
    named: dict[int, tuple[str, int | None]] = {}
    spans = []
    for first, last, peak in zip(starts.tolist(), ends.tolist(), peaks.tolist(), strict=True):
        col = int(arg[first])
        if col not in named:
            con = stack.constraint_of(col)
            named[col] = (con.quantity, con.joint_number(int(stack.component[col])))
        quantity, joint = named[col]
        spans.append(BindingSpan(Binding(quantity, joint, peak), float(s[first]), float(s[last])))
    return tuple(spans)


def _geometry_and_forms(path: JointPath, cons: tuple, robot: Any, grid: int
                        ) -> tuple[PathGeometry, StackedForms, list[PathForm]]:
    s = np.linspace(path.s_start, path.s_end, 2 * grid + 1)
    geo = path.geometry(s, robot=robot, tcp=needs_tcp(cons))
    stack, third = _forms(cons, geo, None)
    return geo, stack, third


def _forms(cons: tuple, geo: PathGeometry, x_ref: FloatArray | None) -> tuple[StackedForms, list[PathForm]]:
    """Stack every constraint's path form; linearised ones (torque–speed curves) at ``x_ref``."""
    second: list[PathForm] = []
    third: list[PathForm] = []
    for c in cons:
        out = c.path_form(geo, x_ref=x_ref) if getattr(c, "linearised", False) else c.path_form(geo)
        for f in (out if isinstance(out, tuple) else (out,)):
            (third if f.kind == "third-order" else second).append(f)
    return stack_forms(second), third


def _describe_code(stack: StackedForms, code: int, n: int, s: FloatArray) -> tuple[str, float] | None:
    if code in (NEXT_UPPER, NEXT_LOWER, X_NONNEGATIVE, NO_ROW):
        return None
    r = code // 2
    if r >= 3 * stack.columns:  # the path-speed cap
        return None
    return stack.label(r % stack.columns), float(s[2 * n + stack.node(r)])


def _infeasible(stack: StackedForms, n: int, why: np.ndarray, s: FloatArray) -> LimitViolation:
    """The located message for an empty controllable set at stage ``n``."""
    for node in (2 * n, 2 * n + 1, 2 * n + 2):  # gravity alone over a torque limit is the commonest cause: name it
        for col in range(stack.columns):
            con = stack.constraint_of(col)
            if isinstance(con, JointTorqueConstraint):
                g, lim = stack.c[node, col], stack.upper[node, col]
                if abs(g) > lim * (1 + LIMIT_RTOL):
                    return LimitViolation(
                        f"no admissible timing: at s = {s[node]:.6g} the gravity torque of joint "
                        f"{stack.component[col] + 1} is {abs(g):.6g} N·m, above its torque limit {lim:.6g} N·m "
                        "— hint: change the path or raise the torque limit")
    named = [d for d in (_describe_code(stack, int(c), n, s) for c in why) if d is not None]
    seen = list(dict.fromkeys(f"{lab} at s = {sv:.6g}" for lab, sv in named))
    what = " and ".join(seen) if seen else f"the limits around s = {s[2 * n]:.6g}"
    return LimitViolation(
        f"no admissible timing: on [s = {s[2 * n]:.6g}, {s[2 * n + 2]:.6g}] {what} leave no path speed from which "
        "the end of the path can be reached within the limits — hint: relax that limit or lower `sd1`")


def _solve(stack: StackedForms, delta: FloatArray, s: FloatArray, factor: FloatArray | None,
           x_start: tuple[float, float], x_end: tuple[float, float], x_max: float
           ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    A, B, L, H = stack.rows(delta, factor=factor)
    if np.isfinite(x_max):  # the path-speed cap: one pure row per stage
        A = np.hstack([A, np.zeros((A.shape[0], 1))])
        B = np.hstack([B, np.ones((B.shape[0], 1))])
        L = np.hstack([L, np.full((L.shape[0], 1), -np.inf)])
        H = np.hstack([H, np.full((H.shape[0], 1), x_max)])
    lo, hi, failed, why = controllable_sets(A, B, L, H, delta, x_end[0], min(x_end[1], x_max))
    if failed >= 0:
        raise _infeasible(stack, int(failed), why, s)
    tol = 1e-9 * max(1.0, hi[0])
    x0 = min(x_start[1], hi[0])
    if x0 < x_start[0] - tol or x0 < lo[0] - tol:
        x_req = x_start[0] if x_start[0] > hi[0] else x0
        side = "above the largest" if x_req > hi[0] else "below the smallest"
        bound = np.sqrt(hi[0] if x_req > hi[0] else lo[0])
        raise LimitViolation(
            f"`sd0` = {np.sqrt(x_req):.6g} is {side} path speed {bound:.6g} at s = {s[0]:.6g} from which "
            "the path can be followed within the limits — hint: change `sd0`")
    x, u, _ = forward_pass(A, B, L, H, delta, lo, hi, min(max(x0, lo[0]), hi[0]))
    return x, u, lo, hi


def _speed_range(name: str, value: Any) -> tuple[float, float]:
    """``ṡ`` given as a value or a ``(min, max)`` range → the range of ``ṡ²``."""
    pair = value if isinstance(value, tuple | list) else (value, value)
    if len(pair) != 2:
        raise InvalidInput(f"`{name}` must be a path speed or a (min, max) pair, got {value!r}")
    lo, hi = (as_scalar(name, v) for v in pair)
    if lo < 0.0 or hi < lo:
        raise InvalidInput(f"`{name}` must be ≥ 0 (a path speed, 1/s) with min ≤ max, got {value!r}")
    return lo * lo, hi * hi


@dataclass(frozen=True, slots=True, eq=False)
class _TcpSamples:
    """What a TCP constraint reads, from joint samples: ``v = J(q) q̇``."""

    t: FloatArray
    velocity: FloatArray
    angular_velocity: FloatArray


def evaluate_on_joint_samples(cons: tuple, samples: Any, robot: Any | None) -> ConstraintReport:
    """Every constraint on joint samples; TCP constraints get the TCP twist ``J(q) q̇``."""
    tcp = None
    evals = []
    for c in cons:
        if isinstance(c, TcpConstraint):
            if tcp is None:
                J = np.asarray(robot.jacobian(samples.q)).reshape(len(samples.t), 6, samples.q.shape[1])
                tw = np.einsum("nij,nj->ni", J, samples.qd)
                tcp = _TcpSamples(samples.t, tw[:, :3], tw[:, 3:])
            evals.append(c.evaluate(tcp))
        else:
            evals.append(c.evaluate(samples))
    return ConstraintReport(tuple(evals))


def _check_samples(traj: RetimedTrajectory, period: float) -> FloatArray:
    """Every ``period`` and the end. (The nodes need no samples: the LP holds every constraint
    exactly there, on both sides of the ``s̈`` step.)"""
    T = traj.duration
    check_sample_budget(sample_count(T, period), dof=traj.dof,
                        what=f"verifying a {T:.4g} s timing every {period:g} s",
                        hint="the limits allow only a very slow motion: check their units")
    return np.append(np.arange(0.0, T, period), T)


def time_optimal(
    path: Any,
    limits: Any,
    *,
    robot: Any | None = None,
    grid: int = 1000,
    sd0: float | tuple[float, float] = 0.0,
    sd1: float | tuple[float, float] = 0.0,
    verify_period: float = 1e-3,
    sd_max: float | None = None,
) -> TimeOptimalResult:
    """The fastest timing of a fixed path within velocity, acceleration, torque and jerk limits.

    Parameters
    ----------
    path : Trajectory, scipy PPoly/CubicSpline or JointPath
        The geometric joint path ``q(s)`` (a trajectory's time is read as ``s``).
    limits : JointLimits or sequence of Constraint
        Joint ``velocity``/``acceleration``/``jerk``/``torque`` limits, or constraint
        objects: :class:`~motionstack.limits.JointDerivativeConstraint`,
        :class:`~motionstack.limits.JointTorqueConstraint`,
        :class:`~motionstack.limits.TcpConstraint` (``'TCP speed'``),
        :class:`~motionstack.dynamics.TorqueSpeedCurve`.
    robot : Robot, optional
        Needed for torque limits given in a ``JointLimits`` and for TCP constraints.
    grid : int
        Number of grid intervals along ``s`` (``grid + 1`` nodes), ≥ 2.
    sd0, sd1 : float or (float, float)
        Path speed ``ṡ`` at the start and the end (1/s), ≥ 0, or a ``(min, max)`` range
        (the start then takes the fastest admissible value in it).
    verify_period : float
        Sample spacing of the verification (s).
    sd_max : float, optional
        A cap on the path speed ``ṡ`` everywhere (1/s).

    Returns
    -------
    TimeOptimalResult
        The timed trajectory (``duration``, ``dof``, ``sample(t)``), with its ``report``
        and where each limit binds (``binding_spans``).

    Raises
    ------
    InvalidInput
        A malformed argument (the message names it).
    LimitViolation
        No timing respects the limits (the message names ``s``, the joint and the
        constraint), or ``sd0`` is too high.

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.interpolate import CubicSpline
    >>> from motionstack import JointLimits
    >>> path = CubicSpline([0.0, 0.5, 1.0], [[0.0, 0.0], [1.0, 0.5], [0.0, 1.0]])
    >>> res = time_optimal(path, JointLimits(velocity=[1.0, 1.0], acceleration=[2.0, 2.0]), grid=200)
    >>> round(res.duration, 2), res.report.violations()
    (3.01, [])
    >>> res.sample([0.0, res.duration]).q.shape                 # the result is the trajectory
    (2, 2)
    """
    p = as_path(path)
    if isinstance(grid, bool) or not isinstance(grid, int | np.integer) or not 2 <= grid <= MAX_GRID:
        raise InvalidInput(f"`grid` must be an integer in [2, {MAX_GRID:,}] (grid intervals), got {grid!r}"[:200])
    grid = int(grid)
    x_start, x_end = _speed_range("sd0", sd0), _speed_range("sd1", sd1)
    x_max = np.inf
    if sd_max is not None:
        cap = as_scalar("sd_max", sd_max)
        if cap <= 0.0:
            raise InvalidInput(f"`sd_max` must be > 0 (a path speed, 1/s), got {cap!r}")
        x_max = cap * cap
    period = as_scalar("verify_period", verify_period)
    if not 0.0 < period <= 0.1:
        raise InvalidInput(f"`verify_period` must be in (0, 0.1] s, got {period!r}")
    cons = gather_constraints(limits, p.dof, robot=robot)
    geo, stack, third = _geometry_and_forms(p, cons, robot, grid)
    s_fine = geo.s
    s = s_fine[::2]
    delta = np.diff(s)
    factor = np.ones_like(stack.a)
    timing_cons = tuple(c for c in cons if not is_jerk(c))
    repairs = 0
    if any(getattr(c, "linearised", False) for c in cons):  # tangent rows at the last profile
        for _ in range(_LINEARISATIONS):
            x, u, _, _ = _solve(stack, delta, s_fine, None, x_start, x_end, x_max)
            x_fine = np.interp(s_fine, s, x)          # x is linear in s on every interval
            stack, third = _forms(cons, geo, x_fine)
        factor = np.ones_like(stack.a)
    while True:
        for _ in range(_MAX_REPAIRS):  # shrink where the quadratic model predicts an overshoot
            x, u, _, _ = _solve(stack, delta, s_fine, factor, x_start, x_end, x_max)
            peak = stack.interval_peaks(u, x)
            if peak.max() <= 1.0 + LIMIT_RTOL:
                break
            shrink = _shrink_factor(peak)
            old = factor.copy()
            for k in (0, 1, 2):
                factor[k::2][:len(u)] = np.minimum(factor[k::2][:len(u)], old[k::2][:len(u)] * shrink)
            repairs += 1
        sd = np.sqrt(np.maximum(x, 0.0))
        traj = RetimedTrajectory(p, constant_acceleration_law(s, sd))
        samples = traj.sample(_check_samples(traj, period))
        report = evaluate_on_joint_samples(timing_cons, samples, robot)
        if report.worst <= 1.0 + LIMIT_RTOL:
            break
        if repairs >= _MAX_REPAIRS:
            v = report.first_violation()
            raise LimitViolation(f"time_optimal could not repair the grid overshoot: {v.describe() if v else ''} "
                                 "— hint: raise `grid`")
        factor = _shrink(factor, stack, report, samples.t, traj, s_fine)
        repairs += 1
    lower_bound = traj.duration
    sdd = u
    if third:
        traj, sd, sdd, report, more = jerk_limited(p, stack, third, geo, x, factor, cons, evaluate_on_joint_samples,
                                                   period=period, robot=robot)
        repairs += more
        x = sd * sd
        u = 0.5 * (sdd[:-1] + sdd[1:])
    spans = _binding_spans(stack, stack.ratios(u, x), s)
    return TimeOptimalResult(traj, s, sd, sdd, spans, report, repairs, lower_bound)


def _shrink_factor(ratio: FloatArray) -> FloatArray:
    """Limit factor for a measured ratio ``r``: ``1/(1 + 2(r − 1))`` where ``r > 1`` (twice the
    excess, since the solution moves when a limit shrinks and the peak moves with it), else 1."""
    excess = np.maximum(np.asarray(ratio, dtype=float) - 1.0, 0.0)
    return np.where(excess > LIMIT_RTOL, 1.0 / (1.0 + 2.0 * excess + _REPAIR_MARGIN), 1.0)


def _shrink(factor: FloatArray, stack: StackedForms, report: ConstraintReport, t: FloatArray,
            traj: RetimedTrajectory, s_grid: FloatArray) -> FloatArray:
    """Shrink each exceeded limit by its excess at the two nodes of the offending interval."""
    s_t, _, _, _ = traj.path_state(t)
    n = np.clip(np.searchsorted(s_grid, s_t, side="right") - 1, 0, len(s_grid) - 2)
    out = factor.copy()
    for ev in report.evaluations:
        over = ev.ratio > 1.0
        if not over.any():
            continue
        cols = np.flatnonzero(np.array([f.constraint is ev.constraint for f in stack.forms])[stack.owner])
        for col in cols:
            j = int(stack.component[col])
            if j >= ev.ratio.shape[1]:
                continue
            k = np.flatnonzero(over[:, j])
            shrink = _shrink_factor(ev.ratio[k, j])
            np.minimum.at(out[:, col], n[k], factor[n[k], col] * shrink)
            np.minimum.at(out[:, col], n[k] + 1, factor[n[k] + 1, col] * shrink)
    return out
