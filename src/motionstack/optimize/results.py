"""The result of a pose-trajectory optimisation: objective, every constraint's worst value, coefficients."""

from __future__ import annotations

import enum
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from ..errors import PlanningFailed
from ..trajectory import Trajectory, TrajectoryResult

__all__ = ["ConstraintValue", "OptimizationResult", "OptimizationStatus", "CONSTRAINT_TOL"]

#: A constraint counts as met when its normalised violation is at most this.
CONSTRAINT_TOL = 1e-6


class OptimizationStatus(enum.Enum):
    """Outcome of an optimisation (no truthiness: compare explicitly)."""

    OPTIMAL = "optimal"
    """Every constraint met; the solver reported convergence for the best start."""
    FEASIBLE = "feasible"
    """Every constraint met, but the solver stopped without converging (iteration limit)."""
    INFEASIBLE = "infeasible"
    """No start met every constraint; the least-violating result is reported."""

    def __bool__(self) -> bool:
        raise TypeError("compare OptimizationStatus explicitly (status is OptimizationStatus.OPTIMAL)")


@dataclass(frozen=True, slots=True)
class ConstraintValue:
    """One constraint's worst value over the trajectory.

    ``kind`` 'max': ``worst ≤ limit`` is required (a ratio to a limit, a residual);
    'min': ``worst ≥ limit`` (a margin, a condition index). ``violation`` is how far past
    the limit the worst value lies (0 when met), in the constraint's own units.
    """

    name: str
    worst: float
    limit: float
    kind: str
    detail: str = ""

    @property
    def violation(self) -> float:
        """How far past the limit, ≥ 0."""
        excess = self.worst - self.limit if self.kind == "max" else self.limit - self.worst
        return max(0.0, float(excess))

    @property
    def satisfied(self) -> bool:
        """Met within :data:`CONSTRAINT_TOL` (relative to the limit's size, at least 1)."""
        return self.violation <= CONSTRAINT_TOL * max(1.0, abs(self.limit))

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return {"worst": self.worst, "limit": self.limit, "kind": self.kind, "satisfied": self.satisfied,
                "violation": self.violation, **({"detail": self.detail} if self.detail else {})}


def _finite(x: float) -> float:
    if not math.isfinite(x):
        raise ValueError(f"a non-finite value {x!r} reached an optimisation result")
    return float(x)


@dataclass(frozen=True, slots=True, eq=False, repr=False)
class OptimizationResult(TrajectoryResult):
    """Optimised pose trajectory: the result *is* the trajectory it optimised (``duration``, ``dof``, ``sample``).

    Attributes
    ----------
    objective : float
        Objective of the best solution (adaptive quadrature), ``objective_error`` its bound.
    baseline : float or None
        The same objective on the reference trajectory (straight line / SLERP through the knots).
    constraints : tuple of ConstraintValue
        Every constraint's worst value along the trajectory (knots included).
    trajectory : Trajectory
        The optimised pose trajectory (a :class:`~motionstack.cartesian.RuledPoseTrajectory`:
        ``sample(t)`` gives pose samples); what :meth:`unwrap` returns.
    coefficients : Mapping of str to tuple of float
        Read-only; per coordinate (``x, y, z`` of P; ``x2, y2, z2`` of Q when the orientation is
        free), ascending powers of the normalised time u = t / T (polynomials) or B-spline
        control points (``curve == 'spline'``).
    curve, method : str
        Curve family and solver (``slsqp`` or ``de``).
    iterations, evaluations, starts : int
        Solver iterations and objective evaluations summed over starts; number of starts.
    solve_time : float
        Wall time, s.
    status : OptimizationStatus
    extra : Mapping
        Read-only problem-specific data (surface, samples) for plots and callers.
    """

    objective: float
    objective_error: float
    baseline: float | None
    constraints: tuple[ConstraintValue, ...]
    trajectory: Trajectory
    coefficients: Mapping[str, tuple[float, ...]]
    curve: str
    method: str
    iterations: int
    evaluations: int
    starts: int
    solve_time: float
    status: OptimizationStatus
    message: str = ""
    extra: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "constraints", tuple(self.constraints))
        object.__setattr__(self, "coefficients", MappingProxyType(
            {name: tuple(float(v) for v in values) for name, values in self.coefficients.items()}))
        object.__setattr__(self, "extra", MappingProxyType(dict(self.extra)))
        for name in ("objective", "objective_error", "solve_time"):
            _finite(getattr(self, name))
        if self.baseline is not None:
            _finite(self.baseline)
        for c in self.constraints:
            _finite(c.worst)
        for values in self.coefficients.values():
            for v in values:
                _finite(v)

    @property
    def constraint_violation(self) -> float:
        """Largest violation over every constraint (0 when all are met)."""
        return max((c.violation for c in self.constraints), default=0.0)

    @property
    def feasible(self) -> bool:
        """Every constraint met."""
        return all(c.satisfied for c in self.constraints)

    def constraint(self, name: str) -> ConstraintValue:
        """The constraint called ``name`` (KeyError lists the names)."""
        for c in self.constraints:
            if c.name == name:
                return c
        raise KeyError(f"no constraint {name!r}; have {[c.name for c in self.constraints]}")

    def unwrap(self) -> Trajectory:
        """The optimised trajectory (the payload), or :class:`~motionstack.PlanningFailed` carrying this result.

        Raises
        ------
        PlanningFailed
            The status is INFEASIBLE; the message names the worst violated constraint and
            ``error.result`` is this result.
        """
        if self.status is OptimizationStatus.INFEASIBLE:
            worst = max(self.constraints, key=lambda c: c.violation)
            raise PlanningFailed(f"no feasible trajectory: constraint `{worst.name}` worst {worst.worst:.6g} "
                                 f"vs limit {worst.limit:.6g} ({worst.kind}) — hint: more starts, a higher order "
                                 "or other knots", result=self)
        return self.trajectory

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready: objective, constraint_violation, coefficients, method, iterations, solve_time, …"""
        return {
            "objective": self.objective,
            "objective_error": self.objective_error,
            "baseline": self.baseline,
            "constraint_violation": self.constraint_violation,
            "constraints": {c.name: c.as_dict() for c in self.constraints},
            "coefficients": {name: list(values) for name, values in self.coefficients.items()},
            "curve": self.curve,
            "method": self.method,
            "iterations": self.iterations,
            "evaluations": self.evaluations,
            "starts": self.starts,
            "solve_time": self.solve_time,
            "status": self.status.value,
            **({"message": self.message} if self.message else {}),
        }

    def __repr__(self) -> str:
        base = "" if self.baseline is None else f", baseline={self.baseline:.6g}"
        return (f"OptimizationResult({self.status.value}, objective={self.objective:.6g}{base}, "
                f"violation={self.constraint_violation:.3g}, {self.method}, {self.iterations} it, "
                f"{self.solve_time:.3g} s)")
