"""A tool path in 3-D: equal axis scales, start / via / end markers, tool frames; the TCP speed.

Shared by the Cartesian-move figure and the arm animation.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..errors import InvalidInput
from ..validation import FloatArray

__all__ = ["draw_path_3d", "equal_3d_limits", "tcp_speed_and_acceleration"]

_FRAME_COLORS = ("tab:red", "tab:green", "tab:blue")
_FRAME_LENGTH = 0.08  # tool-frame arrows, fraction of the largest extent of the path


def equal_3d_limits(ax: Any, points: FloatArray, *, margin: float = 0.1) -> None:
    """Give ``ax`` (3-D) one scale on x, y and z: a cube around ``points`` (M, 3), m."""
    lo, hi = np.min(points, axis=0), np.max(points, axis=0)
    center = 0.5 * (lo + hi)
    half = 0.5 * float(np.max(hi - lo)) * (1.0 + margin) or 0.05
    ax.set_xlim(center[0] - half, center[0] + half)
    ax.set_ylim(center[1] - half, center[1] + half)
    ax.set_zlim(center[2] - half, center[2] + half)
    ax.set_box_aspect((1.0, 1.0, 1.0))
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")


def draw_path_3d(ax: Any, positions: FloatArray, *, rotations: FloatArray | None = None, frames: int = 12,
                 via: FloatArray | None = None) -> list[Any]:
    """Draw the path (N, 3; m), ``frames`` tool frames and the start / via / end markers.

    Returns the legend artists (path, start, via, end).

    Raises
    ------
    InvalidInput
        Non-finite positions, ``via`` not of shape (k, 3), ``frames`` < 2.
    """
    if not np.all(np.isfinite(positions)):
        raise InvalidInput("`positions` must be finite (m)")
    if int(frames) < 2:
        raise InvalidInput(f"`frames` must be ≥ 2, got {frames!r}")
    (line,) = ax.plot(positions[:, 0], positions[:, 1], positions[:, 2], color="k", lw=1.5, label="tool path")
    span = float(np.max(np.ptp(positions, axis=0))) or 0.1
    points = [positions]
    if rotations is not None:
        length = _FRAME_LENGTH * span
        idx = np.linspace(0, positions.shape[0] - 1, int(frames)).astype(int)
        for color, col in zip(_FRAME_COLORS, range(3), strict=True):
            d = rotations[idx, :, col] * length
            ax.quiver(positions[idx, 0], positions[idx, 1], positions[idx, 2], d[:, 0], d[:, 1], d[:, 2],
                      color=color, lw=1)
        points.append(positions[idx] + length)
        points.append(positions[idx] - length)
    handles = [line]
    start = ax.scatter(*positions[0], color="tab:green", marker="o", s=50, depthshade=False, label="start")
    end = ax.scatter(*positions[-1], color="tab:red", marker="s", s=50, depthshade=False, label="end")
    handles += [start]
    if via is not None:
        via = np.asarray(via, dtype=float).reshape(-1, 3) if np.size(via) else np.zeros((0, 3))
        if not np.all(np.isfinite(via)):
            raise InvalidInput("`via` must be finite points (k, 3), m")
        if via.shape[0]:
            handles.append(ax.scatter(via[:, 0], via[:, 1], via[:, 2], color="tab:orange", marker="D", s=40,
                                      depthshade=False, label="via"))
            points.append(via)
    handles.append(end)
    equal_3d_limits(ax, np.vstack(points))
    return handles


def tcp_speed_and_acceleration(times: FloatArray, positions: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``(t, |ṗ|, s̈)``: TCP speed (m/s) and acceleration along the path (m/s²) from samples.

    Central finite differences on the (possibly non-uniform) ``times``; the acceleration
    along the path is the derivative of the speed (the centripetal part of an arc is not
    what a path-acceleration limit bounds).

    Raises
    ------
    InvalidInput
        ``times`` not strictly increasing or not one per position.
    """
    t = np.asarray(times, dtype=float).reshape(-1)
    if t.shape[0] != positions.shape[0] or t.shape[0] < 3:
        raise InvalidInput(f"`times` needs one entry per position ({positions.shape[0]}, ≥ 3), got {t.shape[0]}")
    if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        raise InvalidInput("`times` must be finite and strictly increasing (s)")
    speed = np.linalg.norm(np.gradient(positions, t, axis=0, edge_order=2), axis=1)
    return t, speed, np.gradient(speed, t, edge_order=2)
