"""Verification of sampled motion against :class:`JointLimits` — the common case of the
constraint layer (:mod:`motionstack.limits`).

Every planner in motionstack verifies what it returns; a violation raises
:class:`~motionstack.LimitViolation` naming the joint (from 1), the time and the value, so
no trajectory that breaks its limits ever leaves the library.
"""

from __future__ import annotations

from collections.abc import Iterable

from ..trajectory import JointSamples
from .constraint import JOINT_QUANTITIES, LIMIT_RTOL, Violation
from .constraint_report import evaluate, verify
from .joint_constraint import joint_constraints
from .joint_limits import JointLimits

__all__ = ["check_samples", "find_violations"]


def find_violations(samples: JointSamples, limits: JointLimits, *, rtol: float = LIMIT_RTOL,
                    quantities: Iterable[str] = JOINT_QUANTITIES) -> list[Violation]:
    """Every limit of ``limits`` (among ``quantities``) that ``samples`` exceed, one per quantity.

    Parameters
    ----------
    samples : JointSamples
        Joint samples, arrays of shape (N, dof).
    limits : JointLimits
    rtol : float
        Relative slack on each limit (a fraction of the range for positions).
    quantities : iterable of {'position', 'velocity', 'acceleration', 'jerk'}

    Returns
    -------
    list of Violation
        Joint numbers count from 1; ``time`` is when the limit is first exceeded.
    """
    report = evaluate(joint_constraints(limits, quantities=quantities), samples)
    return report.violations(rtol=rtol)


def check_samples(samples: JointSamples, limits: JointLimits, *, rtol: float = LIMIT_RTOL,
                  what: str = "trajectory", quantities: Iterable[str] = JOINT_QUANTITIES) -> None:
    """Raise :class:`~motionstack.LimitViolation` if any sample exceeds ``limits``.

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack import JointLimits, JointSamples
    >>> z = np.zeros((1, 1))
    >>> check_samples(JointSamples(np.zeros(1), z, z + 0.5, z, z), JointLimits(velocity=[1.0]))
    """
    verify(joint_constraints(limits, quantities=quantities), samples, what=what, rtol=rtol)
