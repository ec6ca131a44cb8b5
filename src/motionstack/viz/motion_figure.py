"""Position / velocity / acceleration / jerk against time, like the lecture's figures.

Each joint has its colour, its limits dashed in that colour, every axis its unit (deg or
mm from the joint types), and the legend sits outside the axes.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence
from typing import Any

from ..trajectory import JointSamples
from .display_units import joint_display
from .event_overlay import draw_event_marks, event_marks
from .figure_output import pyplot, save_figure
from .joint_panels import draw_joint_panel, finish_figure, joint_colors, limit_bounds

__all__ = ["motion_profile_figure", "plot_motion_profile"]

_ROWS = ("position", "velocity", "acceleration", "jerk")


def motion_profile_figure(
    samples: JointSamples,
    *,
    title: str = "",
    unit: str = "rad",
    scale: float | Sequence[float] | None = None,
    joint_labels: Sequence[str] | None = None,
    limits: Any = None,
    marks: Sequence[float] = (),
    joint_types: Sequence[str] | None = None,
    units: Sequence[str] | str | None = None,
    events: Iterable[Any] = (),
    cycle_times: Sequence[float] = (),
) -> Any:
    """The four-panel figure (q, q̇, q̈, q⃛ against t) as a matplotlib ``Figure`` (not saved).

    Parameters
    ----------
    samples : JointSamples
        The sampled motion (SI units: rad or m, s).
    title : str
        Figure title (give its units, e.g. ``"double_s: 0 → 90 deg"``).
    unit, scale : str, float
        Position unit label and the factor that converts SI to it (legacy; ``joint_types``
        or ``units`` decide when given). Default: rad, 1.
    joint_labels : sequence of str, optional
        Legend labels, default ``q1, q2, …``.
    limits : JointLimits or dict, optional
        A :class:`~motionstack.limits.JointLimits` (its position range too) or
        ``{"velocity": [...], "acceleration": [...], "jerk": [...]}`` per joint (SI);
        each joint's bounds are drawn dashed in its colour.
    marks : sequence of float
        Times (s) to mark with vertical lines (phase changes, knots).
    joint_types : sequence of {'revolute', 'prismatic'}, optional
        Show revolute joints in deg and prismatic ones in mm.
    units : str or sequence of str, optional
        Position unit(s) per joint ('deg', 'rad', 'mm', 'm').
    events, cycle_times : optional
        A run's event log and cycle times: targets, cycles and fly-by windows are marked
        (see :func:`motionstack.viz.event_marks`).

    Raises
    ------
    InvalidInput
        Units, labels or limits of the wrong length; unknown joint types or units.
    """
    plt = pyplot()
    dof = samples.dof
    if joint_types is None and units is None:
        display = joint_display(dof, units=unit, scale=1.0 if scale is None else scale, joint_labels=joint_labels)
    else:
        display = joint_display(dof, joint_types=joint_types, units=units, scale=scale, joint_labels=joint_labels)
    colors = joint_colors(dof)
    fig, axes = plt.subplots(4, 1, sharex=True, figsize=(9, 9), layout="constrained")
    values = {"position": samples.q, "velocity": samples.qd, "acceleration": samples.qdd, "jerk": samples.qddd}
    curves = []
    for ax, name in zip(axes, _ROWS, strict=True):
        drawn = draw_joint_panel(ax, samples.t, values[name], display, name,
                                 bounds=limit_bounds(limits, name, dof), colors=colors)
        curves = curves or drawn
        for m in marks:
            ax.axvline(m, color="0.8", lw=0.6, zorder=0)
    extra = draw_event_marks(list(axes), event_marks(events, cycle_times=cycle_times, duration=float(samples.t[-1]) if len(samples) else 0.0))
    axes[-1].set_xlabel("time [s]")
    handles = list(curves)
    return finish_figure(fig, handles + extra, limit_label=None if limits is None else "limit (joint's colour)",
                         title=title)


def plot_motion_profile(
    samples: JointSamples,
    path: str | os.PathLike[str],
    *,
    title: str = "",
    unit: str = "rad",
    scale: float | Sequence[float] | None = None,
    joint_labels: Sequence[str] | None = None,
    limits: Any = None,
    marks: Sequence[float] = (),
    joint_types: Sequence[str] | None = None,
    units: Sequence[str] | str | None = None,
    events: Iterable[Any] = (),
    cycle_times: Sequence[float] = (),
) -> None:
    """Write :func:`motion_profile_figure` to ``path`` (atomic; PNG, SVG, PDF… by suffix).

    Examples
    --------
    >>> import numpy as np, tempfile, os
    >>> from motionstack.joint import point_to_point
    >>> from motionstack.limits import JointLimits
    >>> lim = JointLimits(velocity=[1.0], acceleration=[2.0], jerk=[10.0])
    >>> traj = point_to_point([0.0], [1.0], limits=lim, law="double_s")
    >>> out = os.path.join(tempfile.mkdtemp(), "p.png")
    >>> plot_motion_profile(traj.sample(np.linspace(0, traj.duration, 200)), out, units="deg", limits=lim)
    >>> os.path.getsize(out) > 0
    True
    """
    fig = motion_profile_figure(samples, title=title, unit=unit, scale=scale, joint_labels=joint_labels,
                                limits=limits, marks=marks, joint_types=joint_types, units=units,
                                events=events, cycle_times=cycle_times)
    save_figure(fig, path, dpi=110)
