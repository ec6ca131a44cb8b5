"""A program run: joint positions, velocities, accelerations, torques and tracking errors.

Every joint's limits are dashed in its colour, the cycles, motion targets (with their
program lines) and fly-by windows are marked from the event log, and the legend sits
outside the axes.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Any

import numpy as np

from .display_units import JointDisplay, joint_display, unit_label
from .event_overlay import draw_event_marks, event_marks
from .figure_output import pyplot, save_figure
from .joint_panels import draw_joint_panel, finish_figure, joint_colors, limit_bounds

__all__ = ["plot_run", "run_figure"]


def run_figure(
    result: Any,
    *,
    title: str = "",
    limits: Any = None,
    joint_types: Sequence[str] | None = None,
    units: Sequence[str] | str | None = None,
    joint_labels: Sequence[str] | None = None,
) -> Any:
    """The run figure as a matplotlib ``Figure`` (not saved).

    Parameters
    ----------
    result : RunResult
        Anything with ``samples`` (``t``, ``q``, ``qd``, ``qdd``, ``qddd``; SI), ``torque``
        ((N, dof) N·m or None), ``controller`` (None or with ``error`` (N, dof) rad/m),
        ``events`` and ``cycle_times`` — a :class:`motionstack.execute.RunResult`.
    limits : JointLimits, optional
        The robot's limits (``Robot.limits``): position range, velocity, acceleration,
        jerk (adds a jerk panel) and torque, drawn per joint in its colour.
    joint_types : sequence of {'revolute', 'prismatic'}, optional
        ``Robot.joint_types``: revolute joints in deg, prismatic in mm (default: all deg).
    units : str or sequence of str, optional
        Position unit(s) instead ('deg', 'rad', 'mm', 'm').
    joint_labels : sequence of str, optional
        Legend labels, default ``q1, q2, …``.

    Raises
    ------
    InvalidInput
        Limits or units of the wrong length, an unknown joint type, a malformed event.
    """
    plt = pyplot()
    s = result.samples
    dof = s.dof
    if joint_types is None and units is None:
        units = "deg"
    display = joint_display(dof, joint_types=joint_types, units=units, joint_labels=joint_labels)
    colors = joint_colors(dof)
    rows: list[tuple[str, np.ndarray, JointDisplay, str | None]] = [
        ("position", s.q, display, None), ("velocity", s.qd, display, None), ("acceleration", s.qdd, display, None)]
    if limits is not None and getattr(limits, "jerk", None) is not None:
        rows.append(("jerk", s.qddd, display, None))
    si = np.array(["mm" if u in ("mm", "m") else "mrad" for u in display.units])
    if getattr(result, "torque", None) is not None:
        force = JointDisplay(np.ones(dof), tuple(np.where(si == "mm", "N", "N·m")), display.labels)
        rows.append(("torque", np.asarray(result.torque), force, unit_label("torque", force.units, display.labels)))
    controller = getattr(result, "controller", None)
    if controller is not None:
        err = JointDisplay(np.full(dof, 1e3), tuple(si), display.labels)
        rows.append(("tracking error", np.asarray(controller.error), err, unit_label("tracking error", err.units, display.labels)))
    fig, axes = plt.subplots(len(rows), 1, sharex=True, figsize=(10, 2.2 * len(rows) + 1.2), layout="constrained")
    axes = list(np.atleast_1d(axes))
    curves: list[Any] = []
    for ax, (name, values, disp, label) in zip(axes, rows, strict=True):
        bounds = limit_bounds(limits, name, dof) if name != "tracking error" else None
        drawn = draw_joint_panel(ax, s.t, values, disp, "position" if label else name,
                                 bounds=bounds, colors=colors, unit_label=label)
        curves = curves or drawn
    marks = event_marks(getattr(result, "events", ()), cycle_times=getattr(result, "cycle_times", ()),
                        duration=float(s.t[-1]) if len(s) else 0.0)
    extra = draw_event_marks(axes, marks)
    axes[-1].set_xlabel("time [s]")
    handles = list(curves)
    return finish_figure(fig, handles + extra, limit_label=None if limits is None else "limit (joint's colour)",
                         title=title)


def plot_run(
    result: Any,
    path: str | os.PathLike[str],
    *,
    title: str = "",
    limits: Any = None,
    joint_types: Sequence[str] | None = None,
    units: Sequence[str] | str | None = None,
    joint_labels: Sequence[str] | None = None,
) -> None:
    """Write :func:`run_figure` to ``path`` (atomic; the format follows the suffix).

    Examples
    --------
    ``plot_run(result, "pack.png", limits=robot.limits, joint_types=robot.joint_types)``
    """
    fig = run_figure(result, title=title, limits=limits, joint_types=joint_types, units=units,
                     joint_labels=joint_labels)
    save_figure(fig, path, dpi=100)
