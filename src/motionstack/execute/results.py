"""What a program run produces: the event log and :class:`RunResult`."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from ..limits import ConstraintReport
from ..trajectory import JointSamples, TrajectoryResult
from ..validation import FloatArray
from .controller import ControllerResult
from .timeline import Segment, Timeline

__all__ = ["Event", "RunChunk", "RunResult", "SUMMARY_QUANTITIES", "Sink"]


@dataclass(frozen=True, slots=True)
class Event:
    """Something that happened on the program clock: ``kind`` at time ``t`` (s), source ``line``
    (``None`` for a motion from no program, such as a path run by ``execute_path``).

    ``kind`` is one of ``move_start``, ``move_end``, ``fly``, ``retime``, ``wait``, ``io``,
    ``hand``; ``detail`` holds JSON-ready extras (target name, overlap, seconds, a joint
    numbered from 1 …), read-only.
    """

    t: float
    line: int | None
    kind: str
    detail: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "detail", MappingProxyType(dict(self.detail)))

    def as_dict(self) -> dict[str, Any]:
        """``{"t": …, "line": …, "kind": …, **detail}`` with ``t`` rounded to 1 µs."""
        return {"t": round(self.t, 6), "line": self.line, "kind": self.kind, **self.detail}


@dataclass(frozen=True, slots=True, eq=False, repr=False)
class RunChunk:
    """One chunk of a streamed run: consecutive controller samples, verified and tracked.

    Attributes
    ----------
    samples : JointSamples
        The commanded joint motion at the controller period (SI).
    torque : ndarray (N, dof) or None
        Inverse-dynamics torques, N·m (None without a dynamic model).
    controller : ControllerResult or None
        The simulated axis controllers on these samples (None without simulation).
    """

    samples: JointSamples
    torque: FloatArray | None
    controller: ControllerResult | None

    def __len__(self) -> int:
        return len(self.samples)

    def __repr__(self) -> str:
        t = self.samples.t
        span = f"t = {t[0]:.6g}–{t[-1]:.6g} s" if len(t) else "empty"
        return f"RunChunk({len(t)} samples, {span})"


#: ``sink(chunk)``: receives the chunks of a streamed run in time order.
Sink = Callable[[RunChunk], None]


def _finite_or_none(value: Any) -> Any:
    """``value`` with every non-finite float replaced by ``None`` (JSON has no NaN)."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, Mapping):
        return {k: _finite_or_none(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite_or_none(v) for v in value]
    return value


#: The quantities whose largest fraction of the limit the run's summary reports.
SUMMARY_QUANTITIES = ("velocity", "acceleration", "torque")


@dataclass(frozen=True, slots=True, eq=False, repr=False)
class RunResult(TrajectoryResult):
    """What a program run produced (all in SI units): itself a trajectory.

    ``duration`` (the time of the last sample, s), ``dof`` and ``sample(t)`` are those of
    ``trajectory``, the run's timeline: sampling it gives exactly the states of the run's
    controller samples at their times, and the superposed motion in between (vectorised,
    any order of times; times outside ``[0, duration]`` clamp to the start and end
    states). It works for a streamed run too, whose samples went to a sink.

    Attributes
    ----------
    trajectory : Timeline
        The planned motions on the program clock, superposed.
    samples : JointSamples or None
        The commanded joint motion at the controller period (None when the run was
        streamed to a sink: the samples went there, chunk by chunk).
    torque : ndarray (N, dof) or None
        Inverse-dynamics torques along it, N·m (None without a dynamic model or when streamed).
    controller : ControllerResult or None
        The simulated axis controllers (None without dynamics, when disabled or when streamed).
    events : tuple of Event
    cycle_times : tuple of float
        Duration of each cycle, s.
    report : ConstraintReport
        The joint velocity, acceleration and (with a dynamic model and torque limits)
        torque limits over every controller sample of the run, chunk by chunk
        (:class:`~motionstack.execute.run_report.ReportReducer`):
        ``report.peak_fractions()`` and ``report.peak_values()`` per joint,
        ``report.binding`` (joint from 1). Torques are in it under ``dynamics='off'``
        too, though not checked. (The joint range is checked at every sample too, but its
        ratio is a distance to the range rather than a fraction of a limit: not reported.)
    tracking_error : mapping
        ``per_joint`` max |q_d − q| (rad or m; a tuple, joint 1 first) and ``max``
        (empty and ``None`` without a simulation); read-only.
    warnings : tuple of str
    segments : tuple of Segment
        The planned motions on the program clock.
    sample_count : int
        Controller samples of the run (held in ``samples`` or streamed).
    joint_names : tuple of str
        The robot's joint names (joint 1 first), for messages and the summary.
    """

    trajectory: Timeline
    samples: JointSamples | None
    torque: FloatArray | None
    controller: ControllerResult | None
    events: tuple[Event, ...]
    cycle_times: tuple[float, ...]
    report: ConstraintReport
    tracking_error: Mapping[str, Any]
    warnings: tuple[str, ...]
    segments: tuple[Segment, ...]
    sample_count: int
    joint_names: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        for name in ("events", "cycle_times", "warnings", "segments", "joint_names"):
            object.__setattr__(self, name, tuple(getattr(self, name)))
        te = dict(self.tracking_error)
        te["per_joint"] = tuple(te.get("per_joint", ()))
        te.setdefault("max", None)
        object.__setattr__(self, "tracking_error", MappingProxyType(te))

    @property
    def streamed(self) -> bool:
        """Whether the samples went to a sink instead of being kept here."""
        return self.samples is None

    def peak_fraction(self, quantity: str) -> float | None:
        """The largest fraction of its limit that ``quantity`` reaches over every joint and
        sample (``None`` when the run has no such limit: no torque without a dynamic model)."""
        peaks = self.report.peak_fractions().get(quantity)
        return None if peaks is None or peaks.size == 0 else float(np.max(peaks))

    def binding_text(self) -> str:
        """The limit closest to being reached, in words: ``"joint 2 (j2) acceleration (100 % of its limit)"``."""
        b = self.report.binding
        if b is None:
            return "—"
        if b.joint is not None and b.joint <= len(self.joint_names):
            return f"joint {b.joint} ({self.joint_names[b.joint - 1]}) {b.quantity} ({100.0 * b.fraction:.3g} % of its limit)"
        return b.describe()

    def __repr__(self) -> str:
        te = self.tracking_error.get("max")
        return (f"RunResult(duration={self.duration:.6g} s, {len(self.cycle_times)} cycle(s), "
                f"{len(self.segments)} motion(s), {self.sample_count} samples{' (streamed)' if self.streamed else ''}, "
                f"binding: {self.binding_text()}, "
                f"max tracking error={'—' if te is None else f'{te:.3g}'}, {len(self.warnings)} warning(s))")

    def summary(self) -> dict[str, Any]:
        """The JSON summary of ``motionstack run --json``: no NaN or inf, ``None`` for unknowns.

        ``peak_fractions`` holds the largest fraction of the limit over every joint of
        velocity, acceleration and torque (``None`` without such a limit); ``binding`` the
        limit closest to being reached (``{"quantity", "joint" (from 1), "joint_name",
        "fraction"}``, ``None`` with no limits); ``tracking_error.per_joint`` lists joint 1 first.
        """
        b = self.report.binding
        binding = None if b is None else {
            "quantity": b.quantity, "joint": b.joint, "fraction": b.fraction,
            "joint_name": (self.joint_names[b.joint - 1]
                           if b.joint is not None and b.joint <= len(self.joint_names) else None)}
        return _finite_or_none({
            "binding": binding,
            "cycle_times": self.cycle_times,
            "duration": self.duration,
            "events": [e.as_dict() for e in self.events],
            "peak_fractions": {q: self.peak_fraction(q) for q in SUMMARY_QUANTITIES},
            "tracking_error": self.tracking_error,
            "warnings": self.warnings,
        })
