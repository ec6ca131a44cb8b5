"""Evaluating a list of constraints on one set of samples: the report, and the verifier that raises.

Part of the constraint layer (:mod:`motionstack.limits`).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import LimitViolation
from ..validation import FloatArray
from .binding import Binding
from .constraint import LIMIT_RTOL, Constraint, Evaluation, Violation

__all__ = ["ConstraintReport", "evaluate", "verify"]


@dataclass(frozen=True, slots=True, eq=False)
class ConstraintReport:
    """Every constraint of a list evaluated on the same samples."""

    evaluations: tuple[Evaluation, ...]

    @property
    def time_scale(self) -> float:
        """Smallest uniform stretch ``k ≥ 1`` that satisfies every constraint (``inf`` if none)."""
        return max((e.time_scale for e in self.evaluations), default=1.0)

    @property
    def worst(self) -> float:
        """Largest ratio to a limit over every constraint (``≤ 1`` when all hold)."""
        return max((e.worst for e in self.evaluations), default=0.0)

    def peak_fractions(self) -> dict[str, FloatArray]:
        """Largest ratio to the limit per component (joint), keyed by quantity, shape (m,) each."""
        return {e.constraint.quantity: e.peak_fraction for e in self.evaluations}

    def peak_values(self) -> dict[str, FloatArray]:
        """Largest absolute value per component (joint), SI, keyed by quantity, shape (m,) each."""
        return {e.constraint.quantity: e.peak_value for e in self.evaluations}

    @property
    def binding(self) -> Binding | None:
        """The constraint component closest to (or furthest past) its limit; ``None`` with no constraints.

        Its joint is numbered from 1 (``None`` for a quantity that is not a joint's).
        """
        best: tuple[float, Evaluation, int] | None = None
        for e in self.evaluations:
            if e.ratio.size == 0:
                continue
            peak = e.peak_fraction
            j = int(np.argmax(peak))
            if best is None or peak[j] > best[0]:
                best = (float(peak[j]), e, j)
        if best is None:
            return None
        fraction, e, j = best
        return Binding(e.constraint.quantity, e.constraint.joint_number(j), fraction)

    def violations(self, *, rtol: float = LIMIT_RTOL) -> list[Violation]:
        """One :class:`Violation` per violated constraint, in the order of the constraints."""
        found = (e.violation(rtol=rtol) for e in self.evaluations)
        return [v for v in found if v is not None]

    def first_violation(self, *, rtol: float = LIMIT_RTOL) -> Violation | None:
        """The violation that happens first in time (``None`` when every constraint holds)."""
        found = self.violations(rtol=rtol)
        return min(found, key=lambda v: v.time) if found else None

    def __repr__(self) -> str:
        parts = ", ".join(f"{e.constraint.quantity}={e.worst:.4g}" for e in self.evaluations)
        return f"ConstraintReport(worst ratios: {parts or 'none'}; time_scale={self.time_scale:.6g})"


def evaluate(constraints: Iterable[Constraint], samples: Any) -> ConstraintReport:
    """Evaluate every constraint on ``samples`` (joint ``JointSamples`` or ``PoseSamples``)."""
    return ConstraintReport(tuple(c.evaluate(samples) for c in constraints))


def verify(
    constraints: Iterable[Constraint],
    samples: Any,
    *,
    what: str = "trajectory",
    hint: str | None = None,
    rtol: float = LIMIT_RTOL,
) -> ConstraintReport:
    """Evaluate and raise :class:`LimitViolation` naming every violated constraint.

    Returns the report when everything holds, so callers can read peaks and scales.
    """
    report = evaluate(constraints, samples)
    found = report.violations(rtol=rtol)
    if found:
        found.sort(key=lambda v: v.time)
        tail = f" — hint: {hint}" if hint else ""
        raise LimitViolation(f"{what}: " + "; ".join(v.describe() for v in found) + tail)
    return report
