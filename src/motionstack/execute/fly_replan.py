"""MOVEFLY between two joint motions: re-plan from the moving state, or superpose.

The timeline's over-fly (:func:`~.timeline.fly_overlap`) lets the next motion start
``overlap`` seconds before the first one ends and adds the two displacements. Between two
*joint* motions there is an alternative: at the moment the over-fly would start, take the
first motion's state there (q, q̇, q̈ — it is still moving) and plan the time-optimal,
jerk-limited motion from that state to the next target (the state-to-state planner of
:func:`~motionstack.joint.point_to_point` with ``v0``/``a0``, the planner of
:class:`~motionstack.joint.OnlineGenerator`). The first motion is cut there, the new one
starts there: position, velocity and acceleration pass continuously and the jerk stays
limited (a superposition limits neither the jerk nor, beyond its halvings, the time).

:func:`replan_fly` returns that alternative when it ends earlier than the superposition
and holds the limits at every controller sample (and the extra constraints, e.g. the
torques of a retiming run); otherwise ``None`` and the executor superposes. Which one was
chosen is the ``method`` of the run's ``fly`` event.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..errors import MotionError
from ..joint import point_to_point
from ..limits import Constraint, JointLimits, evaluate, find_violations
from ..trajectory import JointSamples, Trajectory
from ..validation import FloatArray, as_times
from .timeline import Segment

__all__ = ["FlyReplan", "TruncatedTrajectory", "replan_fly"]


_GAIN = 1e-6  # s: a re-plan must end at least this much earlier to be chosen
_QUANTITIES = ("position", "velocity", "acceleration", "jerk")


class TruncatedTrajectory:
    """The first ``duration`` seconds of a trajectory (times past it clamp to its state there).

    Parameters
    ----------
    base : Trajectory
        The whole motion.
    duration : float
        Where it is cut, s (0 ≤ duration ≤ ``base.duration``).
    """

    __slots__ = ("base", "_duration")

    def __init__(self, base: Trajectory, duration: float) -> None:
        self.base = base
        self._duration = float(min(max(duration, 0.0), base.duration))

    @property
    def duration(self) -> float:
        """Duration, s."""
        return self._duration

    @property
    def dof(self) -> int:
        """Number of joints."""
        return self.base.dof

    def sample(self, t: ArrayLike) -> JointSamples:
        """Samples of the base motion at ``t`` clamped to ``[0, duration]`` (s)."""
        times, _ = as_times("t", t)
        s = self.base.sample(np.clip(times, 0.0, self._duration))
        return JointSamples(times, s.q, s.qd, s.qdd, s.qddd)

    def __repr__(self) -> str:
        return f"TruncatedTrajectory({self.base!r}, duration={self._duration:.6g} s)"


@dataclass(frozen=True, slots=True, eq=False)
class FlyReplan:
    """A re-planned over-fly: the first motion cut at ``cut`` s (its own clock), the second
    planned from its state there; ``saved`` s earlier than the superposition."""

    cut: float
    first: TruncatedTrajectory
    q_cut: FloatArray
    second: Trajectory
    saved: float


def replan_fly(first: Segment, second: Segment, overlap: float, limits: JointLimits, *,
               extra: Sequence[Constraint] = (), micro_period: float) -> FlyReplan | None:
    """The second motion planned from the first one's state ``overlap`` s before its end, if better.

    Parameters
    ----------
    first, second : Segment
        Two consecutive joint motions, the first a MOVEFLY; ``second`` as planned on its
        own (from ``first.q1`` at rest to ``second.q1``).
    overlap : float
        The superposition's overlap (:func:`~.timeline.fly_overlap`), s: the re-plan starts
        where the over-fly would.
    limits : JointLimits
        The second motion's joint limits (with its speed/acceleration overrides).
    extra : sequence of Constraint
        Further constraints the re-planned motion must hold (the torques of a retiming run).
    micro_period : float
        The controller period, s: the limits are checked at these samples.

    Returns
    -------
    FlyReplan or None
        ``None`` when there is no over-fly (``overlap`` 0), when the state-to-state
        motion does not end earlier than the superposition, or when it would exceed a
        limit (e.g. a moving state above the second motion's lower speed override).
    """
    if overlap <= 0.0:
        return None
    cut = first.duration - overlap
    s = first.traj.sample(np.array([cut]))
    q, qd, qdd = s.q[0], s.qd[0], s.qdd[0]
    try:
        traj = point_to_point(q, second.q1, limits=limits, law="double_s", v0=qd, a0=qdd)
    except MotionError:  # no state-to-state motion within the limits: superpose
        return None
    saved = second.duration - traj.duration
    if saved < _GAIN:
        return None
    t = np.append(np.arange(0.0, traj.duration, micro_period), traj.duration)
    samples = traj.sample(t)
    if find_violations(samples, limits, quantities=_QUANTITIES):
        return None
    if extra and evaluate(tuple(extra), samples).violations():
        return None
    return FlyReplan(cut, TruncatedTrajectory(first.traj, cut), q, traj, saved)
