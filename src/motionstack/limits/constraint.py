"""The constraint layer: every limit check and every uniform stretch in motionstack.

A *constraint* bounds one quantity of a motion — a joint's position, velocity,
acceleration, jerk or torque, the tool's speed or acceleration, or anything a user
supplies — and evaluates it as **ratios to its limit** (``≤ 1`` means satisfied) on
sampled motion, or on exact peaks of piecewise polynomials. From the ratios it names the
first violation (time, joint numbered from 1, value and limit in SI) and the smallest
uniform time scale ``k ≥ 1`` (travel time ``k·T``) that would satisfy it:

============================  =====================================================
quantity                      uniform scale for a peak ratio ``r``
============================  =====================================================
velocity (joint or TCP)       ``k = r``
acceleration                  ``k = √r``
jerk                          ``k = ∛r``
torque                        smallest ``k`` with ``|g + (τ − g)/k²| ≤ U`` ([Rocco, pp. 57–62])
position                      none (a stretch does not move the path): ``k = ∞``
============================  =====================================================

The design follows TOPP-RA's ``constraint`` package: small objects behind one
interface, so that one list of constraints serves checking, stretching and (in
``motionstack.dynamics``) time-optimal path parameterisation, where each joint
constraint takes the path form ``a(s)·s̈ + b(s)·ṡ² + c(s) ∈ C(s)``.

Examples
--------
>>> import numpy as np
>>> from motionstack import JointLimits, JointSamples
>>> from motionstack.limits import evaluate, joint_constraints
>>> lim = JointLimits(velocity=[1.0, 2.0], acceleration=[4.0, 4.0])
>>> t = np.array([0.0, 0.5])
>>> qd = np.array([[0.5, 1.0], [1.5, 1.0]])
>>> s = JointSamples(t, np.zeros((2, 2)), qd, np.zeros((2, 2)), np.zeros((2, 2)))
>>> report = evaluate(joint_constraints(lim), s)
>>> round(report.time_scale, 6)
1.5
>>> report.first_violation().describe()
'joint 1 velocity 1.5 exceeds its limit 1 at t = 0.5 s'
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Any, Literal, Protocol, get_args

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import FloatArray

__all__ = ["JOINT_QUANTITIES", "LIMIT_RTOL", "Constraint", "DynamicModel", "Evaluation", "JointQuantity", "PathForm", "path_field",
           "Violation"]

LIMIT_RTOL = 1e-9  # relative tolerance on every limit (floating-point slack only)

JointQuantity = Literal["position", "velocity", "acceleration", "jerk"]
JOINT_QUANTITIES: tuple[str, ...] = get_args(JointQuantity)


class DynamicModel(Protocol):
    """What a torque constraint needs of a robot (``motionstack.robot.Robot`` has it)."""

    def inverse_dynamics(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> FloatArray:
        """Joint torques τ (N, dof) for states (N, dof), N·m."""
        ...

    def gravity(self, q: ArrayLike) -> FloatArray:
        """Gravity torques g(q) (N, dof), N·m."""
        ...


@dataclass(frozen=True, slots=True)
class Violation:
    """A limit exceeded: which quantity, where, when and by how much.

    Attributes
    ----------
    quantity : str
        ``'velocity'``, ``'torque'``, ``'TCP speed'`` …
    joint : int or None
        Joint number counted **from 1**; ``None`` for a quantity of the tool.
    time : float or None
        The first time the limit is exceeded, s (``None`` when only the peak is known).
    value : float
        The largest value reached (SI units): absolute against a symmetric bound, signed
        for positions and against a signed bound (``side`` given).
    limit : float
        The limit it exceeds (SI units; signed with ``side``).
    unit : str
        SI unit of ``value`` and ``limit`` (empty when unknown).
    peak_time : float
        When ``value`` is reached, s.
    side : {'max', 'min'} or None
        Which signed bound was exceeded (asymmetric velocity/acceleration bounds);
        ``None`` for a symmetric bound.
    """

    quantity: str
    joint: int | None
    time: float | None
    value: float
    limit: float
    unit: str = ""
    peak_time: float | None = None
    side: str | None = None

    def describe(self) -> str:
        """One line: ``"joint 2 velocity 1.5 rad/s exceeds its limit 1 rad/s at t = 0.1 s"``."""
        who = f"joint {self.joint} {self.quantity}" if self.joint is not None else self.quantity
        u = f" {self.unit}" if self.unit else ""
        when = "" if self.time is None else f" at t = {self.time:.6g} s"
        if self.quantity == "position":
            side = "above its maximum" if self.value > self.limit else "below its minimum"
            return f"{who} {self.value:.6g}{u} is {side} {self.limit:.6g}{u}{when}"
        if self.side == "max":
            return f"{who} {self.value:.6g}{u} exceeds its maximum {self.limit:.6g}{u}{when}"
        if self.side == "min":
            return f"{who} {self.value:.6g}{u} is below its minimum {self.limit:.6g}{u}{when}"
        return f"{who} {self.value:.6g}{u} exceeds its limit {self.limit:.6g}{u}{when}"


@dataclass(frozen=True, slots=True, eq=False)
class PathForm:
    """A constraint along a geometric path ``q(s)``, in the TOPP-RA form.

    For ``kind == 'second-order'`` (velocity, acceleration, torque, TCP speed) the
    constraint reads, at every grid point ``s[n]`` and component ``m``::

        lower[n, m] ≤ a[n, m]·s̈ + b[n, m]·ṡ² + c[n, m] ≤ upper[n, m]

    which is linear in ``(u, x) = (s̈, ṡ²)``. For ``kind == 'third-order'`` (jerk)::

        lower ≤ a·s⃛ + b·ṡ·s̈ + c·ṡ³ ≤ upper

    with ``a = q'``, ``b = 3q''`` and ``c = q'''``, not linear in ``(u, x)``.

    Attributes
    ----------
    constraint : Constraint
        The constraint this is the path form of (its messages and ``evaluate``).
    kind : {'second-order', 'third-order'}
    a, b, c : ndarray, shape (N, m)
        Coefficients (SI units of the quantity per unit of ``s``).
    lower, upper : ndarray, shape (N, m)
        Bounds (``-inf``/``inf`` where absent).
    power : int
        The form bounds ``|quantity|**power``: 2 for speeds (``q'²·ṡ² ≤ v²``), else 1.
    """

    constraint: Constraint
    kind: str
    a: FloatArray
    b: FloatArray
    c: FloatArray
    lower: FloatArray
    upper: FloatArray
    power: int = 1


def path_field(geometry: Any, name: str, who: str) -> FloatArray:
    """``geometry.name`` (an array of the path geometry a path form needs), or a clear error."""
    value = getattr(geometry, name, None)
    if value is None:
        raise InvalidInput(f"the path form of {who} needs `{name}` of the path geometry")
    return np.asarray(value, dtype=float)


@dataclass(frozen=True, slots=True, eq=False)
class Evaluation:
    """One constraint evaluated on one set of samples.

    Attributes
    ----------
    constraint : Constraint
    t : ndarray, shape (N,)
        Sample times, s.
    values : ndarray, shape (N, m)
        The constrained quantity (signed, SI), one column per component (joint).
    ratio : ndarray, shape (N, m)
        Value over limit; ``≤ 1`` where the constraint holds.
    time_scale : float
        Smallest uniform stretch ``k ≥ 1`` that satisfies the constraint (``inf`` if none can).
    """

    constraint: Constraint
    t: FloatArray
    values: FloatArray
    ratio: FloatArray
    time_scale: float

    @property
    def peak_fraction(self) -> FloatArray:
        """Largest ratio to the limit per component, shape (m,) (zeros when there are no samples)."""
        return np.max(self.ratio, axis=0) if self.ratio.shape[0] else np.zeros(self.ratio.shape[1])

    @property
    def peak_value(self) -> FloatArray:
        """Largest absolute value per component, SI, shape (m,) (zeros when there are no samples)."""
        return np.max(np.abs(self.values), axis=0) if self.values.shape[0] else np.zeros(self.values.shape[1])

    @property
    def worst(self) -> float:
        """Largest ratio over samples and components."""
        return float(np.max(self.ratio)) if self.ratio.size else 0.0

    def violation(self, *, rtol: float = LIMIT_RTOL) -> Violation | None:
        """The first violation in time (component with the earliest exceedance), or ``None``."""
        over = self.ratio > 1.0 + rtol
        if not over.any():
            return None
        rows = np.where(over.any(axis=0), np.argmax(over, axis=0), self.ratio.shape[0])
        j = int(np.argmin(rows))
        n_first = int(rows[j])
        n_peak = int(np.argmax(self.ratio[:, j]))
        return self.constraint.describe_violation(j, float(self.t[n_first]), float(self.t[n_peak]),
                                                  float(self.values[n_peak, j]))


class Constraint(ABC):
    """A bound on one quantity of a motion, evaluated as ratios to its limit.

    Subclasses implement :meth:`evaluate` (on samples) and, for quantities that
    piecewise polynomials can bound exactly, :meth:`ratio_of_peaks`.
    """

    quantity: str
    unit: str = ""

    @abstractmethod
    def evaluate(self, samples: Any) -> Evaluation:
        """Ratios to the limit at every sample of ``samples`` (shapes (N, m))."""

    @abstractmethod
    def limit_of(self, component: int) -> float:
        """The limit of component ``component`` (0-based), SI."""

    def scale_for_ratio(self, ratio: float) -> float:
        """Uniform time scale ``k ≥ 1`` that brings a peak ratio ``ratio`` to 1."""
        return float("inf") if ratio > 1.0 else 1.0

    def describe_violation(self, component: int, time: float, peak_time: float, value: float) -> Violation:
        """The :class:`Violation` for component ``component`` (0-based)."""
        return Violation(self.quantity, self.joint_number(component), time, abs(value),
                         self.limit_of(component), self.unit, peak_time)

    def joint_number(self, component: int) -> int | None:
        """The joint (from 1) that component `component` (0-based) bounds; `None` for a tool quantity."""
        return component + 1
