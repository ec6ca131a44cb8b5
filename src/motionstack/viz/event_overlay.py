"""Markers from a run's event log: cycle starts, motion targets with their program lines, fly-by windows.

The events are duck-typed: anything with ``t`` (s), ``line`` (program line, from 1),
``kind`` (``move_start``, ``move_end``, ``fly``, ``wait``, ``io``, ``hand``) and ``detail``
(a dict: ``target`` on ``move_start``, ``overlap`` in s on ``fly``) — the
:class:`motionstack.execute.Event` of a :class:`~motionstack.execute.RunResult`, or the
dicts of its JSON summary (``{"t", "line", "kind", **detail}``).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import InvalidInput

__all__ = ["EventMarks", "draw_event_marks", "event_fields", "event_marks"]

_CYCLE_STYLE = {"color": "k", "ls": "-.", "lw": 0.9}
_TARGET_STYLE = {"color": "0.6", "ls": ":", "lw": 0.8}
_FLY_STYLE = {"color": "tab:orange", "alpha": 0.18, "lw": 0}


@dataclass(frozen=True, slots=True)
class EventMarks:
    """What a figure marks, in s on the program clock.

    Attributes
    ----------
    cycle_starts : tuple of float
        Start of each cycle (only when there are two or more).
    targets : tuple of (float, str, int)
        ``(t, target name, program line)`` where a motion reaches (or flies by) its target.
    fly_windows : tuple of (float, float)
        ``(t0, t1)`` of each over-fly blend.
    """

    cycle_starts: tuple[float, ...] = ()
    targets: tuple[tuple[float, str, int], ...] = ()
    fly_windows: tuple[tuple[float, float], ...] = ()

    def __bool__(self) -> bool:
        return bool(self.cycle_starts or self.targets or self.fly_windows)


def event_fields(e: Any) -> tuple[float, int, str, dict[str, Any]]:
    """``(t, line, kind, detail)`` of an Event object or of its ``as_dict()`` form."""
    if isinstance(e, dict):
        detail = {k: v for k, v in e.items() if k not in ("t", "line", "kind")}
        t, line, kind = e.get("t"), e.get("line"), e.get("kind")
    else:
        t, line, kind = getattr(e, "t", None), getattr(e, "line", None), getattr(e, "kind", None)
        detail = dict(getattr(e, "detail", {}) or {})
    if t is None or kind is None or not np.isfinite(float(t)):
        raise InvalidInput(f"an event needs a finite time `t` and a `kind`, got {e!r}")
    return float(t), int(line or 0), str(kind), detail


def event_marks(events: Iterable[Any], *, cycle_times: Sequence[float] = (), duration: float | None = None) -> EventMarks:
    """The marks of an event log (see the module notes for the event fields).

    ``cycle_times`` (s, one per cycle, as in ``RunResult.cycle_times``) and ``duration``
    (s) place the cycle starts: the last cycle ends at ``duration``.

    Raises
    ------
    InvalidInput
        An event without a finite time or kind; a negative cycle time.
    """
    target_of_line: dict[int, str] = {}
    last = ""  # a motion's end on another line than its start belongs to the last motion started
    targets, windows = [], []
    for e in events:
        t, line, kind, detail = event_fields(e)
        if kind == "move_start":
            last = target_of_line[line] = str(detail.get("target") or detail.get("motion") or "")
        elif kind == "move_end":
            targets.append((t, target_of_line.get(line, last), line))
        elif kind == "fly":
            half = 0.5 * float(detail.get("overlap") or 0.0)
            windows.append((t - half, t + half))
            targets.append((t, "~" + target_of_line.get(line, last), line))
    starts: tuple[float, ...] = ()
    ct = np.asarray(list(cycle_times), dtype=float)
    if ct.size and (np.any(~np.isfinite(ct)) or np.any(ct < 0)):
        raise InvalidInput(f"`cycle_times` must be finite and ≥ 0 s, got {ct.tolist()}")
    if ct.size > 1 and duration is not None:
        ends = float(duration) - np.concatenate([np.cumsum(ct[::-1])[::-1][1:], [0.0]])
        starts = tuple(float(x) for x in ends - ct)
    return EventMarks(starts, tuple(targets), tuple(windows))


def draw_event_marks(axes: Sequence[Any], marks: EventMarks, *, label_top: bool = True) -> list[Any]:
    """Draw ``marks`` on every axes in ``axes``; name the targets above the first one.

    Returns proxy artists for a legend (one per kind of mark present).
    """
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    for ax in axes:
        for t0, t1 in marks.fly_windows:
            ax.axvspan(t0, t1, zorder=0, **_FLY_STYLE)
        for t, _, _ in marks.targets:
            ax.axvline(t, zorder=0.5, **_TARGET_STYLE)
        for t in marks.cycle_starts:
            ax.axvline(t, zorder=0.6, **_CYCLE_STYLE)
    if label_top and axes and (marks.targets or marks.cycle_starts):
        ax = axes[0]
        ticks = [t for t, _, _ in marks.targets] + list(marks.cycle_starts)
        names = [f"{name} L{line}" if name else f"L{line}" for _, name, line in marks.targets]
        names += [f"cycle {i + 1}" for i in range(len(marks.cycle_starts))]
        top = ax.secondary_xaxis("top")
        top.set_xticks(ticks, names, rotation=90, fontsize=6)
        top.tick_params(length=2, pad=1)
    handles = []
    if marks.targets:
        handles.append(Line2D([], [], label="target reached (name, program line)", **_TARGET_STYLE))
    if marks.cycle_starts:
        handles.append(Line2D([], [], label="cycle start", **_CYCLE_STYLE))
    if marks.fly_windows:
        handles.append(Patch(facecolor=_FLY_STYLE["color"], alpha=0.35, label="fly-by window"))
    return handles
