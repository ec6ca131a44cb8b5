"""The figure of a time-optimal retiming: ṡ(s) under each constraint's limit curve, torques."""

from __future__ import annotations

import os
from collections.abc import Mapping

import numpy as np
from numpy.typing import ArrayLike

from .figure_output import pyplot, save_figure

__all__ = ["save_retime_figure"]


def save_retime_figure(
    path: str | os.PathLike[str],
    s: ArrayLike,
    sd: ArrayLike,
    curves: Mapping[str, ArrayLike],
    *,
    t: ArrayLike | None = None,
    torque_fraction: ArrayLike | None = None,
    title: str = "",
) -> None:
    """Write the retiming figure to ``path`` (format from the suffix).

    Parameters
    ----------
    s, sd : array_like, shape (N,)
        The grid and the path speed ``ṡ`` (1/s).
    curves : mapping of str to array_like (N,)
        Each constraint's largest admissible ``ṡ`` on the grid (``inf`` where unbounded).
    t, torque_fraction : array_like, optional
        Sample times (s) and ``τ/U`` per joint (signed fraction of the torque limit), shape
        (len(t), dof): a second panel.
    title : str
    """
    plt = pyplot()
    panels = 2 if torque_fraction is not None else 1
    fig, axes = plt.subplots(panels, 1, figsize=(8, 3.2 * panels), squeeze=False)
    ax = axes[0, 0]
    s, sd = np.asarray(s, float), np.asarray(sd, float)
    top = float(np.max(sd)) * 1.6 if sd.size and np.max(sd) > 0 else 1.0
    for name, curve in curves.items():
        c = np.asarray(curve, float)
        ax.plot(s, np.where(np.isfinite(c), np.minimum(c, top * 2), np.nan), lw=1.0, ls="--", label=f"{name} limit")
    ax.plot(s, sd, color="k", lw=1.8, label="ṡ(s), time-optimal")
    ax.set_ylim(0.0, top)
    ax.set_xlabel("s")
    ax.set_ylabel("ṡ (1/s)")
    ax.legend(loc="best", fontsize=8)
    ax.grid(alpha=0.3)
    if title:
        ax.set_title(title)
    if torque_fraction is not None:
        ax2 = axes[1, 0]
        r = np.asarray(torque_fraction, float)
        tt = np.asarray(t, float)
        for j in range(r.shape[1]):
            ax2.plot(tt, r[:, j], lw=1.0, label=f"joint {j + 1}")
        ax2.axhline(1.0, color="r", lw=1.0, ls=":")
        ax2.axhline(-1.0, color="r", lw=1.0, ls=":")
        ax2.set_xlabel("t (s)")
        ax2.set_ylabel("τ / U")
        ax2.legend(loc="best", fontsize=8, ncol=3)
        ax2.grid(alpha=0.3)
    fig.tight_layout()
    save_figure(fig, path)
