"""The arm following its trajectory: a stick model, the TCP trace and the obstacles, as GIF or MP4.

The kinematics stay with the caller: ``joint_origins(q)`` maps configurations (M, dof) to
the joint origins and the TCP (M, n + 1, 3) in metres — e.g. built from
``Robot.kinematic_chain`` (see ``examples/report_demo.py``). Frames are taken at a uniform
playback rate (``fps`` frames per second of motion, divided by ``speed``), capped at
``max_frames`` by lowering the rate; configurations between samples are interpolated
linearly. GIFs are written with matplotlib's PillowWriter (Pillow ships with matplotlib);
MP4 needs ``ffmpeg`` on the PATH and is refused up front without it.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..io import atomic_path
from ..validation import FloatArray, as_positive_scalar
from .figure_output import pyplot
from .path3d import equal_3d_limits

__all__ = ["AnimationInfo", "animate", "animation_frames", "check_obstacles"]

JointOrigins = Callable[[FloatArray], ArrayLike]
_FORMATS = ("gif", "mp4")


@dataclass(frozen=True, slots=True)
class AnimationInfo:
    """What :func:`animate` wrote: ``path``, ``frames`` (count), ``fps`` and the motion ``duration`` (s)."""

    path: str
    frames: int
    fps: float
    duration: float


def animation_frames(t: ArrayLike, q: ArrayLike, joint_origins: JointOrigins, *, fps: float = 20.0,
                     speed: float = 1.0, max_frames: int = 300) -> tuple[FloatArray, FloatArray, float]:
    """Frame times (M,) s, joint origins at those times (M, n + 1, 3) m, and the frame rate used.

    Shared by the GIF/MP4 animation and the report's interactive 3-D view.

    Raises
    ------
    InvalidInput
        ``t`` not strictly increasing or not one per row of ``q``, non-finite values,
        ``fps``/``speed`` not > 0, ``max_frames`` < 2, or ``joint_origins`` returning a
        wrong shape or non-finite points.
    """
    t = np.asarray(t, dtype=float).reshape(-1)
    q = np.asarray(q, dtype=float)
    if q.ndim != 2 or q.shape[0] != t.size or t.size < 2:
        raise InvalidInput(f"`q` must have shape (N, dof) with N = len(t) ≥ 2, got {q.shape} for {t.size} times")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(q))):
        raise InvalidInput("`t` and `q` must be finite")
    if np.any(np.diff(t) <= 0):
        raise InvalidInput("`t` must be strictly increasing (s)")
    fps = as_positive_scalar("fps", fps)
    speed = as_positive_scalar("speed", speed)
    if int(max_frames) < 2:
        raise InvalidInput(f"`max_frames` must be ≥ 2, got {max_frames!r}")
    duration = float(t[-1] - t[0])
    count = min(int(max_frames), math.floor(duration / speed * fps) + 1)
    count = max(count, 2)
    used_fps = (count - 1) * speed / duration if duration > 0 else fps
    tf = np.linspace(t[0], t[-1], count)
    k = np.clip(np.searchsorted(t, tf, side="right") - 1, 0, t.size - 2)
    w = ((tf - t[k]) / (t[k + 1] - t[k]))[:, None]
    qf = (1.0 - w) * q[k] + w * q[k + 1]
    pts = np.asarray(joint_origins(qf), dtype=float)
    if pts.ndim != 3 or pts.shape[0] != count or pts.shape[2] != 3 or pts.shape[1] < 2:
        raise InvalidInput(f"`joint_origins(q)` must return shape ({count}, n + 1, 3) for {count} configurations, "
                           f"got {pts.shape}")
    if not np.all(np.isfinite(pts)):
        raise InvalidInput("`joint_origins(q)` returned non-finite points")
    return tf, pts, used_fps


def check_obstacles(boxes: ArrayLike | None, spheres: ArrayLike | None) -> tuple[FloatArray, FloatArray]:
    """Boxes (k, 2, 3): min and max corner, m; spheres (k, 4): centre x, y, z and radius, m.

    Raises
    ------
    InvalidInput
        Wrong shapes, non-finite values, a box with min ≥ max on an axis, a radius ≤ 0.
    """
    b = np.zeros((0, 2, 3)) if boxes is None else np.asarray(boxes, dtype=float)
    s = np.zeros((0, 4)) if spheres is None else np.asarray(spheres, dtype=float)
    if b.size == 0:
        b = np.zeros((0, 2, 3))
    if s.size == 0:
        s = np.zeros((0, 4))
    if b.ndim != 3 or b.shape[1:] != (2, 3) or not np.all(np.isfinite(b)):
        raise InvalidInput(f"`boxes` must be finite, shape (k, 2, 3) (min and max corners, m), got {b.shape}")
    bad = np.flatnonzero(np.any(b[:, 0] >= b[:, 1], axis=1))
    if bad.size:
        raise InvalidInput(f"box {bad[0] + 1}: the min corner {b[bad[0], 0].tolist()} must be below the max "
                           f"corner {b[bad[0], 1].tolist()} on every axis")
    if s.ndim != 2 or s.shape[1] != 4 or not np.all(np.isfinite(s)):
        raise InvalidInput(f"`spheres` must be finite, shape (k, 4) (centre x, y, z and radius, m), got {s.shape}")
    bad = np.flatnonzero(s[:, 3] <= 0)
    if bad.size:
        raise InvalidInput(f"sphere {bad[0] + 1}: radius must be > 0 m, got {s[bad[0], 3]!r}")
    return b, s


def box_faces(box: FloatArray) -> list[FloatArray]:
    """The six faces (4 corners each) of an axis-aligned box ``[[min], [max]]``."""
    lo, hi = box
    c = np.array([[lo[0], lo[1], lo[2]], [hi[0], lo[1], lo[2]], [hi[0], hi[1], lo[2]], [lo[0], hi[1], lo[2]],
                  [lo[0], lo[1], hi[2]], [hi[0], lo[1], hi[2]], [hi[0], hi[1], hi[2]], [lo[0], hi[1], hi[2]]])
    quads = ((0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7))
    return [c[list(f)] for f in quads]


def sphere_mesh(sphere: FloatArray, n: int = 12) -> tuple[FloatArray, FloatArray, FloatArray]:
    """x, y, z grids (n, n) of a sphere ``(cx, cy, cz, r)``."""
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, n), np.linspace(0, np.pi, n))
    cx, cy, cz, r = sphere
    return cx + r * np.cos(u) * np.sin(v), cy + r * np.sin(u) * np.sin(v), cz + r * np.cos(v)


def _check_animation_path(path: str | os.PathLike[str]) -> str:
    text = os.fspath(path)
    name = os.path.basename(text)
    fmt = name.rsplit(".", 1)[-1].lower() if "." in name else ""
    if fmt not in _FORMATS:
        raise InvalidInput(f"cannot write an animation as {fmt or 'a file without suffix'!r} ({text!r}) — "
                           "use a .gif or .mp4 file name")
    if fmt == "mp4":
        from matplotlib.animation import FFMpegWriter

        if not FFMpegWriter.isAvailable():
            raise InvalidInput(f"cannot write {text!r}: MP4 needs ffmpeg on the PATH and none was found — "
                               "install ffmpeg or write a .gif")
    return fmt


def animate(
    t: ArrayLike,
    q: ArrayLike,
    joint_origins: JointOrigins,
    path: str | os.PathLike[str],
    *,
    fps: float = 20.0,
    speed: float = 1.0,
    max_frames: int = 300,
    boxes: ArrayLike | None = None,
    spheres: ArrayLike | None = None,
    title: str = "",
    dpi: int = 80,
) -> AnimationInfo:
    """Write the arm following ``q(t)`` as a stick model with its TCP trace to ``path`` (.gif or .mp4).

    Parameters
    ----------
    t : array_like, shape (N,)
        Sample times, s, strictly increasing (e.g. ``result.samples.t``).
    q : array_like, shape (N, dof)
        Joint positions, rad or m (``result.samples.q``).
    joint_origins : callable
        ``joint_origins(q) -> (M, n + 1, 3)``: for configurations (M, dof), the points the
        stick model joins (the joint origins, then the TCP), m. Called once, vectorised.
    path : path-like
        ``.gif`` (Pillow) or ``.mp4`` (needs ffmpeg). Written atomically.
    fps : float
        Frames per second of playback (> 0).
    speed : float
        Playback speed (> 1 plays faster than real time).
    max_frames : int
        Cap on the number of frames; a long motion is shown at a lower frame rate.
    boxes : array_like, shape (k, 2, 3), optional
        Axis-aligned box obstacles: min and max corners, m.
    spheres : array_like, shape (k, 4), optional
        Sphere obstacles: centre and radius, m.
    title : str
        Title above the view; the motion time is shown under it.
    dpi : int
        Resolution (the figure is 6 × 6 in).

    Returns
    -------
    AnimationInfo
        Path, number of frames written, the frame rate, the motion's duration.

    Raises
    ------
    InvalidInput
        A suffix other than .gif/.mp4, MP4 without ffmpeg, a missing folder, malformed
        ``t``/``q``/obstacles or a ``joint_origins`` of the wrong shape (see
        :func:`animation_frames`) — all before any frame is drawn.

    Examples
    --------
    >>> import numpy as np, os, tempfile
    >>> def planar(q):   # two unit links in the x-y plane
    ...     a = np.cumsum(q, axis=1)
    ...     x = np.concatenate([np.zeros((len(q), 1)), np.cumsum(np.cos(a), axis=1)], axis=1)
    ...     y = np.concatenate([np.zeros((len(q), 1)), np.cumsum(np.sin(a), axis=1)], axis=1)
    ...     return np.stack([x, y, np.zeros_like(x)], axis=2)
    >>> t = np.linspace(0.0, 1.0, 101)
    >>> q = np.column_stack([t, -t])
    >>> info = animate(t, q, planar, os.path.join(tempfile.mkdtemp(), "arm.gif"), fps=10)
    >>> info.frames
    11
    """
    fmt = _check_animation_path(path)
    b, s = check_obstacles(boxes, spheres)
    tf, pts, used_fps = animation_frames(t, q, joint_origins, fps=fps, speed=speed, max_frames=max_frames)
    plt = pyplot()
    from matplotlib.animation import FFMpegWriter, FuncAnimation, PillowWriter
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    fig = plt.figure(figsize=(6, 6), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    scene = [pts.reshape(-1, 3)]
    for box in b:
        ax.add_collection3d(Poly3DCollection(box_faces(box), facecolor="tab:gray", alpha=0.25, edgecolor="0.4", lw=0.5))
        scene.append(box)
    for sphere in s:
        ax.plot_wireframe(*sphere_mesh(sphere), color="tab:gray", lw=0.5, alpha=0.6)
        scene.append(sphere[:3] + sphere[3] * np.array([[-1.0, -1, -1], [1, 1, 1]]))
    equal_3d_limits(ax, np.vstack(scene), margin=0.05)
    tcp = pts[:, -1]
    (arm,) = ax.plot(pts[0, :, 0], pts[0, :, 1], pts[0, :, 2], "-o", color="tab:blue", lw=3, ms=5, mfc="white")
    (trace,) = ax.plot(tcp[:1, 0], tcp[:1, 1], tcp[:1, 2], color="tab:red", lw=1.2)
    ax.plot(tcp[:, 0], tcp[:, 1], tcp[:, 2], color="tab:red", lw=0.5, alpha=0.25)  # the whole path, faint
    caption = ax.set_title("")

    def draw(k: int) -> tuple[Any, ...]:
        arm.set_data_3d(pts[k, :, 0], pts[k, :, 1], pts[k, :, 2])
        trace.set_data_3d(tcp[: k + 1, 0], tcp[: k + 1, 1], tcp[: k + 1, 2])
        caption.set_text(f"{title}\nt = {tf[k] - tf[0]:.2f} s" if title else f"t = {tf[k] - tf[0]:.2f} s")
        return arm, trace, caption

    anim = FuncAnimation(fig, draw, frames=len(tf), blit=False)
    writer = PillowWriter(fps=used_fps) if fmt == "gif" else FFMpegWriter(fps=used_fps)
    try:
        with atomic_path(path) as tmp:
            anim.save(tmp, writer=writer, dpi=dpi)
    finally:
        plt.close(fig)
    return AnimationInfo(os.fspath(path), len(tf), float(used_fps), float(tf[-1] - tf[0]))
