"""Mobile-robot figures like those of [Chowdhury, Q. 5]: the path with vehicle outlines, heading, inputs, tracking errors."""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from .figure_output import pyplot, save_figure

__all__ = ["plot_mobile_plan", "plot_tracking"]


def _outline(ax: Any, x: float, y: float, th: float, length: float, width: float) -> None:
    c, s = np.cos(th), np.sin(th)
    body = np.array([[-0.2, -0.5], [1.0, -0.5], [1.15, 0.0], [1.0, 0.5], [-0.2, 0.5], [-0.2, -0.5]])
    body = body * [length, width]
    pts = body @ np.array([[c, s], [-s, c]]) + [x, y]
    ax.plot(pts[:, 0], pts[:, 1], color="tab:gray", lw=0.8)


def plot_mobile_plan(samples: Any, path: str | os.PathLike[str], *, wheelbase: float = 0.5, title: str = "",
                     outlines: int = 8) -> None:
    """Path (m) with ``outlines`` vehicle outlines; θ and φ (deg); v (m/s) and ω (rad/s) against t (s)."""
    plt = pyplot()
    fig = plt.figure(figsize=(12, 6.5), constrained_layout=True)
    grid = fig.add_gridspec(3, 2, width_ratios=(1.2, 1.0))
    ax = fig.add_subplot(grid[:, 0])
    ax.plot(samples.x, samples.y, color="k", lw=1.5, label="path")
    for i in np.linspace(0, len(samples) - 1, max(outlines, 2)).astype(int):
        _outline(ax, samples.x[i], samples.y[i], samples.theta[i], wheelbase, 0.5 * wheelbase)
    ax.plot(samples.x[0], samples.y[0], "go", label="start")
    ax.plot(samples.x[-1], samples.y[-1], "rs", label="goal")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title or "planned path")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)
    rows = (("heading θ, steering φ [deg]", [(np.degrees(samples.theta), "θ"), (np.degrees(samples.phi), "φ")]),
            ("driving speed v [m/s]", [(samples.v, "v")]), ("ω [rad/s]", [(samples.omega, "ω")]))
    for r, (label, series) in enumerate(rows):
        a = fig.add_subplot(grid[r, 1])
        for values, name in series:
            a.plot(samples.t, values, label=name)
        a.set_ylabel(label)
        a.grid(True, alpha=0.3)
        if len(series) > 1:
            a.legend(fontsize="small")
        if r == 2:
            a.set_xlabel("time [s]")
    save_figure(fig, path, dpi=100)


def plot_tracking(result: Any, path: str | os.PathLike[str], *, title: str = "") -> None:
    """Reference and actual paths (m); error components (m) and inputs against time (s)."""
    plt = pyplot()
    fig = plt.figure(figsize=(12, 6), constrained_layout=True)
    grid = fig.add_gridspec(2, 2, width_ratios=(1.1, 1.0))
    ax = fig.add_subplot(grid[:, 0])
    ax.plot(result.reference[:, 0], result.reference[:, 1], "k--", lw=1.2, label="reference")
    ax.plot(result.output[:, 0], result.output[:, 1], color="tab:blue", lw=1.2, label="robot (controlled point)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title or "trajectory tracking")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)
    a = fig.add_subplot(grid[0, 1])
    a.plot(result.t, result.error[:, 0], label="error on x")
    a.plot(result.t, result.error[:, 1], label="error on y")
    a.set_ylabel("tracking error [m]")
    a.legend(fontsize="small")
    a.grid(True, alpha=0.3)
    b = fig.add_subplot(grid[1, 1])
    b.plot(result.t, result.inputs[:, 0], label="v [m/s]")
    b.plot(result.t, result.inputs[:, 1], label="ω [rad/s]")
    b.set_xlabel("time [s]")
    b.legend(fontsize="small")
    b.grid(True, alpha=0.3)
    save_figure(fig, path, dpi=100)
