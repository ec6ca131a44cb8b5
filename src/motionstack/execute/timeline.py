"""The program's motion timeline: segments placed in time, over-flown by superposition.

Each motion is planned on its own as a rest-to-rest joint trajectory (Cartesian ones
through :func:`~motionstack.execute.follow`). A ``MOVEFLY`` segment overlaps the next one:
the next starts before this one ends and the joint *displacements* add up during the
overlap (velocity superposition — the overlapping-profiles principle of [Rocco, p. 80] applied
to whole motions), so the robot passes near the fly point without stopping. The overlap is
the shorter of the first motion's deceleration and the second's acceleration, halved until
the joint limits hold on the overlap.

Sampling the timeline is vectorised: each segment adds its displacement on its own time
window and a cumulative sum carries the completed displacements forward (no Python loop
per sample).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from ..cartesian import PoseTrajectory
from ..errors import InvalidInput
from ..limits import Constraint, JointLimits, evaluate, find_violations
from ..program import SourceRef
from ..trajectory import JointSamples, Trajectory
from ..validation import FloatArray, as_times

if TYPE_CHECKING:
    from .torque_retiming import TorqueRetiming

__all__ = ["Segment", "Timeline", "TimelineSampler", "TimelineSamples", "sample_timeline", "fly_overlap", "ramp_times"]

_RAMP_LEVEL = 0.98  # a ramp ends where the normalised speed first reaches 98 % of its peak
_KINEMATIC = ("position", "velocity", "acceleration")  # the jerk of a superposed blend is not limited
_OVERLAP_HALVINGS = 6


@dataclass(slots=True, eq=False)
class Segment:
    """One planned motion on the program clock.

    ``traj`` is a joint Trajectory on its own time ``[0, duration]`` from ``q0`` to
    ``q1`` (rad, m); ``t0`` is when it starts on the program clock (s); ``source`` the program
    line; ``kind`` 'joint', 'linear' or 'circular'; ``pose`` the pose trajectory a
    Cartesian segment follows (kept for a Cartesian over-fly); ``retimed`` how the
    motion was slowed down for the torque limits (``None``: as planned).
    """

    t0: float
    traj: Trajectory
    q0: FloatArray
    q1: FloatArray
    source: SourceRef | None
    kind: str
    fly: bool = False
    label: str = ""
    pose: PoseTrajectory | None = None
    retimed: TorqueRetiming | None = None

    @property
    def duration(self) -> float:
        """Duration of the motion, s."""
        return float(self.traj.duration)

    @property
    def t1(self) -> float:
        """When the motion ends on the program clock, s."""
        return self.t0 + self.duration

    def __repr__(self) -> str:
        line = "" if self.source is None else f", line {self.source.line}"
        return (f"Segment({self.kind} {self.label!r}{line}, "
                f"t = {self.t0:.6g}–{self.t1:.6g} s{', fly' if self.fly else ''})")


@dataclass(frozen=True, slots=True, eq=False, repr=False)
class TimelineSamples:
    """The whole program sampled: joint states and which segment each sample belongs to.

    Attributes
    ----------
    samples : JointSamples
        Joint states at the requested times.
    active : ndarray of int, shape (N,)
        Index of the segment active at each sample (the later one during an over-fly),
        ``-1`` while the robot holds still.
    """

    samples: JointSamples
    active: np.ndarray

    def __repr__(self) -> str:
        moving = int(np.count_nonzero(self.active >= 0))
        return f"TimelineSamples({len(self.samples)} samples, {moving} in motion)"


def ramp_times(t: FloatArray, speed: FloatArray) -> tuple[float, float]:
    """Acceleration time at the start and deceleration time at the end of a motion, s,
    from its (normalised) speed sampled at times ``t``: where the speed first and last
    stands within 2 % of its peak."""
    peak = float(np.max(speed)) if speed.size else 0.0
    if peak <= 0:
        return 0.0, 0.0
    above = np.flatnonzero(speed >= _RAMP_LEVEL * peak)
    return float(t[above[0]] - t[0]), float(t[-1] - t[above[-1]])


def _ramps(traj: Trajectory, vlim: FloatArray) -> tuple[float, float]:
    if traj.duration <= 0:
        return 0.0, 0.0
    t = np.linspace(0.0, traj.duration, 201)
    return ramp_times(t, np.max(np.abs(traj.sample(t).qd) / vlim, axis=1))


def fly_overlap(a: Segment, b: Segment, limits: JointLimits, *, extra: Sequence[Constraint] = ()) -> float:
    """How long segment ``b`` may overlap the end of ``a`` while the joint limits (and the
    ``extra`` constraints, e.g. the torque limits of a retiming run) hold, s."""
    vlim = limits.velocity if limits.velocity is not None else np.ones_like(a.q0)
    _, out_a = _ramps(a.traj, vlim)
    in_b, _ = _ramps(b.traj, vlim)
    overlap = min(out_a, in_b, 0.5 * a.duration, 0.5 * b.duration)
    for _ in range(_OVERLAP_HALVINGS):
        if overlap <= 1e-4:
            return 0.0
        t = np.linspace(0.0, overlap, 101)
        sa = a.traj.sample(a.duration - overlap + t)
        sb = b.traj.sample(t)
        both = JointSamples(t, sa.q + sb.q - b.q0, sa.qd + sb.qd, sa.qdd + sb.qdd, sa.qddd + sb.qddd)
        if not find_violations(both, limits, quantities=_KINEMATIC) and not (
                extra and evaluate(tuple(extra), both).violations()):
            return overlap
        overlap *= 0.5
    return 0.0


class TimelineSampler:
    """Samples the timeline in consecutive chunks, carrying the completed displacements.

    A long run is sampled a chunk at a time (bounded memory): each call of
    :meth:`sample` takes the next sorted block of times, all later than the previous
    block's, and gives exactly the values one call on all the times together would give
    (the completed displacements are carried in the same order of additions). Segments
    may be appended to ``segments`` between calls, as long as they start after the
    times already sampled.

    Parameters
    ----------
    q_init : ndarray, shape (dof,)
        The configuration before the first segment.
    segments : list of Segment
        The planned motions on the program clock (the list may grow between calls).

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.joint import point_to_point
    >>> traj = point_to_point([0.0], [1.0], limits=None, law="quintic", duration=1.0)
    >>> seg = Segment(0.0, traj, np.zeros(1), np.ones(1), SourceRef(1), "joint")
    >>> whole = sample_timeline(np.zeros(1), [seg], np.linspace(0, 2, 9)).samples.q
    >>> sampler = TimelineSampler(np.zeros(1), [seg])
    >>> parts = [sampler.sample(t).samples.q for t in np.split(np.linspace(0, 2, 9), [3, 4])]
    >>> bool(np.array_equal(np.concatenate(parts), whole))
    True
    """

    def __init__(self, q_init: FloatArray, segments: list[Segment]) -> None:
        self.q_init = np.asarray(q_init, dtype=float)
        self.segments = segments
        self._carry = np.zeros(self.q_init.shape[0])  # sum of the displacements carried so far
        self._open = 0  # segments before this index are carried and over
        self._carried: set[int] = set()  # carried segments at or after ``_open``
        self._t_last = -np.inf

    def sample(self, t: FloatArray) -> TimelineSamples:
        """Joint samples at the sorted times ``t`` (s), all later than the previous call's."""
        n, dof = t.shape[0], self.q_init.shape[0]
        if n and not t[0] > self._t_last:
            raise InvalidInput(f"`t` must start after the previous block (t = {self._t_last:.6g} s), got {t[0]:.6g} s")
        q = np.zeros((n, dof))
        qd = np.zeros((n, dof))
        qdd = np.zeros((n, dof))
        qddd = np.zeros((n, dof))
        carried = np.zeros((n + 1, dof))  # [0]: carried before this block; [1 + i]: ending at sample i
        carried[0] = self._carry
        active = np.full(n, -1, dtype=np.intp)
        for k in range(self._open, len(self.segments)):  # a loop over segments, each vectorised over samples
            if k in self._carried:
                continue
            seg = self.segments[k]
            i0 = int(np.searchsorted(t, seg.t0, side="left"))
            i1 = int(np.searchsorted(t, seg.t1, side="left"))
            if i1 > i0:
                s = seg.traj.sample(t[i0:i1] - seg.t0)
                q[i0:i1] += s.q - seg.q0
                qd[i0:i1] += s.qd
                qdd[i0:i1] += s.qdd
                qddd[i0:i1] += s.qddd
                active[i0:i1] = k
            if i1 < n:  # it ends within this block: its displacement is carried from sample i1 on
                carried[1 + i1] += seg.q1 - seg.q0
                self._carried.add(k)
        while self._open in self._carried:
            self._carried.discard(self._open)
            self._open += 1
        total = np.cumsum(carried, axis=0)
        q += self.q_init + total[1:]
        if n:
            self._carry = total[-1]
            self._t_last = float(t[-1])
        return TimelineSamples(JointSamples(t, q, qd, qdd, qddd), active)


def sample_timeline(q_init: FloatArray, segments: list[Segment], t: FloatArray) -> TimelineSamples:
    """Joint samples of the whole program at times ``t``.

    Parameters
    ----------
    q_init : ndarray, shape (dof,)
        The configuration before the first segment.
    segments : list of Segment
        The planned motions, placed on the program clock.
    t : ndarray, shape (N,)
        Sorted sample times, s.

    Returns
    -------
    TimelineSamples
        The superposed joint states and the active segment per sample.
    """
    return TimelineSampler(q_init, segments).sample(np.asarray(t, dtype=float))


class Timeline:
    """A run's whole motion as a trajectory: its segments on the program clock, superposed.

    ``sample(t)`` gives exactly the states the run was sampled, verified and simulated
    at (:func:`sample_timeline`) at any times, not only on the controller grid: it is
    vectorised (one pass per segment), takes the times in any order, and clamps times
    outside ``[0, duration]`` to the start and end states.

    Parameters
    ----------
    q_init : ndarray, shape (dof,)
        The configuration before the first segment (rad, m).
    segments : sequence of Segment
        The planned motions, placed on the program clock.
    duration : float
        The run's end, s.

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.joint import point_to_point
    >>> traj = point_to_point([0.0], [1.0], limits=None, law="quintic", duration=1.0)
    >>> seg = Segment(0.5, traj, np.zeros(1), np.ones(1), SourceRef(1), "joint")
    >>> run = Timeline(np.zeros(1), [seg], 2.0)
    >>> run.sample([3.0, 1.0, -1.0]).q[:, 0].tolist()
    [1.0, 0.5, 0.0]
    """

    __slots__ = ("_duration", "q_init", "segments")

    def __init__(self, q_init: FloatArray, segments: Sequence[Segment], duration: float) -> None:
        self.q_init = np.asarray(q_init, dtype=float)
        self.segments = tuple(segments)
        self._duration = float(duration)

    @property
    def duration(self) -> float:
        """The run's end, s."""
        return self._duration

    @property
    def dof(self) -> int:
        """Number of joints."""
        return int(self.q_init.shape[0])

    def sample(self, t: ArrayLike) -> JointSamples:
        """Joint states at times ``t`` (s, scalar or 1-D, any order), arrays of shape (N, dof)."""
        times, _ = as_times("t", t)
        clamped = np.clip(times, 0.0, self._duration)
        order = np.argsort(clamped, kind="stable")
        s = TimelineSampler(self.q_init, list(self.segments)).sample(clamped[order]).samples
        back = np.empty_like(order)
        back[order] = np.arange(order.shape[0])
        return JointSamples(times, s.q[back], s.qd[back], s.qdd[back], s.qddd[back])

    def __repr__(self) -> str:
        return f"Timeline({len(self.segments)} segment(s), dof={self.dof}, duration={self._duration:.6g} s)"
