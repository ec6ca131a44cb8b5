"""Kinematic scaling of the four textbook laws ([Rocco, pp. 50–56], worked example p. 56).

A joint moves from 10° to 50° with |q̇| ≤ 30°/s and |q̈| ≤ 80°/s². For each law we find
the smallest duration that meets both limits, say which limit binds, check the peaks of
the scaled motion, and draw the four motions side by side (position, velocity,
acceleration) into ``<out>/kinematic_scaling.png``. This is what ``make demo`` runs.

    python examples/kinematic_scaling.py --out demo-output
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from motionstack import JointLimits
from motionstack.io import atomic_path
from motionstack.joint import point_to_point
from motionstack.timing.scaling import minimum_duration

DEG = math.pi / 180.0
QI, QF = 10.0, 50.0  # degrees
VMAX, AMAX = 30.0, 80.0  # deg/s, deg/s²
LAWS = ("cubic", "quintic", "harmonic", "cycloidal")


def main() -> None:
    parser = argparse.ArgumentParser(description="Kinematic scaling example [Rocco, pp. 50–56]")
    parser.add_argument("--out", default="demo-output", help="folder for the figure")
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    limits = JointLimits(velocity=[VMAX * DEG], acceleration=[AMAX * DEG])
    print(f"h = {QF - QI:g}°, v_max = {VMAX:g}°/s, a_max = {AMAX:g}°/s²\n")
    print(f"{'law':<10} {'T from v':>9} {'T from a':>9} {'T':>7}  {'binds':<12} {'peak v':>8} {'peak a':>8}")
    trajectories = {}
    for law in LAWS:
        scaling = minimum_duration(law, (QF - QI) * DEG, velocity=limits.velocity, acceleration=limits.acceleration)
        traj = point_to_point([QI * DEG], [QF * DEG], limits=limits, law=law)
        trajectories[law] = traj
        peak_v = traj.peak["velocity"][0] / DEG
        peak_a = traj.peak["acceleration"][0] / DEG
        print(
            f"{law:<10} {scaling.by_limit['velocity'][0]:9.3f} {scaling.by_limit['acceleration'][0]:9.3f} "
            f"{traj.duration:7.3f}  {traj.binding.quantity:<12} {peak_v:8.2f} {peak_a:8.2f}"
        )
    figure = out / "kinematic_scaling.png"
    _draw(trajectories, figure)
    print(f"\nfigure: {figure}")


def _draw(trajectories: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 8), constrained_layout=True)
    for law, traj in trajectories.items():
        t = np.linspace(0.0, traj.duration, 801)
        s = traj.sample(t)
        axes[0].plot(t, s.q[:, 0] / DEG, label=f"{law} ({traj.duration:.3f} s)")
        axes[1].plot(t, s.qd[:, 0] / DEG)
        axes[2].plot(t, s.qdd[:, 0] / DEG)
    for ax, lim in zip(axes[1:], (VMAX, AMAX), strict=True):
        ax.axhline(lim, color="0.4", ls="--", lw=0.8)
        ax.axhline(-lim, color="0.4", ls="--", lw=0.8)
    axes[0].set_ylabel("position [deg]")
    axes[1].set_ylabel("velocity [deg/s]")
    axes[2].set_ylabel("acceleration [deg/s²]")
    axes[2].set_xlabel("time [s]")
    axes[0].legend()
    axes[0].set_title("Kinematic scaling: 10° → 50°, |q̇| ≤ 30°/s, |q̈| ≤ 80°/s²")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
