"""Multi-point joint interpolation: the lecture's worked example with every method.

The example of [Rocco, pp. 65–79] (methods: [Rocco, pp. 63–82], [Niku, §5.5]; theory:
docs/theory/multi-point.md): t = 0, 2, 4, 8, 10 s; q = 10, 20, 0, 30, 40°. Then the same
points timed by velocity/acceleration limits, and the spline's minimum travel time against
the best uniform time scaling.

Run: ``python examples/multipoint_interpolation.py [--out DIR]`` (DIR: write one figure
per method).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from motionstack import JointLimits
from motionstack.joint import METHODS, interpolate
from motionstack.joint.travel_time import min_time_spline

T = [0.0, 2.0, 4.0, 8.0, 10.0]  # s
Q = np.radians([10.0, 20.0, 0.0, 30.0, 40.0])  # rad (the library works in radians)
V_GIVEN = np.radians([0.0, -10.0, 10.0, 3.0, 0.0])  # rad/s, for the piecewise cubic


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, help="folder for one PNG figure per method")
    args = parser.parse_args()

    print("worked example (degrees): t = 0,2,4,8,10 s; q = 10,20,0,30,40")
    print(f"{'method':<18}{'through':>8}{'max off':>9}{'peak v':>9}{'peak a':>9}   knot velocities (°/s)")
    cases = [(m, {}) for m in METHODS] + [("cubic (given v)", {"velocities": V_GIVEN}), ("lspb (exact via)", {"exact_via": True})]
    for label, options in cases:
        method = label.split()[0]
        if method in ("353", "434"):  # start, lift-off, set-down, goal
            traj = interpolate(Q[[0, 1, 3, 4]], method=method, times=[T[0], T[1], T[3], T[4]], **options)
        else:
            traj = interpolate(Q, method=method, times=T, **options)
        peak = traj.peak
        v = np.degrees(traj.knot_velocities[:, 0])
        print(f"{label:<18}{'yes' if traj.passes_through_points else 'near':>8}"
              f"{np.degrees(traj.max_knot_error):9.3f}{np.degrees(peak['velocity'][0]):9.3f}"
              f"{np.degrees(peak['acceleration'][0]):9.3f}   " + " ".join(f"{x:7.3f}" for x in v))
        if args.out:
            from motionstack.viz import plot_interpolation

            args.out.mkdir(parents=True, exist_ok=True)
            name = label.replace(" ", "_").replace("(", "").replace(")", "")
            plot_interpolation(traj, args.out / f"{name}.png", title=label, unit="deg", scale=180 / np.pi)

    lim = JointLimits(velocity=np.radians(30.0), acceleration=np.radians(60.0))
    print("\ntimes from limits (30 °/s, 60 °/s²): duration of each method")
    for method in ("cubic", "spline", "lspb", "tvp"):
        traj = interpolate(Q, method=method, limits=lim)
        peak = traj.peak
        print(f"  {method:<8}{traj.duration:8.3f} s   peak v {np.degrees(peak['velocity'][0]):6.2f} °/s, "
              f"peak a {np.degrees(peak['acceleration'][0]):6.2f} °/s²")
    res = min_time_spline(Q, lim)
    print(f"\nmin_time_spline: {res.duration:.3f} s against {res.uniform_duration:.3f} s with the best "
          f"uniform scaling ({100 * res.time_saved / res.uniform_duration:.1f} % faster)")
    print("  segment durations (s): " + ", ".join(f"{d:.3f}" for d in res.durations))


if __name__ == "__main__":
    main()
