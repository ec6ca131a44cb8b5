"""Figures of pose-trajectory optimisation and template fitting (matplotlib, loaded lazily).

The functions take result objects duck-typed (``coefficients``, ``extra``, ``transform``)
so ``viz`` keeps to its layer (it imports only ``io``).
"""

from __future__ import annotations

import os

import numpy as np

from .figure_output import pyplot, save_figure

__all__ = ["plot_planar_example", "plot_pose_optimization", "plot_template_fit"]


def plot_planar_example(result: object, path: str | os.PathLike[str]) -> None:
    """The optimised end-point path, the straight line and the source's published path (if present)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4))
    u = np.linspace(0.0, 1.0, 300)
    c = result.coefficients  # type: ignore[attr-defined]
    ax.plot(np.polynomial.polynomial.polyval(u, c["x"]), np.polynomial.polynomial.polyval(u, c["y"]),
            label=f"optimum F = {result.objective:.5g}")  # type: ignore[attr-defined]
    ax.plot([-0.4, 0.4], [0.2, 0.2], "--", label=f"straight line F = {result.baseline:.5g}")  # type: ignore[attr-defined]
    pub = result.extra.get("published")  # type: ignore[attr-defined]
    if pub is not None:
        from_seed = getattr(pub, "objective", None)
        a = [-0.4000, 0.7903, -0.0022, 0.1673, -0.2364, 0.07275, -0.0083]
        b = [0.2000, 0.2770, -0.2544, 0.0483, -0.2511, 0.1826, -0.0023]
        ax.plot(np.polynomial.polynomial.polyval(u, a), np.polynomial.polynomial.polyval(u, b), ":",
                label=f"published Table 1 (ends short) F = {from_seed:.5g}")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal")
    ax.legend(fontsize=8)
    ax.set_title("planar 3R, [ZhaChen, §5.2] Example 1")
    save_figure(fig, path)


def plot_pose_optimization(result: object, path: str | os.PathLike[str], *, title: str = "") -> None:
    """Tool-point path (x–y and x–z) and joint positions of an optimised pose trajectory."""
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    traj = result.trajectory  # type: ignore[attr-defined]
    s = traj.sample(np.linspace(0.0, traj.duration, 300))
    axes[0].plot(s.position[:, 0], s.position[:, 1], label="x–y")
    axes[0].plot(s.position[:, 0], s.position[:, 2], label="x–z")
    axes[0].set_xlabel("x (m)")
    axes[0].legend(fontsize=8)
    t, q = result.extra["t"], result.extra["q"]  # type: ignore[attr-defined]
    for j in range(q.shape[1]):
        axes[1].plot(t, q[:, j], label=f"joint {j + 1}")
    axes[1].set_xlabel("t (s)")
    axes[1].set_ylabel("q (rad)")
    axes[1].legend(fontsize=7)
    fig.suptitle(title or "pose-trajectory optimisation")
    save_figure(fig, path)


def plot_template_fit(template: np.ndarray, measurements: np.ndarray, fit: object, path: str | os.PathLike[str]) -> None:
    """Template, fitted template and measurement points."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 5))
    ax.plot(template[:, 0], template[:, 1], "--", label="template")
    moved = fit.transform(template)  # type: ignore[attr-defined]
    ax.plot(moved[:, 0], moved[:, 1], label="fitted")
    ax.plot(measurements[:, 0], measurements[:, 1], "o", label="measured")
    ax.set_aspect("equal")
    ax.legend(fontsize=8)
    ax.set_title("optimal template fit")
    save_figure(fig, path)
