"""Joint constraints: position range, velocity/acceleration/jerk bounds and torque given a dynamic model.

Part of the constraint layer (:mod:`motionstack.limits`); each evaluates ratios to its limit
on samples or exact peaks and gives the uniform time scale that satisfies it.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import FloatArray, as_float_array, as_positive_vector
from .constraint import (
    JOINT_QUANTITIES,
    LIMIT_RTOL,
    Constraint,
    DynamicModel,
    Evaluation,
    PathForm,
    Violation,
    path_field,
)
from .joint_limits import SIGNED_QUANTITIES, JointLimits

__all__ = ["JointDerivativeConstraint", "JointPositionConstraint", "JointTorqueConstraint", "joint_constraints",
           "uniform_torque_scale"]

_ORDER = {"velocity": 1, "acceleration": 2, "jerk": 3}
_SAMPLE_FIELD = {1: "qd", 2: "qdd", 3: "qddd"}
_SUFFIX = {0: "", 1: "/s", 2: "/s²", 3: "/s³"}


def _derivative_unit(order: int, units: Sequence[str] | None, j: int) -> str:
    """SI unit of the ``order``-th derivative of joint ``j`` (0-based); empty when unknown."""
    return "" if units is None else units[j] + _SUFFIX[order]


class JointDerivativeConstraint(Constraint):
    """``lowerᵢ ≤ q⁽ᵏ⁾ᵢ ≤ limitᵢ`` for k = 1 (velocity), 2 (acceleration) or 3 (jerk).

    Symmetric (``lower = −limit``, the default) or signed: an asymmetric velocity or
    acceleration bound (:class:`JointLimits` ``velocity_min``/``velocity_max``). A
    positive value is measured against ``limit``, a negative one against ``lower``; a
    violation of a signed bound names the side (``exceeds its maximum`` / ``is below its
    minimum``).

    Parameters
    ----------
    quantity : {'velocity', 'acceleration', 'jerk'}
    limit : array_like, shape (dof,)
        Positive (upper) limits in rad/s, rad/s², rad/s³ (m-based for prismatic joints).
    lower : array_like, shape (dof,), optional
        Negative lower limits, same units; default ``−limit``.
    units : sequence of {'rad', 'm'}, optional
        Each joint's position unit, used in messages.
    """

    def __init__(self, quantity: str, limit: ArrayLike, *, lower: ArrayLike | None = None,
                 units: Sequence[str] | None = None) -> None:
        if quantity not in _ORDER:
            raise InvalidInput(f"`quantity` must be one of {', '.join(map(repr, _ORDER))}, got {quantity!r}")
        self.quantity = quantity
        self.order = _ORDER[quantity]
        self.limit = as_positive_vector(quantity, limit)
        if lower is None:
            self.lower = -self.limit
        else:
            magnitude = as_positive_vector(f"-{quantity}_min", -as_float_array(f"{quantity}_min", lower),
                                           size=self.limit.shape[0])
            self.lower = -magnitude
        self.signed = bool(np.any(self.lower != -self.limit))
        self.units = None if units is None else tuple(units)

    def __repr__(self) -> str:
        text = f"JointDerivativeConstraint({self.quantity!r}, limit={np.array2string(self.limit, separator=', ')}"
        if self.signed:
            text += f", lower={np.array2string(self.lower, separator=', ')}"
        return text + ")"

    def limit_of(self, component: int) -> float:
        return float(self.limit[component])

    def ratio_of_peaks(self, peaks: FloatArray) -> FloatArray:
        """Ratios of exact per-joint peaks ``|q⁽ᵏ⁾|`` (shape (dof,)) to the limit.

        Against a signed bound the sign of a peak is unknown here: the smaller magnitude
        ``min(limit, −lower)`` is used (conservative); :meth:`ratio_of_extrema` is exact.
        """
        return np.asarray(peaks, dtype=float) / np.minimum(self.limit, -self.lower)

    def ratio_of_extrema(self, low: ArrayLike, high: ArrayLike) -> FloatArray:
        """Ratios of exact per-joint extrema (signed lowest and highest ``q⁽ᵏ⁾``, shape (dof,)
        each) to the bound on their side: ``max(high/limit, low/lower)``, clipped at 0."""
        low, high = np.asarray(low, dtype=float), np.asarray(high, dtype=float)
        return np.maximum(np.maximum(high, 0.0) / self.limit, np.minimum(low, 0.0) / self.lower)

    def scale_for_ratio(self, ratio: float) -> float:
        return max(1.0, float(ratio) ** (1.0 / self.order))

    def violation_of_peaks(self, peaks: ArrayLike, *, times: ArrayLike | None = None,
                           rtol: float = LIMIT_RTOL) -> Violation | None:
        """The worst joint whose exact peak ``|q⁽ᵏ⁾|`` (shape (dof,), at ``times``) exceeds its limit.

        Against a signed bound prefer :meth:`violation_of_extrema` (this one compares with
        the smaller magnitude, conservative).
        """
        peaks = np.asarray(peaks, dtype=float)
        ratio = self.ratio_of_peaks(peaks)
        if not np.any(ratio > 1.0 + rtol):
            return None
        j = int(np.argmax(ratio))
        t = None if times is None else float(np.asarray(times)[j])
        bound = float(min(self.limit[j], -self.lower[j]))
        return Violation(self.quantity, j + 1, t, float(peaks[j]), bound, _derivative_unit(self.order, self.units, j),
                         t)

    def violation_of_extrema(self, low: ArrayLike, high: ArrayLike, *, t_low: ArrayLike | None = None,
                             t_high: ArrayLike | None = None, rtol: float = LIMIT_RTOL) -> Violation | None:
        """The worst joint whose exact extrema (signed ``low``/``high`` of ``q⁽ᵏ⁾``, shape (dof,),
        attained at ``t_low``/``t_high``, s) leave ``[lower, limit]``; a signed bound names the side."""
        low, high = np.asarray(low, dtype=float), np.asarray(high, dtype=float)
        above = np.maximum(high, 0.0) / self.limit
        below = np.minimum(low, 0.0) / self.lower
        worst = np.maximum(above, below)
        if not np.any(worst > 1.0 + rtol):
            return None
        j = int(np.argmax(worst))
        hi = bool(above[j] >= below[j])
        times = t_high if hi else t_low
        t = None if times is None else float(np.asarray(times)[j])
        return self.describe_violation(j, t, t, float(high[j] if hi else low[j]))  # type: ignore[arg-type]

    def path_form(self, geometry: Any) -> PathForm:
        """This constraint along a path ``q(s)`` (TOPP-RA form, see :class:`PathForm`).

        With ``q̇ = q'ṡ``, ``q̈ = q's̈ + q''ṡ²`` and ``q⃛ = q's⃛ + 3q''ṡs̈ + q'''ṡ³``:
        velocity ``q'²·ṡ² ≤ v²`` (``power = 2``; as ``ṡ ≥ 0``, ``v`` is ``limit`` where
        ``q' ≥ 0`` and ``−lower`` where ``q' < 0``), acceleration
        ``lower ≤ q'·s̈ + q''·ṡ² ≤ limit``, jerk the third-order form.

        Parameters
        ----------
        geometry : object
            With arrays ``dq``, ``ddq`` (and ``dddq`` for jerk), shape (N, dof): the path's
            first, second (and third) derivatives with respect to ``s`` at the grid points.
        """
        who = f"the joint {self.quantity} constraint"
        dq = path_field(geometry, "dq", who)
        zero = np.zeros_like(dq)
        lim = np.broadcast_to(self.limit, dq.shape)
        low = np.broadcast_to(self.lower, dq.shape)
        if self.order == 1:
            v = np.where(dq >= 0.0, lim, -low)
            return PathForm(self, "second-order", zero, dq * dq, zero, np.full(dq.shape, -np.inf), v * v, 2)
        ddq = path_field(geometry, "ddq", who)
        if self.order == 2:
            return PathForm(self, "second-order", dq, ddq, zero, low, lim)
        dddq = path_field(geometry, "dddq", who)
        return PathForm(self, "third-order", dq, 3.0 * ddq, dddq, low, lim)

    def evaluate(self, samples: Any) -> Evaluation:
        values = getattr(samples, _SAMPLE_FIELD[self.order])
        ratio = np.maximum(np.maximum(values, 0.0) / self.limit, np.minimum(values, 0.0) / self.lower)
        worst = float(np.max(ratio)) if ratio.size else 0.0
        return Evaluation(self, samples.t, values, ratio, self.scale_for_ratio(worst))

    def describe_violation(self, component: int, time: float, peak_time: float, value: float) -> Violation:
        unit = _derivative_unit(self.order, self.units, component)
        if self.signed:
            side = "max" if value >= 0.0 else "min"
            bound = self.limit[component] if side == "max" else self.lower[component]
            return Violation(self.quantity, component + 1, time, float(value), float(bound), unit, peak_time, side)
        return Violation(self.quantity, component + 1, time, abs(value), self.limit_of(component), unit, peak_time)


class JointPositionConstraint(Constraint):
    """``position_minᵢ ≤ qᵢ ≤ position_maxᵢ`` (either side may be ``None``).

    The ratio is ``1 + excess / span`` where ``excess`` is how far ``q`` lies outside the
    range (negative inside) and ``span = max(1, position_max − position_min)``, so the
    relative tolerance of :func:`evaluate` is a fraction of the joint's range. A uniform
    time stretch cannot repair a position violation (``time_scale = inf``).
    """

    quantity = "position"

    def __init__(self, position_min: ArrayLike | None, position_max: ArrayLike | None, *,
                 units: Sequence[str] | None = None) -> None:
        if position_min is None and position_max is None:
            raise InvalidInput("JointPositionConstraint needs `position_min` or `position_max`")
        self.position_min = None if position_min is None else np.asarray(position_min, dtype=float)
        self.position_max = None if position_max is None else np.asarray(position_max, dtype=float)
        self.units = None if units is None else tuple(units)
        span = 1.0
        if self.position_min is not None and self.position_max is not None:
            span = np.maximum(self.position_max - self.position_min, 1.0)
        self._span = span

    def __repr__(self) -> str:
        return f"JointPositionConstraint(position_min={self.position_min!r}, position_max={self.position_max!r})"

    def limit_of(self, component: int) -> float:
        return float("nan")  # replaced in describe_violation by the bound that was crossed

    def excess(self, low: FloatArray, high: FloatArray) -> FloatArray:
        """Ratios for given lowest and highest positions per joint (exact extrema), shape (dof,)."""
        e = np.full(np.shape(high), -np.inf)
        if self.position_max is not None:
            e = np.maximum(e, np.asarray(high) - self.position_max)
        if self.position_min is not None:
            e = np.maximum(e, self.position_min - np.asarray(low))
        return 1.0 + e / self._span

    def violation_of_extrema(self, low: ArrayLike, high: ArrayLike, *, t_low: ArrayLike, t_high: ArrayLike,
                             rtol: float = LIMIT_RTOL) -> Violation | None:
        """The worst joint whose exact lowest/highest positions (shape (dof,) each) leave the range."""
        low, high = np.asarray(low, dtype=float), np.asarray(high, dtype=float)
        none = np.full(high.shape, -np.inf)
        above = none if self.position_max is None else 1.0 + (high - self.position_max) / self._span
        below = none if self.position_min is None else 1.0 + (self.position_min - low) / self._span
        worst = np.maximum(above, below)
        if not np.any(worst > 1.0 + rtol):
            return None
        j = int(np.argmax(worst))
        hi = bool(above[j] >= below[j])
        t = float(np.asarray(t_high if hi else t_low)[j])
        return self.describe_violation(j, t, t, float(high[j] if hi else low[j]))

    def evaluate(self, samples: Any) -> Evaluation:
        q = samples.q
        ratio = self.excess(q, q) if q.size else np.zeros(q.shape)
        worst = float(np.max(ratio)) if ratio.size else 0.0
        return Evaluation(self, samples.t, q, ratio, self.scale_for_ratio(worst))

    def describe_violation(self, component: int, time: float, peak_time: float, value: float) -> Violation:
        hi = self.position_max is not None and value > self.position_max[component]
        bound = self.position_max[component] if hi else self.position_min[component]  # type: ignore[index]
        return Violation("position", component + 1, time, float(value), float(bound),
                         _derivative_unit(0, self.units, component), peak_time)


class JointTorqueConstraint(Constraint):
    """``|τᵢ| ≤ Uᵢ`` with τ from the robot's inverse dynamics along the samples.

    The uniform scale follows the gravity-aware rule for [Rocco, pp. 57–62]: a stretch by ``k``
    turns ``τ`` into ``g + (τ − g)/k²``, so the smallest ``k`` is found in closed form per
    sample and joint; it is ``inf`` where the gravity torque alone exceeds the limit.

    Parameters
    ----------
    robot : DynamicModel
        Anything with ``inverse_dynamics(q, qd, qdd)`` and ``gravity(q)`` (a ``Robot``).
    limit : array_like, shape (dof,)
        Torque limits, N·m (N for prismatic joints).
    """

    quantity = "torque"
    unit = "N·m"

    def __init__(self, robot: DynamicModel, limit: ArrayLike) -> None:
        self.robot = robot
        self.limit = as_positive_vector("torque", limit)

    def __repr__(self) -> str:
        return f"JointTorqueConstraint(limit={np.array2string(self.limit, separator=', ')})"

    def limit_of(self, component: int) -> float:
        return float(self.limit[component])

    def path_form(self, geometry: Any) -> PathForm:
        """Torques along a path ``q(s)``: ``τ = a(s)·s̈ + b(s)·ṡ² + c(s)``, ``−U ≤ τ ≤ U``.

        From ``M(q)q̈ + C(q, q̇)q̇ + g(q) = τ`` with ``q̇ = q'ṡ``, ``q̈ = q's̈ + q''ṡ²`` and
        the velocity term quadratic in ``q̇`` (``C(q, q'ṡ)q'ṡ = C(q, q')q'·ṡ²``):
        ``a = M q'``, ``b = M q'' + C(q, q')q'``, ``c = g`` (Pham & Pham 2018, eq. 4).
        Three inverse-dynamics (RNEA) calls per grid point give them exactly:
        ``a = ID(q, 0, q') − g``, ``b = ID(q, q', q'') − g``, ``c = g(q)``.

        Parameters
        ----------
        geometry : object
            With arrays ``q``, ``dq``, ``ddq`` of shape (N, dof) at the grid points.
        """
        who = "the joint torque constraint"
        q = path_field(geometry, "q", who)
        dq = path_field(geometry, "dq", who)
        ddq = path_field(geometry, "ddq", who)
        g = np.asarray(self.robot.gravity(q), dtype=float).reshape(q.shape)
        a = np.asarray(self.robot.inverse_dynamics(q, np.zeros_like(q), dq), dtype=float).reshape(q.shape) - g
        b = np.asarray(self.robot.inverse_dynamics(q, dq, ddq), dtype=float).reshape(q.shape) - g
        lim = np.broadcast_to(self.limit, q.shape)
        return PathForm(self, "second-order", a, b, g, -lim, lim)

    def evaluate(self, samples: Any) -> Evaluation:
        if len(samples.t) == 0:
            z = np.zeros((0, self.limit.shape[0]))
            return Evaluation(self, samples.t, z, z, 1.0)
        tau = np.asarray(self.robot.inverse_dynamics(samples.q, samples.qd, samples.qdd))
        ratio = np.abs(tau) / self.limit
        if np.max(ratio) <= 1.0:  # feasible as it is: no gravity torques needed for the scale
            return Evaluation(self, samples.t, tau, ratio, 1.0)
        g = np.asarray(self.robot.gravity(samples.q))
        return Evaluation(self, samples.t, tau, ratio, uniform_torque_scale(tau, g, self.limit))


def uniform_torque_scale(tau: FloatArray, g: FloatArray, limit: FloatArray) -> float:
    """Smallest ``k ≥ 1`` with ``|g + (τ − g)/k²| ≤ U`` everywhere ([Rocco, pp. 57–62], with gravity), or ``inf``.

    With ``x = 1/k²`` each sample and joint is linear in ``x``; where ``d = τ − g ≠ 0`` the
    bound is ``x ≤ (sign(d)·U − g)/d``, feasible for some ``x > 0`` only if ``|g| < U``.
    """
    if np.any(np.abs(g) >= limit * (1.0 + LIMIT_RTOL)) and np.any(np.abs(tau) > limit * (1.0 + LIMIT_RTOL)):
        return float("inf")
    d = tau - g
    with np.errstate(divide="ignore", invalid="ignore"):
        x = np.where(d != 0.0, (np.sign(d) * limit - g) / d, np.inf)
    x_min = float(np.min(x)) if x.size else np.inf
    if x_min >= 1.0:
        return 1.0
    if x_min <= 0.0:
        return float("inf")
    return float(1.0 / np.sqrt(x_min))


def joint_constraints(
    limits: JointLimits,
    *,
    quantities: Iterable[str] = JOINT_QUANTITIES,
    robot: DynamicModel | None = None,
    units: Sequence[str] | None = None,
) -> tuple[Constraint, ...]:
    """The constraints that ``limits`` gives, for the chosen quantities.

    Parameters
    ----------
    limits : JointLimits
    quantities : iterable of {'position', 'velocity', 'acceleration', 'jerk', 'torque'}
        Which of the given limits to include (missing limits are skipped).
    robot : DynamicModel, optional
        Needed for ``'torque'``; without it the torque limit is skipped.
    units : sequence of {'rad', 'm'}, optional
        Each joint's position unit, for messages.

    Returns
    -------
    tuple of Constraint
    """
    wanted = tuple(quantities)
    for q in wanted:
        if q not in (*JOINT_QUANTITIES, "torque"):
            raise InvalidInput(f"unknown quantity {q!r}; choose among {', '.join((*JOINT_QUANTITIES, 'torque'))}")
    out: list[Constraint] = []
    if "position" in wanted and (limits.position_min is not None or limits.position_max is not None):
        out.append(JointPositionConstraint(limits.position_min, limits.position_max, units=units))
    for name in ("velocity", "acceleration", "jerk"):
        value = getattr(limits, name)
        if name in wanted and value is not None:
            if name in SIGNED_QUANTITIES:  # the signed bounds (as given, or ±the symmetric one)
                out.append(JointDerivativeConstraint(name, getattr(limits, f"{name}_max"),
                                                     lower=getattr(limits, f"{name}_min"), units=units))
            else:
                out.append(JointDerivativeConstraint(name, value, units=units))
    if "torque" in wanted and limits.torque is not None and robot is not None:
        out.append(JointTorqueConstraint(robot, limits.torque))
    return tuple(out)
