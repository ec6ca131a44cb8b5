"""The report's interactive plots (plotly): joint profiles against their limits, and the 3-D arm view.

Plain dicts of plotly figures (``{"data": [...], "layout": {...}, "frames": [...]}``) so that
the page embeds them with one JSON encoder and plotly.js draws them; no plotting by hand.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ..validation import FloatArray
from .animation import box_faces, sphere_mesh
from .display_units import JointDisplay, unit_label
from .event_overlay import EventMarks
from .joint_panels import limit_bounds

__all__ = ["arm_view_figure", "joint_plots_figure", "thin_indices"]

_COLORS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22",
           "#17becf")  # matplotlib's tab10, the figures' joint colours


def thin_indices(n: int, max_points: int) -> FloatArray:
    """At most ``max_points`` indices of ``range(n)``, evenly spread, first and last kept."""
    if n <= max_points:
        return np.arange(n)
    return np.unique(np.linspace(0, n - 1, max_points).round().astype(int))


def _round(a: FloatArray) -> list:
    """Values with 6 significant digits for the page (None for NaN: JSON has no NaN)."""
    a = np.asarray(a, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        digits = np.where(np.isfinite(a) & (a != 0), 5 - np.floor(np.log10(np.abs(a))), 0.0)
        factor = 10.0 ** digits
        out = np.round(a * factor) / factor
    return np.where(np.isfinite(out), out, None).tolist()


def joint_plots_figure(
    t: FloatArray,
    rows: Sequence[tuple[str, FloatArray, JointDisplay, str]],
    limits: Any,
    marks: EventMarks,
    *,
    max_points: int = 1500,
) -> dict[str, Any]:
    """Stacked panels sharing the time axis: each joint's curve and its limits (dashed, its colour).

    ``rows`` are ``(quantity, values (N, dof) SI, display, limit field)``; the limit field
    names the :func:`~motionstack.viz.joint_panels.limit_bounds` quantity ('' for none).
    """
    idx = thin_indices(t.size, max_points)
    tt = _round(t[idx])
    n = len(rows)
    gap = 0.04
    height = (1.0 - gap * (n - 1)) / n
    data: list[dict[str, Any]] = []
    layout: dict[str, Any] = {"height": 230 * n + 80, "margin": {"l": 70, "r": 20, "t": 30, "b": 40},
                              "hovermode": "x unified", "legend": {"orientation": "v", "x": 1.02, "y": 1},
                              "shapes": [], "template": None}
    t_ends = [float(t[0]), float(t[-1])]
    for r, (quantity, values, display, limit_field) in enumerate(rows):
        axis = "" if r == 0 else str(r + 1)
        top = 1.0 - r * (height + gap)
        layout[f"yaxis{axis}"] = {"domain": [top - height, top], "title": {"text": unit_label(
            quantity, [display.unit_of("position", j) + _SUFFIX.get(quantity, "") for j in range(display.dof)],
            display.labels)}, "zeroline": False}
        layout[f"xaxis{axis}"] = {"anchor": f"y{axis}", "matches": "x" if r else None,
                                  "showticklabels": r == n - 1, "title": {"text": "time [s]"} if r == n - 1 else None}
        shown = values[idx] * display.scale
        bounds = limit_bounds(limits, limit_field, display.dof) if limit_field else None
        for j in range(display.dof):
            color = _COLORS[j % len(_COLORS)]
            data.append({"type": "scatter", "mode": "lines", "x": tt, "y": _round(shown[:, j]), "name": display.labels[j],
                         "legendgroup": display.labels[j], "showlegend": r == 0, "line": {"color": color, "width": 1.5},
                         "xaxis": f"x{axis}", "yaxis": f"y{axis}"})
            if bounds is not None and not (np.isnan(bounds[0][j]) and np.isnan(bounds[1][j])):
                lo, hi = bounds[0][j] * display.scale[j], bounds[1][j] * display.scale[j]
                data.append({"type": "scatter", "mode": "lines", "x": t_ends + [None] + t_ends,
                             "y": _round(np.array([lo, lo, np.nan, hi, hi])), "name": f"{display.labels[j]} limit",
                             "legendgroup": display.labels[j], "showlegend": False, "hoverinfo": "skip",
                             "line": {"color": color, "width": 1, "dash": "dash"}, "xaxis": f"x{axis}", "yaxis": f"y{axis}"})
        for t0, t1 in marks.fly_windows:
            layout["shapes"].append({"type": "rect", "xref": f"x{axis}", "yref": f"y{axis} domain", "x0": t0, "x1": t1,
                                     "y0": 0, "y1": 1, "fillcolor": "orange", "opacity": 0.18, "line": {"width": 0}})
        for tm, _, _ in marks.targets:
            layout["shapes"].append({"type": "line", "xref": f"x{axis}", "yref": f"y{axis} domain", "x0": tm, "x1": tm,
                                     "y0": 0, "y1": 1, "line": {"color": "#999", "width": 1, "dash": "dot"}})
        for tm in marks.cycle_starts:
            layout["shapes"].append({"type": "line", "xref": f"x{axis}", "yref": f"y{axis} domain", "x0": tm, "x1": tm,
                                     "y0": 0, "y1": 1, "line": {"color": "#000", "width": 1, "dash": "dashdot"}})
    layout["annotations"] = [{"x": tm, "y": 1, "xref": "x", "yref": "y domain", "text": f"{name} L{line}" if name else f"L{line}",
                              "showarrow": False, "textangle": -90, "yanchor": "bottom", "font": {"size": 9}}
                             for tm, name, line in marks.targets]
    return {"data": data, "layout": layout}


_SUFFIX = {"position": "", "velocity": "/s", "acceleration": "/s²", "jerk": "/s³"}


def arm_view_figure(
    tf: FloatArray,
    pts: FloatArray,
    boxes: FloatArray,
    spheres: FloatArray,
    *,
    frame_ms: float,
) -> dict[str, Any]:
    """The 3-D arm: stick model and TCP trace animated by plotly frames, play/pause and a time slider.

    ``tf`` (M,) s frame times, ``pts`` (M, n + 1, 3) m joint origins then TCP; ``boxes``
    (k, 2, 3) and ``spheres`` (k, 4) obstacles; ``frame_ms`` the playback time per frame.
    """
    tcp = pts[:, -1]
    data: list[dict[str, Any]] = [
        {"type": "scatter3d", "mode": "lines+markers", "name": "arm", "x": _round(pts[0, :, 0]),
         "y": _round(pts[0, :, 1]), "z": _round(pts[0, :, 2]), "line": {"color": "#1f77b4", "width": 8},
         "marker": {"size": 4, "color": "white", "line": {"color": "#1f77b4", "width": 2}}},
        {"type": "scatter3d", "mode": "lines", "name": "TCP trace", "x": _round(tcp[:1, 0]), "y": _round(tcp[:1, 1]),
         "z": _round(tcp[:1, 2]), "line": {"color": "#d62728", "width": 4}},
        {"type": "scatter3d", "mode": "lines", "name": "TCP path", "x": _round(tcp[:, 0]), "y": _round(tcp[:, 1]),
         "z": _round(tcp[:, 2]), "line": {"color": "rgba(214,39,40,0.25)", "width": 2}, "hoverinfo": "skip"},
    ]
    for k, box in enumerate(boxes):
        corners = np.unique(np.array(box_faces(box)).reshape(-1, 3), axis=0)
        data.append({"type": "mesh3d", "name": f"box {k + 1}", "x": _round(corners[:, 0]), "y": _round(corners[:, 1]),
                     "z": _round(corners[:, 2]), "alphahull": 0, "opacity": 0.3, "color": "gray", "showlegend": True})
    for k, sphere in enumerate(spheres):
        x, y, z = sphere_mesh(sphere, 14)
        data.append({"type": "surface", "name": f"sphere {k + 1}", "x": _round(x), "y": _round(y), "z": _round(z),
                     "opacity": 0.35, "showscale": False, "colorscale": [[0, "gray"], [1, "gray"]], "showlegend": True})
    frames = [{"name": str(k), "traces": [0, 1], "data": [
        {"x": _round(pts[k, :, 0]), "y": _round(pts[k, :, 1]), "z": _round(pts[k, :, 2])},
        {"x": _round(tcp[: k + 1, 0]), "y": _round(tcp[: k + 1, 1]), "z": _round(tcp[: k + 1, 2])}]}
        for k in range(tf.size)]
    scene_pts = [pts.reshape(-1, 3), *(b for b in boxes), *(s[:3] + s[3] * np.array([[-1.0, -1, -1], [1, 1, 1]]) for s in spheres)]
    allp = np.vstack(scene_pts)
    center = 0.5 * (allp.min(axis=0) + allp.max(axis=0))
    half = 0.55 * float(np.max(np.ptp(allp, axis=0))) or 0.1
    axes = {name: {"range": [float(c - half), float(c + half)], "title": {"text": f"{name[0]} [m]"}, "autorange": False}
            for name, c in zip(("xaxis", "yaxis", "zaxis"), center, strict=True)}
    step_args = {"mode": "immediate", "frame": {"duration": 0, "redraw": True}, "transition": {"duration": 0}}
    play = {"frame": {"duration": frame_ms, "redraw": True}, "fromcurrent": True, "transition": {"duration": 0}, "mode": "immediate"}
    layout = {
        "height": 620, "margin": {"l": 0, "r": 0, "t": 30, "b": 0}, "template": None,
        "scene": {**axes, "aspectmode": "cube"},
        "updatemenus": [{"type": "buttons", "showactive": False, "x": 0.02, "y": 0.02, "xanchor": "left", "yanchor": "bottom",
                         "direction": "left", "buttons": [
                             {"label": "▶ play", "method": "animate", "args": [None, play]},
                             {"label": "❚❚ pause", "method": "animate", "args": [[None], step_args]}]}],
        "sliders": [{"active": 0, "x": 0.2, "len": 0.78, "y": 0.02, "yanchor": "bottom",
                     "currentvalue": {"prefix": "t = ", "suffix": " s"},
                     "steps": [{"label": f"{tf[k] - tf[0]:.2f}", "method": "animate", "args": [[str(k)], step_args]}
                               for k in range(tf.size)]}],
    }
    return {"data": data, "layout": layout, "frames": frames}
