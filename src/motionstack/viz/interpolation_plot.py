"""Position, velocity and acceleration of a multi-point trajectory, knots marked.

The layout of the lecture's interpolation figures ([Rocco, pp. 65, 68, 70, 79]): three panels
against time, the requested points drawn as markers on the position panel (so a method
that passes near, not through, them shows the gap) and the knot times as vertical lines.
Each joint's limits are dashed in its colour; the legend sits outside the axes.
matplotlib is imported inside the function, with the Agg backend.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Any

import numpy as np

from ..errors import InvalidInput
from .display_units import joint_display
from .figure_output import pyplot, save_figure
from .joint_panels import draw_joint_panel, finish_figure, joint_colors, limit_bounds

__all__ = ["interpolation_figure", "plot_interpolation"]


def interpolation_figure(
    traj: Any,
    *,
    title: str = "",
    unit: str = "rad",
    scale: float | Sequence[float] | None = None,
    joint_labels: Sequence[str] | None = None,
    samples: int = 2001,
    limits: Any = None,
    joint_types: Sequence[str] | None = None,
    units: Sequence[str] | str | None = None,
) -> Any:
    """The three-panel figure (q, q̇, q̈ against t) of ``traj`` as a matplotlib ``Figure``.

    Parameters
    ----------
    traj : InterpolatedTrajectory
        Anything with ``duration``, ``sample(t)``, ``knot_times`` (s) and ``knot_points``
        (rad), e.g. the result of :func:`motionstack.joint.interpolate`.
    title : str
        Figure title.
    unit, scale : str, float
        Legacy position unit label and factor (180/π for degrees); ``joint_types`` or
        ``units`` decide when given.
    joint_labels : sequence of str, optional
        Legend labels, default ``q1, q2, …``.
    samples : int
        Number of sample times on ``[0, duration]`` (≥ 2).
    limits : JointLimits or dict, optional
        Drawn per joint, dashed in its colour.
    joint_types, units : optional
        Revolute joints in deg and prismatic in mm, or explicit units per joint.

    Raises
    ------
    InvalidInput
        ``samples`` < 2, knot arrays of the wrong shape, units or limits of the wrong length.
    """
    plt = pyplot()
    if int(samples) < 2:
        raise InvalidInput(f"`samples` must be ≥ 2, got {samples!r}")
    t = np.linspace(0.0, float(traj.duration), int(samples))
    s = traj.sample(t)
    knots_t = np.asarray(traj.knot_times, dtype=float)
    knots_q = np.asarray(traj.knot_points, dtype=float)
    dof = s.q.shape[1]
    if knots_q.shape != (knots_t.size, dof):
        raise InvalidInput(f"`knot_points` must have shape ({knots_t.size}, {dof}), got {knots_q.shape}")
    if joint_types is None and units is None:
        display = joint_display(dof, units=unit, scale=1.0 if scale is None else scale, joint_labels=joint_labels)
    else:
        display = joint_display(dof, joint_types=joint_types, units=units, scale=scale, joint_labels=joint_labels)
    colors = joint_colors(dof)
    rows = (("position", s.q), ("velocity", s.qd), ("acceleration", s.qdd))
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(9, 7.5), layout="constrained")
    curves = []
    for ax, (name, values) in zip(axes, rows, strict=True):
        drawn = draw_joint_panel(ax, t, values, display, name, bounds=limit_bounds(limits, name, dof), colors=colors)
        curves = curves or drawn
        for tk in knots_t:
            ax.axvline(tk, color="0.85", lw=0.6, zorder=0)
    shown = knots_q * display.scale
    for j in range(dof):
        axes[0].plot(knots_t, shown[:, j], "o", color=colors[j], mfc="none", ms=6, label="_knots")
    from matplotlib.lines import Line2D

    handles = [*curves, Line2D([], [], color="0.3", marker="o", mfc="none", ls="none", label="requested point")]
    axes[-1].set_xlabel("time [s]")
    return finish_figure(fig, handles, limit_label=None if limits is None else "limit (joint's colour)", title=title)


def plot_interpolation(
    traj: Any,
    path: str | os.PathLike[str],
    *,
    title: str = "",
    unit: str = "rad",
    scale: float | Sequence[float] | None = None,
    joint_labels: Sequence[str] | None = None,
    samples: int = 2001,
    limits: Any = None,
    joint_types: Sequence[str] | None = None,
    units: Sequence[str] | str | None = None,
) -> None:
    """Write :func:`interpolation_figure` to ``path`` (atomic; PNG, SVG, PDF by suffix)."""
    fig = interpolation_figure(traj, title=title, unit=unit, scale=scale, joint_labels=joint_labels,
                               samples=samples, limits=limits, joint_types=joint_types, units=units)
    save_figure(fig, path, dpi=110)
