"""The self-contained HTML report of a motion: summary, event log on the program, interactive plots, 3-D view.

One file that opens with the network off: plotly.js is embedded inline (no CDN), the
figures are plotly JSON drawn by it, and a few lines of inline script link the event log
to the program text (the selected event's line is highlighted, a time cursor moves onto
the plots and the 3-D view turns to that instant).
"""

from __future__ import annotations

import html
import json
import os
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..errors import InvalidInput
from ..io import atomic_write_text
from .animation import JointOrigins, animation_frames, check_obstacles
from .display_units import JointDisplay, joint_display
from .event_overlay import event_fields, event_marks
from .joint_panels import limit_bounds
from .report_page import page
from .report_plots import arm_view_figure, joint_plots_figure

__all__ = ["write_report"]

_AT_LIMIT = 0.999  # a peak at or above this fraction of its limit is shown in red


def _plotly_js() -> str:
    try:
        from plotly.offline import get_plotlyjs
    except ImportError as exc:  # pragma: no cover - depends on the installation
        raise InvalidInput("the HTML report needs plotly — install it with `pip install 'motionstack[report]'`") from exc
    return get_plotlyjs()


def _fmt(x: float | None, digits: int = 4) -> str:
    return "—" if x is None or not np.isfinite(x) else f"{x:.{digits}g}"


def _summary_section(result: Any, display: JointDisplay, limits: Any, extra: Mapping[str, Any]) -> str:
    s = result.samples
    duration = float(s.t[-1] - s.t[0]) if len(s) else 0.0
    rows = [("duration", f"{duration:.4g} s")]
    for i, ct in enumerate(getattr(result, "cycle_times", None) or []):
        rows.append((f"cycle {i + 1} time", f"{ct:.4g} s"))
    events = [event_fields(e) for e in getattr(result, "events", None) or []]
    if events:
        rows.append(("motions", str(sum(1 for e in events if e[2] == "move_start"))))
        rows.append(("fly-bys", str(sum(1 for e in events if e[2] == "fly"))))
    for name, value in _peak_fractions(result).items():
        rows.append((f"peak {name} (fraction of limit)", _fmt(value)))
    te = (getattr(result, "tracking_error", None) or {}).get("max")
    if te is not None:
        rows.append(("max tracking error", f"{te * 1e3:.4g} mrad (or mm)"))
    rows += [(str(k), str(v)) for k, v in extra.items()]
    overview = "".join(f"<tr><td class=\"text\">{html.escape(k)}</td><td>{html.escape(v)}</td></tr>" for k, v in rows)
    per_joint = _peaks_table(result, display, limits)
    warnings = list(getattr(result, "warnings", None) or [])
    warn = ("<ul class=\"warnings\">" + "".join(f"<li>{html.escape(str(w))}</li>" for w in warnings) + "</ul>"
            if warnings else "<p class=\"note\">no warnings</p>")
    return (f"<section id=\"summary\"><h2>Summary</h2><div class=\"columns\"><div><table>{overview}</table>"
            f"<h2>Warnings</h2>{warn}</div><div>{per_joint}</div></div></section>")


def _peak_fractions(result: Any) -> dict[str, float | None]:
    """The largest fraction of its limit per quantity: from a result's ``report``
    (:class:`~motionstack.limits.ConstraintReport`) or its ``peak_fractions`` mapping."""
    report = getattr(result, "report", None)
    if report is not None:
        return {q: float(np.max(v)) if v.size else None for q, v in report.peak_fractions().items()
                if q != "position"}
    return dict(getattr(result, "peak_fractions", None) or {})


def _peaks_table(result: Any, display: JointDisplay, limits: Any) -> str:
    s = result.samples
    quantities = [("velocity", s.qd), ("acceleration", s.qdd), ("jerk", s.qddd)]
    torque = getattr(result, "torque", None)
    if torque is not None:
        quantities.append(("torque", np.asarray(torque)))
    head = "<tr><th class=\"text\">joint</th><th>range</th>" + "".join(f"<th>peak |{n}|</th>" for n, _ in quantities) + "</tr>"
    lo, hi = np.min(s.q, axis=0), np.max(s.q, axis=0)
    pos = limit_bounds(limits, "position", display.dof)
    body = []
    for j in range(display.dof):
        u = display.units[j]
        cells = [f"<td class=\"text\">{html.escape(display.labels[j])}</td>",
                 f"<td>{_fmt(lo[j] * display.scale[j])} … {_fmt(hi[j] * display.scale[j])} {u}"
                 + (f" of {_fmt(pos[0][j] * display.scale[j])} … {_fmt(pos[1][j] * display.scale[j])}" if pos else "") + "</td>"]
        for name, values in quantities:
            peak = float(np.max(np.abs(values[:, j]))) if values.shape[0] else 0.0
            bound = limit_bounds(limits, name, display.dof)
            scale = 1.0 if name == "torque" else float(display.scale[j])
            unit = ("N" if u in ("mm", "m") else "N·m") if name == "torque" else display.unit_of(name, j)
            text = f"{_fmt(peak * scale)} {unit}"
            cls = ""
            if bound is not None and np.isfinite(bound[1][j]):
                frac = peak / bound[1][j]
                text += f" of {_fmt(bound[1][j] * scale)} ({100 * frac:.1f} %)"
                cls = " class=\"at-limit\"" if frac >= _AT_LIMIT else ""
            cells.append(f"<td{cls}>{html.escape(text)}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    return f"<table id=\"peaks\">{head}{''.join(body)}</table>"


def _events_section(events: list[tuple[float, int, str, dict[str, Any]]], program_text: str | None,
                    program_name: str) -> str:
    rows = "".join(
        f"<tr data-t=\"{t:.6f}\" data-line=\"{line}\"><td>{t:.3f}</td><td>{line}</td><td class=\"text\">{html.escape(kind)}</td>"
        f"<td class=\"text\">{html.escape(json.dumps(detail, ensure_ascii=False, default=str))}</td></tr>"
        for t, line, kind, detail in events)
    table = (f"<div class=\"scroll\"><table id=\"events\"><thead><tr><th>t [s]</th><th>line</th><th class=\"text\">event</th>"
             f"<th class=\"text\">detail</th></tr></thead><tbody>{rows}</tbody></table></div>")
    if program_text is None:
        listing = "<p class=\"note\">no program text given</p>"
    else:
        lines = program_text.splitlines()
        listing = "<div class=\"scroll\"><pre id=\"program\">" + "".join(
            f"<span class=\"line\" id=\"line-{i + 1}\"><span class=\"ln\">{i + 1}</span>{html.escape(text)}</span>"
            for i, text in enumerate(lines)) + "</pre></div>"
    name = f" — {html.escape(program_name)}" if program_name else ""
    return (f"<section id=\"log\"><h2>Event log and program{name}</h2><p class=\"note\">select an event: its program "
            f"line is highlighted, the plots and the 3-D view move to its time</p>"
            f"<div class=\"columns\"><div>{table}</div><div>{listing}</div></div></section>")


def write_report(
    path: str | os.PathLike[str],
    result: Any,
    *,
    title: str = "motionstack report",
    program_text: str | None = None,
    program_name: str = "",
    limits: Any = None,
    joint_types: Sequence[str] | None = None,
    units: Sequence[str] | str | None = None,
    joint_labels: Sequence[str] | None = None,
    joint_origins: JointOrigins | None = None,
    boxes: Any = None,
    spheres: Any = None,
    summary: Mapping[str, Any] | None = None,
    max_points: int = 1500,
    max_frames: int = 120,
) -> None:
    """Write the self-contained HTML report of ``result`` to ``path`` (atomic).

    Parameters
    ----------
    path : path-like
        The ``.html`` file.
    result : RunResult or any object with ``samples``
        ``samples`` (``t``, ``q``, ``qd``, ``qdd``, ``qddd``; SI) is required; used when
        present: ``torque`` (N, dof) N·m, ``events`` (``t``, ``line``, ``kind``, ``detail``),
        ``cycle_times`` (s), ``report`` (a ConstraintReport) or ``peak_fractions``
        ({name: largest fraction of the limit}), ``tracking_error``
        ({"max": rad}) and ``warnings`` (list of str) — a
        :class:`motionstack.execute.RunResult`, or e.g. ``SimpleNamespace(samples=…)`` for
        a retimed path.
    title : str
        Page title.
    program_text, program_name : str, optional
        The program's source (its lines are numbered from 1, as the events' ``line``).
    limits : JointLimits, optional
        The robot's limits: drawn per joint and compared with the peaks.
    joint_types, units, joint_labels : optional
        Joint display (revolute → deg, prismatic → mm by default with ``joint_types``;
        all deg without either).
    joint_origins : callable, optional
        ``joint_origins(q (M, dof)) -> (M, n + 1, 3)`` m (see :func:`motionstack.viz.animate`):
        adds the 3-D view with play/pause and a time slider.
    boxes, spheres : array_like, optional
        Obstacles in the 3-D view: (k, 2, 3) min/max corners, (k, 4) centre and radius, m.
    summary : mapping, optional
        Extra summary rows ``{label: value}`` (command-specific figures).
    max_points : int
        Samples per curve kept in the plots (evenly thinned).
    max_frames : int
        Frames of the 3-D view.

    Raises
    ------
    InvalidInput
        Not an ``.html``/``.htm`` path, a missing folder, plotly not installed, malformed
        events, units, limits, obstacles or joint origins.

    Examples
    --------
    ``write_report("pack.html", result, program_text=Path("pack.pdl").read_text(),
    limits=robot.limits, joint_types=robot.joint_types, joint_origins=origins)``
    """
    text = os.fspath(path)
    if not text.lower().endswith((".html", ".htm")):
        raise InvalidInput(f"the report is an HTML file: give a name ending in .html, got {text!r}")
    folder = os.path.dirname(text) or "."
    if not os.path.isdir(folder):
        raise InvalidInput(f"cannot write the report {text!r}: folder {folder!r} does not exist")
    s = getattr(result, "samples", None)
    if s is None or not hasattr(s, "q") or len(s.t) < 2:
        raise InvalidInput("the report needs `result.samples` with at least two samples (t, q, qd, qdd, qddd)")
    if int(max_points) < 2:
        raise InvalidInput(f"`max_points` must be ≥ 2, got {max_points!r}")
    dof = s.q.shape[1]
    if joint_types is None and units is None:
        units = "deg"
    display = joint_display(dof, joint_types=joint_types, units=units, joint_labels=joint_labels)
    b, sph = check_obstacles(boxes, spheres)
    events = [event_fields(e) for e in getattr(result, "events", None) or []]
    marks = event_marks(getattr(result, "events", None) or [], cycle_times=getattr(result, "cycle_times", None) or (),
                        duration=float(s.t[-1]))
    rows: list[tuple[str, Any, JointDisplay, str]] = [(n, getattr(s, a), display, n) for n, a in (
        ("position", "q"), ("velocity", "qd"), ("acceleration", "qdd"), ("jerk", "qddd"))]
    torque = getattr(result, "torque", None)
    if torque is not None:
        force = JointDisplay(np.ones(dof), tuple("N" if u in ("mm", "m") else "N·m" for u in display.units), display.labels)
        rows.append(("torque", np.asarray(torque, dtype=float), force, "torque"))
    joints = joint_plots_figure(np.asarray(s.t, dtype=float), rows, limits, marks, max_points=int(max_points))
    plots = [{"id": "ms-joints", "figure": joints}]
    frame_times: list[float] = []
    sections = [_summary_section(result, display, limits, summary or {}), _events_section(events, program_text, program_name)]
    if joint_origins is not None:
        tf, pts, fps = animation_frames(s.t, s.q, joint_origins, fps=10.0, max_frames=max_frames)
        plots.append({"id": "ms-arm", "figure": arm_view_figure(tf, pts, b, sph, frame_ms=1000.0 / fps)})
        frame_times = [float(x) for x in tf]
        sections.append("<section id=\"view\"><h2>3-D view</h2><p class=\"note\">the arm as a stick model (joint origins "
                        "and TCP), the TCP trace in red; drag to turn, ▶ to play, the slider to scrub</p>"
                        "<div id=\"ms-arm\" class=\"plot\"></div></section>")
    sections.insert(1, "<section id=\"plots\"><h2>Joint motion against the limits</h2><p class=\"note\">dashed: each "
                       "joint's limits in its colour; dotted: targets reached; orange: fly-by windows</p>"
                       "<div id=\"ms-joints\" class=\"plot\"></div></section>")
    subtitle = f"{dof} joints, {float(s.t[-1] - s.t[0]):.4g} s, {len(events)} events"
    data = {"plots": plots, "frame_times": frame_times, "joint_shapes": joints["layout"]["shapes"]}
    atomic_write_text(text, page(title=title, subtitle=subtitle, sections=sections, data=data, plotly_js=_plotly_js()))
