"""A Cartesian move: the 3-D tool path with its frames, the joint profiles and the TCP speed.

Left: the path in space with equal axis scales (a circle looks round), start / via / end
markers and tool frames (x red, y green, z blue) along it. Right: q, q̇, q̈ per joint with
their limits in the joint's colour, then the TCP speed and its acceleration along the path
against the Cartesian limits.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from ..errors import InvalidInput
from ..trajectory import JointSamples
from ..validation import FloatArray
from .display_units import joint_display
from .event_overlay import draw_event_marks, event_marks
from .figure_output import pyplot, save_figure
from .joint_panels import draw_joint_panel, finish_figure, joint_colors, limit_bounds
from .path3d import draw_path_3d, tcp_speed_and_acceleration

__all__ = ["cartesian_move_figure", "plot_cartesian_move"]


def cartesian_move_figure(
    positions: FloatArray,
    rotations: FloatArray,
    joints: JointSamples,
    *,
    title: str = "",
    frames: int = 12,
    joint_scale: float | Sequence[float] | None = None,
    joint_unit: str = "rad",
    via: FloatArray | None = None,
    times: FloatArray | None = None,
    tcp_limits: Any = None,
    joint_limits: Any = None,
    joint_types: Sequence[str] | None = None,
    units: Sequence[str] | str | None = None,
    events: Iterable[Any] = (),
) -> Any:
    """The Cartesian-move figure as a matplotlib ``Figure`` (not saved).

    Parameters
    ----------
    positions : ndarray, shape (N, 3)
        Tool positions along the path, m.
    rotations : ndarray, shape (N, 3, 3)
        Tool orientations there.
    joints : JointSamples
        The joint motion (SI).
    frames : int
        Number of tool frames drawn along the path (≥ 2).
    joint_scale, joint_unit :
        Legacy display of the joints (factor and label); ``joint_types`` / ``units`` decide
        when given.
    via : ndarray, shape (k, 3), optional
        Via points (m), drawn as diamonds; start and end are the first and last positions.
    times : ndarray, shape (N,), optional
        Time of each position (s, the executed clock): adds the TCP speed |ṗ| (m/s) and the
        acceleration along the path (m/s²) panels, computed by finite differences.
    tcp_limits : CartesianLimits, optional
        Anything with ``linear_velocity`` (m/s) and ``linear_acceleration`` (m/s²).
    joint_limits : JointLimits, optional
        Drawn per joint in its colour.
    joint_types, units : optional
        Joint display units (revolute → deg, prismatic → mm).
    events : optional
        Event log: targets and fly-by windows marked on the joint panels.

    Raises
    ------
    InvalidInput
        Shapes that disagree, non-finite positions, ``times`` not increasing.
    """
    plt = pyplot()
    positions = np.asarray(positions, dtype=float)
    rotations = np.asarray(rotations, dtype=float)
    if positions.ndim != 2 or positions.shape[1] != 3 or positions.shape[0] < 2:
        raise InvalidInput(f"`positions` must have shape (N, 3) with N ≥ 2, got {positions.shape}")
    if rotations.shape != (positions.shape[0], 3, 3):
        raise InvalidInput(f"`rotations` must have shape ({positions.shape[0]}, 3, 3), got {rotations.shape}")
    dof = joints.dof
    if joint_types is None and units is None:
        display = joint_display(dof, units=joint_unit, scale=1.0 if joint_scale is None else joint_scale)
    else:
        display = joint_display(dof, joint_types=joint_types, units=units, scale=joint_scale)
    tcp = None if times is None else tcp_speed_and_acceleration(times, positions)
    n_right = 3 + (2 if tcp is not None else 0)
    fig = plt.figure(figsize=(13, 2.1 * n_right + 1.5), layout="constrained")
    grid = fig.add_gridspec(n_right, 2, width_ratios=(1.1, 1.0))
    ax3 = fig.add_subplot(grid[:, 0], projection="3d")
    path_handles = draw_path_3d(ax3, positions, rotations=rotations, frames=frames, via=via)
    ax3.set_title("tool path [m]")
    colors = joint_colors(dof)
    joint_axes, curves = [], []
    for row, (name, values) in enumerate((("position", joints.q), ("velocity", joints.qd), ("acceleration", joints.qdd))):
        ax = fig.add_subplot(grid[row, 1], sharex=joint_axes[0] if joint_axes else None)
        drawn = draw_joint_panel(ax, joints.t, values, display, name, bounds=limit_bounds(joint_limits, name, dof),
                                 colors=colors)
        curves = curves or drawn
        joint_axes.append(ax)
    joint_axes[-1].set_xlabel("time [s]")
    extra = draw_event_marks(joint_axes, event_marks(events))
    handles = list(curves) + path_handles
    if tcp is not None:
        t, speed, along = tcp
        limit_v = getattr(tcp_limits, "linear_velocity", None)
        limit_a = getattr(tcp_limits, "linear_acceleration", None)
        ax_v = fig.add_subplot(grid[3, 1])
        ax_a = fig.add_subplot(grid[4, 1], sharex=ax_v)
        (speed_line,) = ax_v.plot(t, speed, color="k", lw=1.2, label="TCP")
        ax_a.plot(t, along, color="k", lw=1.2)
        ax_v.set_ylabel("TCP speed [m/s]")
        ax_a.set_ylabel("TCP acceleration\nalong the path [m/s²]")
        ax_a.set_xlabel("time [s]")
        if limit_v is not None:
            ax_v.axhline(float(limit_v), color="tab:red", ls="--", lw=0.9, label="_limit TCP speed")
        if limit_a is not None:
            for sign in (1.0, -1.0):
                ax_a.axhline(sign * float(limit_a), color="tab:red", ls="--", lw=0.9, label="_limit TCP acceleration")
        for ax in (ax_v, ax_a):
            ax.grid(True, alpha=0.3)
        handles.append(speed_line)
        if tcp_limits is not None:
            from matplotlib.lines import Line2D

            handles.append(Line2D([], [], color="tab:red", ls="--", lw=0.9, label="TCP limit"))
    return finish_figure(fig, handles + extra,
                         limit_label=None if joint_limits is None else "joint limit (joint's colour)", title=title)


def plot_cartesian_move(
    positions: FloatArray,
    rotations: FloatArray,
    joints: JointSamples,
    path: str | os.PathLike[str],
    *,
    title: str = "",
    frames: int = 12,
    joint_scale: float | Sequence[float] | None = None,
    joint_unit: str = "rad",
    via: FloatArray | None = None,
    times: FloatArray | None = None,
    tcp_limits: Any = None,
    joint_limits: Any = None,
    joint_types: Sequence[str] | None = None,
    units: Sequence[str] | str | None = None,
    events: Iterable[Any] = (),
) -> None:
    """Write :func:`cartesian_move_figure` to ``path`` (atomic; the format follows the suffix).

    Examples
    --------
    ``plot_cartesian_move(ps.position, ps.rotation, result.samples, "move.png", times=ps.t,
    tcp_limits=limits, joint_limits=robot.limits, joint_types=robot.joint_types)``
    """
    fig = cartesian_move_figure(positions, rotations, joints, title=title, frames=frames, joint_scale=joint_scale,
                                joint_unit=joint_unit, via=via, times=times, tcp_limits=tcp_limits,
                                joint_limits=joint_limits, joint_types=joint_types, units=units, events=events)
    save_figure(fig, path, dpi=100)
