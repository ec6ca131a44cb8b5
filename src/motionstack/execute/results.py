"""What a program run produces: the event log and :class:`RunResult`."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from ..trajectory import JointSamples
from ..validation import FloatArray
from .controller import ControllerResult
from .timeline import Segment

__all__ = ["Event", "RunChunk", "RunResult", "Sink"]


@dataclass(frozen=True, slots=True)
class Event:
    """Something that happened on the program clock: ``kind`` at time ``t`` (s), source ``line``.

    ``kind`` is one of ``move_start``, ``move_end``, ``fly``, ``wait``, ``io``, ``hand``;
    ``detail`` holds JSON-ready extras (target name, overlap, seconds …).
    """

    t: float
    line: int
    kind: str
    detail: dict[str, Any] = field(default_factory=dict)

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
    if isinstance(value, dict):
        return {k: _finite_or_none(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite_or_none(v) for v in value]
    return value


@dataclass(frozen=True, slots=True, eq=False, repr=False)
class RunResult:
    """What a program run produced (all in SI units).

    Attributes
    ----------
    samples : JointSamples or None
        The commanded joint motion at the controller period (None when the run was
        streamed to a sink: the samples went there, chunk by chunk).
    torque : ndarray (N, dof) or None
        Inverse-dynamics torques along it, N·m (None without a dynamic model or when streamed).
    controller : ControllerResult or None
        The simulated axis controllers (None without dynamics, when disabled or when streamed).
    events : list of Event
    cycle_times : list of float
        Duration of each cycle, s.
    peaks : dict
        Max over joints and samples of |q̇|, |q̈|, |τ| as fractions of the limits
        (``None`` where the robot has no such limit or no dynamic model).
    tracking_error : dict
        ``per_joint`` max |q_d − q| (rad or m) and ``max`` (``None`` without a simulation).
    warnings : list of str
    segments : list of Segment
        The planned motions on the program clock.
    sample_count : int
        Controller samples of the run (held in ``samples`` or streamed).
    end_time : float
        Time of the last sample, s.
    """

    samples: JointSamples | None
    torque: FloatArray | None
    controller: ControllerResult | None
    events: list[Event]
    cycle_times: list[float]
    peaks: dict[str, float | None]
    tracking_error: dict[str, Any]
    warnings: list[str]
    segments: list[Segment]
    sample_count: int
    end_time: float

    @property
    def duration(self) -> float:
        """Time of the last sample, s."""
        return self.end_time

    @property
    def streamed(self) -> bool:
        """Whether the samples went to a sink instead of being kept here."""
        return self.samples is None

    def __repr__(self) -> str:
        te = self.tracking_error.get("max")
        peaks = ", ".join(f"{k}={'—' if v is None else f'{v:.3g}'}" for k, v in self.peaks.items())
        return (f"RunResult(duration={self.duration:.6g} s, {len(self.cycle_times)} cycle(s), "
                f"{len(self.segments)} motion(s), {self.sample_count} samples{' (streamed)' if self.streamed else ''}, peaks of limit: {peaks}, "
                f"max tracking error={'—' if te is None else f'{te:.3g}'}, {len(self.warnings)} warning(s))")

    def summary(self) -> dict[str, Any]:
        """The JSON summary of ``motionstack run --json``: no NaN or inf, ``None`` for unknowns."""
        return _finite_or_none({
            "cycle_times": self.cycle_times,
            "duration": self.duration,
            "events": [e.as_dict() for e in self.events],
            "peaks": self.peaks,
            "tracking_error": self.tracking_error,
            "warnings": self.warnings,
        })
