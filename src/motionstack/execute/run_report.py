"""The constraint report of a whole run, built chunk by chunk in bounded memory.

A streamed run evaluates its constraints one chunk at a time (:mod:`.run_stream`) and
cannot keep every chunk's evaluation. :class:`ReportReducer` keeps, for each constraint
and each joint, only the samples that decide what a :class:`~motionstack.limits.ConstraintReport`
reports: the sample of the largest ratio to the limit, the sample of the largest
absolute value, and the first sample over the limit. Merging a chunk keeps those of the
union, so the reduced report has exactly the peak fractions, peak values, binding limit,
first violation (time, joint, peak) and time scale (the largest of the chunks') of one
evaluation over the whole run — holding at most ``3 · dof`` samples per constraint.
"""

from __future__ import annotations

import numpy as np

from ..limits import LIMIT_RTOL, Constraint, ConstraintReport, Evaluation

__all__ = ["ReportReducer"]


def _deciding_rows(ratio: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Sorted indices of the rows that decide the peaks and the first violation, per column."""
    rows = [np.argmax(ratio, axis=0), np.argmax(np.abs(values), axis=0)]
    over = ratio > 1.0 + LIMIT_RTOL
    cols = over.any(axis=0)
    if cols.any():
        rows.append(np.argmax(over, axis=0)[cols])
    return np.unique(np.concatenate(rows))


class ReportReducer:
    """Accumulates the evaluations of consecutive chunks into one run-wide report.

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack import JointLimits, JointSamples
    >>> from motionstack.limits import evaluate, joint_constraints
    >>> cons = joint_constraints(JointLimits(velocity=[1.0], acceleration=[1.0]))
    >>> def chunk(t, qd):
    ...     z = np.zeros((len(t), 1))
    ...     return JointSamples(np.array(t), z, np.array(qd)[:, None], z, z)
    >>> whole = evaluate(cons, chunk([0.0, 1.0, 2.0, 3.0], [0.2, -0.9, 0.5, 0.1]))
    >>> reducer = ReportReducer()
    >>> reducer.add(evaluate(cons, chunk([0.0, 1.0], [0.2, -0.9])))
    >>> reducer.add(evaluate(cons, chunk([2.0, 3.0], [0.5, 0.1])))
    >>> reducer.report().peak_fractions()["velocity"].tolist() == whole.peak_fractions()["velocity"].tolist()
    True
    """

    def __init__(self) -> None:
        self._kept: dict[int, Evaluation] = {}
        self._constraints: list[Constraint] = []

    def add(self, report: ConstraintReport) -> None:
        """Merge the next chunk's report (its samples later than every earlier chunk's)."""
        for e in report.evaluations:
            self.add_evaluation(e)

    def add_evaluation(self, e: Evaluation) -> None:
        """Merge one constraint's evaluation on the next chunk."""
        key = id(e.constraint)
        if key not in self._kept:
            self._constraints.append(e.constraint)
        if e.ratio.shape[0] == 0:
            self._kept.setdefault(key, e)
            return
        old = self._kept.get(key)
        if old is None or old.ratio.shape[0] == 0:
            t, values, ratio, scale = e.t, e.values, e.ratio, e.time_scale
        else:
            t = np.concatenate([old.t, e.t])
            values = np.concatenate([old.values, e.values])
            ratio = np.concatenate([old.ratio, e.ratio])
            scale = max(old.time_scale, e.time_scale)
        keep = _deciding_rows(ratio, values)
        self._kept[key] = Evaluation(e.constraint, t[keep], values[keep], ratio[keep], scale)

    def report(self) -> ConstraintReport:
        """The run-wide report (in the order the constraints were first seen)."""
        return ConstraintReport(tuple(self._kept[id(c)] for c in self._constraints))
