"""A run sampled, verified and tracked chunk by chunk: bounded memory, exact summaries.

The executor plans motions one instruction at a time; whenever enough of the timeline
is final (no later motion can change it), :class:`RunStream` samples that stretch on the
controller grid ``t_i = i·micro_period`` in chunks of at most ``chunk_samples`` samples, checks
each chunk against the joint and torque limits, runs the axis-controller simulation on it
(its state carried from chunk to chunk), and hands it to the sink — or keeps it, for a
run without a sink. The summary figures (the constraint report, reduced chunk by chunk by
:class:`~motionstack.execute.run_report.ReportReducer`, and the tracking error) equal those
of one pass over the whole run; the
samples themselves are the same numbers (see :class:`~motionstack.execute.TimelineSampler`
and :class:`~motionstack.execute.AxisSimulator`).

The sample budget (:mod:`motionstack.budget`): the samples *held in memory* are bounded
by ``settings.max_samples`` — for a run without a sink that is the whole run; with a sink
it is one chunk. ``settings.max_total_samples`` (when set) caps the total either way.
"""

from __future__ import annotations

import math
from functools import partial
from typing import Any

import numpy as np

from ..budget import check_sample_budget
from ..limits import ConstraintReport
from ..program import SourceRef
from ..robot import Robot
from ..trajectory import JointSamples
from ..validation import FloatArray
from .controller import AxisSimulator, ControllerDiverged, ControllerResult
from .results import RunChunk, Sink
from .run_report import ReportReducer
from .settings import ExecutionSettings
from .timeline import Segment, TimelineSampler
from .torque_retiming import effective_dynamics
from .verification import (
    CHECK_TORQUE_HINT,
    RETIME_TORQUE_HINT,
    check_samples,
    locate,
    run_constraints,
)

__all__ = ["STREAM_HINT", "RunStream", "total_sample_limit"]

#: How to proceed when a run without a sink would not fit the budget.
STREAM_HINT = ("run fewer cycles, or stream the samples to a file (`motionstack run --out FILE`; "
               "Python: `run_program(..., sink=...)` without `max_total_samples`)")


def total_sample_limit(settings: ExecutionSettings, streamed: bool) -> int | None:
    """The cap on a run's total samples: the memory budget without a sink, the explicit total cap with one."""
    cap = settings.max_total_samples
    if streamed:
        return cap
    return settings.max_samples if cap is None else min(cap, settings.max_samples)


class RunStream:
    """Samples, verifies, simulates and delivers the final part of a run's timeline.

    Parameters
    ----------
    robot : Robot
    settings : ExecutionSettings
    limits : JointLimits
        The robot's limits (before overrides), verified at every sample.
    q_init : ndarray
        The configuration before the first motion.
    segments : list of Segment
        The executor's (growing) list of planned motions.
    sink : callable or None
        Receives each :class:`RunChunk`; ``None`` keeps the chunks for the result.
    collision : CollisionWatch, optional
        Checks every sample against a scene's obstacles (after the limits).
    """

    def __init__(self, robot: Robot, settings: ExecutionSettings, limits: Any, q_init: FloatArray,
                 segments: list[Segment], sink: Sink | None, collision: Any | None = None) -> None:
        self.robot = robot
        self.collision = collision
        self.settings = settings
        self.segments = segments
        self.sink = sink
        self.dof = int(q_init.shape[0])
        self.sampler = TimelineSampler(q_init, segments)
        self.dynamics = effective_dynamics(robot, settings.dynamics)
        self.constraints = run_constraints(robot, limits)
        self.torque_hint = RETIME_TORQUE_HINT if self.dynamics == "retime" else CHECK_TORQUE_HINT
        # 'off': torques are evaluated (for the outputs and the report), not checked
        self.unchecked = ("torque",) if self.dynamics == "off" else ()
        self.simulator = (AxisSimulator(robot, settings.gains, period=settings.micro_period)
                          if robot.has_dynamics and settings.simulate else None)
        self.limit = total_sample_limit(settings, sink is not None)
        self.next_index = 0  # the first grid index not yet sampled
        self.count = 0
        self.end_time = 0.0
        self.reducer = ReportReducer()
        self.max_error: FloatArray | None = None
        self.kept: list[RunChunk] = []

    def flush(self, until: float, fallback: SourceRef | None) -> None:
        """Sample every grid time before ``until`` (s): the timeline is final there."""
        self._emit(int(math.floor(until / self.settings.micro_period + 1e-9)), None, fallback, finishing=False)

    def finish(self, end: float, fallback: SourceRef | None) -> None:
        """Sample the rest of the run, up to and including its ``end`` (s)."""
        n = int(math.floor(end / self.settings.micro_period + 1e-9))
        self._emit(n + 1, end if end - n * self.settings.micro_period > 1e-9 else None, fallback, finishing=True)

    def _emit(self, stop: int, extra_end: float | None, fallback: SourceRef | None, *, finishing: bool) -> None:
        if stop <= self.next_index and extra_end is None:
            return
        if self.limit is not None:
            total = self.count + max(stop - self.next_index, 0) + (extra_end is not None)
            check_sample_budget(total, dof=self.dof, max_samples=self.limit,
                                what=f"the run ({'' if finishing else 'at least '}{total * self.settings.micro_period:.4g} s)",
                                hint=STREAM_HINT)
        micro, step = self.settings.micro_period, self.settings.chunk_samples
        while True:
            a = self.next_index
            b = max(a, min(stop, a + step))
            t = np.arange(a, b) * micro
            last = b >= stop
            if last and extra_end is not None:
                t = np.append(t, extra_end)
            if t.size:
                self._chunk(t, fallback, whole=a == 0 and last and finishing)
            self.next_index = b
            if last:
                return

    def _chunk(self, t: FloatArray, fallback: SourceRef | None, *, whole: bool) -> None:
        timeline = self.sampler.sample(t)
        samples = timeline.samples
        report = check_samples(self.constraints, timeline, self.segments, fallback=fallback,
                               torque_hint=self.torque_hint, unchecked=self.unchecked)
        if self.collision is not None:
            self.collision.check(timeline, self.segments, fallback)
        # the position ratio is a distance to the range, not a fraction of a limit: checked, not reported
        self.reducer.add(ConstraintReport(tuple(e for e in report.evaluations if e.constraint.quantity != "position")))
        torque = next((e.values for e in report.evaluations if e.constraint.quantity == "torque"), None)
        if torque is None and self.robot.has_dynamics:
            torque = self.robot.inverse_dynamics(samples.q, samples.qd, samples.qdd)
        controller = None
        if self.simulator is not None:
            if whole and len(samples) < 2:  # a run of one sample: nothing to track
                z = np.zeros_like(samples.q)
                controller = ControllerResult(samples.q.copy(), z, z.copy())
            else:
                try:
                    controller = self.simulator.track(samples)
                except ControllerDiverged as exc:
                    k = min(int(np.searchsorted(samples.t, exc.time)), len(samples) - 1)
                    raise locate(str(exc), exc.time, int(timeline.active[k]), self.segments, fallback,
                                 category=partial(ControllerDiverged, time=exc.time, joint=exc.joint)) from None
            err = controller.max_error
            self.max_error = err if self.max_error is None else np.maximum(self.max_error, err)
        self.count += len(samples)
        self.end_time = float(samples.t[-1])
        chunk = RunChunk(samples, torque, controller)
        if self.sink is None:
            self.kept.append(chunk)
        else:
            self.sink(chunk)

    # -- the result ------------------------------------------------------------------
    def report(self) -> ConstraintReport:
        """The joint (and torque) limits over every sample delivered so far."""
        return self.reducer.report()

    def tracking_error(self) -> dict[str, Any]:
        """``per_joint`` max |q_d − q| (joint 1 first) and ``max`` (empty and None without a simulation)."""
        per_joint = tuple(self.max_error.tolist()) if self.max_error is not None else ()
        return {"per_joint": per_joint, "max": max(per_joint) if per_joint else None}

    def held(self) -> tuple[JointSamples | None, FloatArray | None, ControllerResult | None]:
        """The kept samples, torques and controller result (all None for a streamed run)."""
        if self.sink is not None or not self.kept:
            return None, None, None
        chunks, self.kept = self.kept, []
        if len(chunks) == 1:
            c = chunks[0]
            return c.samples, c.torque, c.controller
        s = [c.samples for c in chunks]
        samples = JointSamples(*(np.concatenate([getattr(x, f) for x in s]) for f in ("t", "q", "qd", "qdd", "qddd")))
        torque = None if chunks[0].torque is None else np.concatenate([c.torque for c in chunks])
        controller = None
        if chunks[0].controller is not None:
            controller = ControllerResult(*(np.concatenate([getattr(c.controller, f) for c in chunks])
                                            for f in ("q", "tau", "error")))
        return samples, torque, controller
