"""The constraint report of a trajectory whose extrema are exact (polynomial pieces, scaled laws).

A timed result carries ``report``, a :class:`~motionstack.limits.ConstraintReport` of the
limits it was timed with. For a trajectory that knows its exact signed extrema per joint
(``extrema(order)``: :class:`~motionstack.timing.PiecewisePolynomial`, a point-to-point
motion, an interpolated trajectory) the report is evaluated on the states *at the instants
of those extrema*: its peaks are the exact ones — no sampling grid that could step over a
narrow peak — and every violation names the time it happens.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike

from ..limits import ConstraintReport, JointLimits, evaluate, joint_constraints
from ..trajectory import JointSamples
from .polynomial_extrema import Extrema

__all__ = ["ExactTrajectory", "exact_report"]

_QUANTITIES = ("position", "velocity", "acceleration", "jerk")
_ORDER = {"position": 0, "velocity": 1, "acceleration": 2, "jerk": 3}


class ExactTrajectory(Protocol):
    """A joint trajectory with exact signed extrema per joint."""

    @property
    def duration(self) -> float:
        """Total time, s."""
        ...

    def sample(self, t: ArrayLike) -> JointSamples:
        """States at times ``t`` (s, 1-D), arrays of shape (N, dof)."""
        ...

    def extrema(self, order: int) -> Extrema:
        """Exact minimum and maximum per joint of the ``order``-th derivative (0–3)."""
        ...


def exact_report(trajectory: ExactTrajectory, limits: JointLimits | None) -> ConstraintReport:
    """Every limit of ``limits`` evaluated on ``trajectory`` at the instants of its exact extrema.

    Parameters
    ----------
    trajectory : ExactTrajectory
        A joint trajectory with ``sample(t)`` and exact ``extrema(order)``.
    limits : JointLimits or None
        Position, velocity, acceleration and jerk limits for ``trajectory.dof`` joints;
        ``None`` gives an empty report (no constraint, ``binding`` ``None``).

    Returns
    -------
    ConstraintReport
        One evaluation per given limit, on one row per extremum (the lowest and highest
        value of each limited quantity of each joint, at its time, s): ``peak_values()``
        are the exact peaks (SI), ``peak_fractions()`` their fractions of the limits.

    Notes
    -----
    Each row is the sampled state at an extremum's time with that extremum's own value
    written into its joint and quantity, so a one-sided value at a step (an acceleration
    that jumps at a breakpoint) is kept exactly.

    Examples
    --------
    >>> from motionstack.limits import JointLimits
    >>> from motionstack.timing import PiecewisePolynomial
    >>> pp = PiecewisePolynomial([0.0, 2.0], [[[0.0, 0.0, 0.75, -0.25]]])   # q = 0.75 t² − 0.25 t³
    >>> r = exact_report(pp, JointLimits(velocity=1.5, acceleration=2.0))
    >>> float(r.peak_values()["velocity"][0]), r.binding.quantity, round(r.binding.fraction, 3)
    (0.75, 'acceleration', 0.75)
    """
    if limits is None:
        return ConstraintReport(())
    constraints = joint_constraints(limits, quantities=_QUANTITIES)
    orders = sorted({_ORDER[c.quantity] for c in constraints})
    if not orders:
        return ConstraintReport(())
    found = [(k, trajectory.extrema(k)) for k in orders]
    dof = found[0][1].low.shape[0]
    # one row per (order, side, joint); the rows sorted by time (a violation's "first" is in time)
    times = np.concatenate([np.concatenate([e.t_low, e.t_high]) for _, e in found])
    values = np.concatenate([np.concatenate([e.low, e.high]) for _, e in found])
    sort = np.argsort(times, kind="stable")
    row = np.empty_like(sort)
    row[sort] = np.arange(sort.shape[0])
    s = trajectory.sample(np.clip(times[sort], 0.0, trajectory.duration))
    channels = [s.q.copy(), s.qd.copy(), s.qdd.copy(), s.qddd.copy()]
    joint = np.tile(np.arange(dof), 2)
    for i, (k, _) in enumerate(found):
        items = slice(2 * dof * i, 2 * dof * (i + 1))
        channels[k][row[items], joint] = values[items]
    return evaluate(constraints, JointSamples(s.t, *channels))
