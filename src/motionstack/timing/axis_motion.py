"""A multi-axis point-to-point problem and its timed result.

:class:`MotionSpec` (built and validated by :func:`motion_spec`) is the problem every
point-to-point timer reads — :func:`motionstack.timing.multi_axis.synchronize` (laws and
profiles, shared with the Cartesian package) and
:func:`motionstack.joint.point_to_point`. :class:`SynchronizedMotion` is their result:
the trajectory, what bound its duration (a :class:`~motionstack.limits.Binding`), each
axis's own minimum duration, exact extrema (from the polynomial pieces, or the normalised
law's/profile's extrema scaled by the displacement) and the constraint report built on them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, get_args

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput, LimitViolation
from ..limits import Binding, ConstraintReport, JointLimits, joint_constraints
from ..trajectory import JointSamples
from ..validation import (
    FloatArray,
    as_positive_scalar,
    as_vector,
    check_choice,
    check_finite_result,
)
from .limit_report import exact_report
from .piecewise import PiecewisePolynomial
from .piecewise_extrema import (
    AccelerationJump,
    Extrema,
    acceleration_jumps,
    extrema,
    verify_limits,
    warn_acceleration_steps,
)
from .sync_modes import POINT_TO_POINT_SYNC, PointToPointSync
from .synchronized import ProfileParameter, SynchronizedTrajectory

__all__ = [
    "LAW_NAMES",
    "PROFILE_LAWS",
    "TINY_MOTION",
    "LawChoice",
    "MotionSpec",
    "ProfileLaw",
    "SynchronizedMotion",
    "check_given_duration",
    "motion_extrema",
    "motion_spec",
    "verify_motion",
]

MAX_DURATION = 1e9  # s: a motion longer than this is a unit mistake, and T³ would overflow beyond ~1e102

LawChoice = Literal["cubic", "quintic", "septic", "harmonic", "cycloidal", "trapezoidal", "double_s"]
LAW_NAMES: tuple[str, ...] = get_args(LawChoice)
ProfileLaw = Literal["trapezoidal", "double_s"]
PROFILE_LAWS: tuple[str, ...] = get_args(ProfileLaw)
_DURATION_RTOL = 1e-9  # a given duration may undercut the minimum by this much (rounding)
TINY_MOTION = 1e-14  # rad: smaller displacements are treated as none
_ORDERS = {"velocity": 1, "acceleration": 2, "jerk": 3}


@dataclass(frozen=True, slots=True, eq=False)
class MotionSpec:
    """A validated point-to-point problem (build it with :func:`motion_spec`).

    Attributes
    ----------
    q0, q1 : ndarray, shape (dof,)
        Start and goal, rad (or m).
    h : ndarray, shape (dof,)
        Displacement ``q1 − q0``, rad, with entries below 1e-14 rad set to 0.
    v0, v1 : ndarray, shape (dof,)
        Boundary velocities, rad/s.
    a0, a1 : ndarray, shape (dof,)
        Boundary accelerations, rad/s² (quintic only).
    limits : JointLimits or None
        Limits broadcast to ``dof`` joints.
    duration : float or None
        Requested duration, s.
    law : str
        One of :data:`LAW_NAMES`.
    sync : {"phase", "time"}
        How the joints are synchronised (:data:`~motionstack.timing.PointToPointSync`).
    accel_time : float or None
        Trapezoid acceleration time over a duration without limits, s.
    """

    q0: FloatArray
    q1: FloatArray
    h: FloatArray
    v0: FloatArray
    v1: FloatArray
    a0: FloatArray
    a1: FloatArray
    limits: JointLimits | None
    duration: float | None
    law: str
    sync: PointToPointSync
    accel_time: float | None

    @property
    def dof(self) -> int:
        """Number of axes."""
        return int(self.q0.shape[0])

    @property
    def has_boundary_velocity(self) -> bool:
        """Whether some boundary velocity is non-zero."""
        return bool(np.any(self.v0) or np.any(self.v1))

    @property
    def has_boundary_acceleration(self) -> bool:
        """Whether some boundary acceleration is non-zero."""
        return bool(np.any(self.a0) or np.any(self.a1))


def motion_spec(
    q0: ArrayLike,
    q1: ArrayLike,
    *,
    limits: JointLimits | None = None,
    duration: float | None = None,
    law: LawChoice = "double_s",
    v0: ArrayLike | None = None,
    v1: ArrayLike | None = None,
    a0: ArrayLike | None = None,
    a1: ArrayLike | None = None,
    sync: PointToPointSync = "phase",
    accel_time: float | None = None,
) -> MotionSpec:
    """Validate a point-to-point problem (parameters as for :func:`motionstack.joint.point_to_point`).

    Returns
    -------
    MotionSpec

    Raises
    ------
    InvalidInput
        Unknown law or sync mode, no axis, mismatched lengths, NaN/inf, booleans or
        strings given as numbers, a non-positive duration, limits that are not a
        :class:`JointLimits`, neither a duration nor limits, boundary accelerations with a
        law other than quintic, or a displacement too large for floating point.
    LimitViolation
        A start or goal outside the position limits, or a boundary velocity above the
        velocity limit.

    Examples
    --------
    >>> spec = motion_spec([0.0, 1.0], [1.0, 1.0], duration=2.0, law="quintic")
    >>> spec.dof, spec.h.tolist()
    (2, [1.0, 0.0])
    """
    law = check_choice("law", law, LAW_NAMES)
    sync = check_choice("sync", sync, POINT_TO_POINT_SYNC)
    q0 = as_vector("q0", q0)
    dof = q0.shape[0]
    if dof == 0:
        raise InvalidInput("`q0` must give at least one joint position, got none")
    q1 = as_vector("q1", q1, size=dof)
    zeros = np.zeros(dof)
    v0v = zeros if v0 is None else as_vector("v0", v0, size=dof)
    v1v = zeros if v1 is None else as_vector("v1", v1, size=dof)
    a0v = zeros if a0 is None else as_vector("a0", a0, size=dof)
    a1v = zeros if a1 is None else as_vector("a1", a1, size=dof)
    if limits is None and duration is None:
        raise InvalidInput("give `duration` (s) or `limits` (JointLimits) to time the motion")
    big_t = None if duration is None else as_positive_scalar("duration", duration)
    if big_t is not None and big_t > MAX_DURATION:
        raise InvalidInput(f"`duration` = {big_t:.3g} s is beyond {MAX_DURATION:.0e} s (about 30 years) — "
                           "its powers overflow; give a duration in seconds")
    if accel_time is not None:
        accel_time = as_positive_scalar("accel_time", accel_time)
    if limits is not None:
        if not isinstance(limits, JointLimits):
            raise InvalidInput(f"`limits` must be a JointLimits, got {type(limits).__name__}")
        limits = limits.broadcast(dof)
        _check_endpoints(q0, q1, limits)
        signed = law == "double_s"  # double-S plans with the signed bounds; other laws with the symmetric one
        # a double-S start state beyond the limits brakes first; a target state must be inside
        checked = (("v1", v1v),) if law == "double_s" else (("v0", v0v), ("v1", v1v))
        for name, vb in checked:
            _check_boundary(name, vb, limits, "velocity", signed=signed)
    if (np.any(a0v) or np.any(a1v)) and law not in ("quintic", "double_s"):
        raise InvalidInput(f"boundary accelerations `a0`/`a1` need law 'quintic' or 'double_s', got {law!r}")
    if (np.any(a0v) or np.any(a1v)) and law == "double_s" and limits is None:
        raise InvalidInput("law 'double_s' with boundary accelerations `a0`/`a1` needs `limits` (JointLimits)")
    if limits is not None and law == "double_s":
        _check_boundary("a1", a1v, limits, "acceleration", signed=True)
    with np.errstate(over="ignore", invalid="ignore"):
        h = q1 - q0
    check_finite_result("q1 − q0", h, cause="`q0`/`q1` are too far apart for floating point")
    # Displacements below floating-point resolution are no motion (their limits-based
    # timing would under/overflow); the end position is then off by less than this.
    h = np.where(np.abs(h) < TINY_MOTION, 0.0, h)
    return MotionSpec(q0, q1, h, v0v, v1v, a0v, a1v, limits, big_t, law, sync, accel_time)


def _check_boundary(name: str, x: FloatArray, limits: JointLimits, quantity: str, *, signed: bool) -> None:
    """Raise :class:`LimitViolation` if the boundary ``quantity`` ``x`` leaves the limits.

    ``signed``: against ``[quantity_min, quantity_max]``; else against the symmetric
    ``quantity`` (which is ``min(max, −min)`` for signed bounds: what the other laws plan with).
    """
    sym = getattr(limits, quantity)
    if sym is None:
        return
    unit = "rad/s" if quantity == "velocity" else "rad/s²"
    what = "a boundary velocity" if quantity == "velocity" else "a target acceleration"
    lo, hi = getattr(limits, f"{quantity}_min"), getattr(limits, f"{quantity}_max")
    if signed and limits.asymmetric(quantity):
        above, below = x > hi * (1 + 1e-12), x < lo * (1 + 1e-12)
        bad = np.flatnonzero(above | below)
        if bad.size:
            i = int(bad[0])
            side, field, bound = ("above", "max", hi[i]) if above[i] else ("below", "min", lo[i])
            raise LimitViolation(
                f"`{name}` of joint {i + 1} = {float(x[i])!r} {unit} is {side} `{quantity}_{field}` = "
                f"{float(bound)!r} {unit} — hint: {what} must lie within [{quantity}_min, {quantity}_max]"
            )
        return
    bad = np.flatnonzero(np.abs(x) > sym * (1 + 1e-12))
    if bad.size:
        i = int(bad[0])
        kind = "the" if not limits.asymmetric(quantity) else "the symmetric (min(max, −min))"
        raise LimitViolation(
            f"`{name}` of joint {i + 1} = {float(x[i])!r} exceeds {kind} {quantity} limit "
            f"{float(sym[i])!r} — hint: {what} must lie within the limit"
        )


def _check_endpoints(q0: FloatArray, q1: FloatArray, limits: JointLimits) -> None:
    for name, q in (("q0", q0), ("q1", q1)):
        bad = np.flatnonzero(~limits.within_position(q, tol=1e-12))
        if bad.size:
            i = int(bad[0])
            lo = float(limits.position_min[i]) if limits.position_min is not None else -np.inf
            hi = float(limits.position_max[i]) if limits.position_max is not None else np.inf
            raise LimitViolation(
                f"`{name}` of joint {i + 1} = {float(q[i])!r} lies outside the joint range [{lo!r}, {hi!r}]"
            )


def check_given_duration(big_t: float, t_min: float) -> None:
    """Raise :class:`LimitViolation` if the requested ``big_t`` (s) undercuts ``t_min`` (s)."""
    if big_t < t_min * (1.0 - _DURATION_RTOL):
        raise LimitViolation(
            f"`duration` = {big_t!r} s is shorter than the {t_min:.9g} s the limits allow — "
            "hint: lengthen it or omit it to get the fastest motion"
        )


class SynchronizedMotion:
    """A synchronised point-to-point motion of several axes and how it was timed.

    Behaves as a :class:`~motionstack.Trajectory` (``duration``, ``dof``, ``sample``).

    Attributes
    ----------
    trajectory : SynchronizedTrajectory or PiecewisePolynomial
        The underlying trajectory.
    law : str
        The law or profile used.
    binding : Binding or None
        The limit that set the duration (:class:`~motionstack.limits.Binding`, ``fraction``
        1.0): ``quantity`` ``"velocity"``, ``"acceleration"`` or ``"jerk"`` of ``joint``
        (numbered from 1); ``"position"`` (a joint's range: its fastest in-range profile);
        ``"synchronization"`` with ``joint`` ``None`` (a joint with boundary states could
        not last the slowest joint's own minimum, so all last longer); ``"waypoints"`` for
        a motion through waypoints (the joint whose segments take longest). ``None`` when
        no limit set it: a given ``duration``, or no motion.
    sync : {"phase", "time"}
        ``"phase"`` (one normalised profile) or ``"time"`` (start and stop together).
    min_durations : ndarray, shape (dof,)
        Each axis's own minimum duration under the limits, s (Ruckig's
        ``independent_min_durations``); zeros when timed by a duration alone.
    limits : JointLimits or None
        The limits it was timed and verified with.
    """

    __slots__ = ("trajectory", "law", "binding", "sync", "min_durations", "limits", "_peak", "_report")

    def __init__(self, trajectory: SynchronizedTrajectory | PiecewisePolynomial, *, law: str,
                 binding: Binding | None, sync: PointToPointSync, min_durations: FloatArray,
                 limits: JointLimits | None) -> None:
        self.trajectory = trajectory
        self.law = law
        self.binding = binding
        self.sync = sync
        self.min_durations = np.asarray(min_durations, dtype=np.float64)
        self.min_durations.flags.writeable = False
        self.limits = limits
        self._peak: dict[str, FloatArray] | None = None
        self._report: ConstraintReport | None = None

    @property
    def duration(self) -> float:
        """Total time, s."""
        return self.trajectory.duration

    @property
    def dof(self) -> int:
        """Number of axes."""
        return self.trajectory.dof

    def sample(self, t: ArrayLike) -> JointSamples:
        """States at times ``t`` (s, scalar or 1-D array); arrays of shape (N, dof)."""
        return self.trajectory.sample(t)

    def extrema(self, order: int) -> Extrema:
        """Exact signed minimum and maximum per axis of the ``order``-th derivative.

        Parameters
        ----------
        order : int
            0 position (rad), 1 velocity (rad/s), 2 acceleration (rad/s²), 3 jerk (rad/s³).

        Returns
        -------
        Extrema
            ``low``, ``high`` (shape (dof,)) and the times ``t_low``, ``t_high`` (s).

        Raises
        ------
        InvalidInput
            ``order`` not in 0–3.
        """
        return motion_extrema(self.trajectory, order)

    @property
    def peak(self) -> dict[str, FloatArray]:
        """Per-axis peak ``velocity``, ``acceleration`` and ``jerk``, shape (dof,) each (exact)."""
        if self._peak is None:
            self._peak = {name: self.extrema(order).peak for name, order in _ORDERS.items()}
        return self._peak

    @property
    def report(self) -> ConstraintReport:
        """The motion against its :attr:`limits`, from the exact extrema (computed on first use).

        ``report.peak_values()`` per joint (SI), ``report.peak_fractions()`` (fractions of
        the limits), ``report.binding`` the limit closest to its bound; empty without limits.
        """
        if self._report is None:
            self._report = exact_report(self, self.limits)
        return self._report

    def __repr__(self) -> str:
        return (
            f"{type(self).__name__}(law={self.law!r}, dof={self.dof}, duration={self.duration:.6g}, "
            f"binding={self.binding!r}, sync={self.sync!r})"
        )


def motion_extrema(traj: SynchronizedTrajectory | PiecewisePolynomial, order: int) -> Extrema:
    """Exact extrema of the ``order``-th derivative per axis (0–3).

    From the polynomial pieces, or from the normalised law's/profile's extrema scaled by
    the displacement ``h`` (a negative ``h`` swaps low and high).
    """
    if isinstance(order, bool) or order not in (0, 1, 2, 3):
        raise InvalidInput(f"`order` must be 0, 1, 2 or 3, got {order!r}")
    if isinstance(traj, PiecewisePolynomial):
        return extrema(traj, order)
    h, par = traj.h, traj.parameter
    if isinstance(par, ProfileParameter):
        e = extrema(par.profile, order)
        lo, hi, t_lo, t_hi = float(e.low[0]), float(e.high[0]), float(e.t_low[0]), float(e.t_high[0])
    else:
        big_t = par.duration
        if big_t == 0.0:
            base = traj.q0 + h if order == 0 else np.zeros_like(h)
            zero = np.zeros_like(h)
            return Extrema(base.copy(), base.copy(), zero, zero.copy())
        lo, hi, tau_lo, tau_hi = par.law.extrema(order)
        lo, hi, t_lo, t_hi = lo / big_t**order, hi / big_t**order, tau_lo * big_t, tau_hi * big_t
    pos = h >= 0.0
    low = np.where(pos, h * lo, h * hi)
    high = np.where(pos, h * hi, h * lo)
    if order == 0:
        low, high = low + traj.q0, high + traj.q0
    return Extrema(low, high, np.where(pos, t_lo, t_hi), np.where(pos, t_hi, t_lo))


def verify_motion(traj: SynchronizedTrajectory | PiecewisePolynomial, limits: JointLimits, *, what: str) -> None:
    """Raise :class:`LimitViolation` unless ``traj`` respects ``limits`` at every instant.

    Piecewise trajectories are checked exactly per piece (positions too: boundary
    velocities can overshoot). A phase-synchronised motion follows σ monotonically from
    0 to 1, so it stays between its (already checked) end positions; its peaks are
    ``|h|`` times σ's.

    Raises
    ------
    LimitViolation
        Naming the joint (from 1), the quantity, the value and the limit.
    """
    if isinstance(traj, PiecewisePolynomial):
        verify_limits(traj, limits, what=what, hint="lengthen the duration or lower the boundary velocities",
                      smooth_alternative="law 'double_s', 'quintic' or 'septic'")
        return
    problems = []
    for c in joint_constraints(limits, quantities=("velocity", "acceleration", "jerk")):
        e = motion_extrema(traj, c.order)  # signed: each side against its own bound
        v = c.violation_of_extrema(e.low, e.high)
        if v is not None:
            problems.append(v.describe())
    if problems:
        raise LimitViolation(f"{what}: " + "; ".join(problems))
    if limits.jerk is not None and isinstance(traj.parameter, ProfileParameter):
        # one normalised profile σ for all joints: its steps scaled by the largest |h|
        size, t = acceleration_jumps(traj.parameter.profile)
        warn_acceleration_steps(AccelerationJump(size * float(np.max(np.abs(traj.h), initial=0.0)), t), limits,
                                duration=traj.duration, what=what,
                                smooth_alternative="law 'double_s', 'quintic' or 'septic'", stacklevel=5)


