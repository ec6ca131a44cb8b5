"""Benchmark: multi-point interpolation against scipy.interpolate.CubicSpline (same run).

Cases: a spline through 1,000 knots × 7 joints and through 100,000 knots × 1 joint —
build time and sampling rate at 1 kHz (position, velocity, acceleration and jerk, as
``Trajectory.sample`` returns them; scipy needs one call per derivative) — beside
``CubicSpline`` with the same (clamped) ends; and ``min_time_spline`` on 20 knots × 7
joints: solve time and total time against the best uniform time scaling.

Run: ``.venv/bin/python bench/interpolate.py`` (``--quick`` for fewer repeats).
"""

from __future__ import annotations

import argparse
import timeit

import numpy as np
from scipy.interpolate import CubicSpline

from motionstack import JointLimits
from motionstack.joint import interpolate
from motionstack.joint.knots import Knots
from motionstack.joint.spline import cubic_spline
from motionstack.joint.travel_time import min_time_spline

RATE = 1000.0  # Hz


def best(fn, repeat: int) -> float:
    """Best wall time of ``repeat`` runs, s."""
    return min(timeit.repeat(fn, number=1, repeat=repeat))


def spline_case(n: int, dof: int, repeat: int, rng: np.random.Generator) -> None:
    t = np.concatenate([[0.0], np.cumsum(rng.uniform(0.005, 0.015, n - 1))])
    q = np.cumsum(rng.normal(scale=0.01, size=(n, dof)), axis=0)
    grid = np.arange(0.0, t[-1], 1.0 / RATE)
    ours = interpolate(q, method="spline", times=t)
    ref = CubicSpline(t, q, bc_type="clamped")
    s = ours.sample(grid)
    err = max(float(np.max(np.abs(s.q - ref(grid)))), float(np.max(np.abs(s.qd - ref(grid, 1)))))
    b_ours = best(lambda: interpolate(q, method="spline", times=t), repeat)
    b_core = best(lambda: cubic_spline(Knots(t, q), bc="clamped"), repeat)
    b_ref = best(lambda: CubicSpline(t, q, bc_type="clamped"), repeat)
    s_ours = best(lambda: ours.sample(grid), repeat)
    s_ref4 = best(lambda: [ref(grid, k) for k in range(4)], repeat)
    s_ref1 = best(lambda: ref(grid), repeat)
    m = grid.size
    print(f"\nspline through {n:,} knots × {dof} joint(s), {t[-1]:.1f} s, {m:,} samples at 1 kHz "
          f"(max |Δq|, |Δq̇| vs scipy {err:.1e})")
    print(f"  {'':34s}{'ours':>12s}{'scipy':>12s}{'ours/scipy':>12s}")
    print(f"  {'build, interpolate() [ms]':34s}{b_ours * 1e3:12.3f}{b_ref * 1e3:12.3f}{b_ours / b_ref:12.2f}")
    print(f"  {'build, spline core only [ms]':34s}{b_core * 1e3:12.3f}{b_ref * 1e3:12.3f}{b_core / b_ref:12.2f}")
    print(f"  {'sample q,q̇,q̈,q⃛ [ms]':34s}{s_ours * 1e3:12.3f}{s_ref4 * 1e3:12.3f}{s_ours / s_ref4:12.2f}")
    print(f"  {'  rate [Msamples/s]':34s}{m / s_ours / 1e6:12.2f}{m / s_ref4 / 1e6:12.2f}")
    print(f"  {'(scipy q only [ms])':34s}{'':12s}{s_ref1 * 1e3:12.3f}")


def min_time_case(repeat: int, rng: np.random.Generator) -> None:
    q = np.cumsum(rng.normal(scale=0.4, size=(20, 7)), axis=0)
    lim = JointLimits(velocity=np.array([2.0, 2.0, 2.5, 3.0, 3.0, 4.0, 4.0]),
                      acceleration=np.array([5.0, 5.0, 6.0, 8.0, 8.0, 10.0, 10.0]))
    res = min_time_spline(q, lim)
    solve = best(lambda: min_time_spline(q, lim), max(1, repeat // 3))
    peak = res.trajectory.peak
    print("\nmin_time_spline, 20 knots × 7 joints (clamped, zero end velocities)")
    print(f"  solve time                  {solve * 1e3:10.1f} ms ({res.iterations} SLSQP iterations, {res.optimizer_message})")
    print(f"  total time, optimised       {res.duration:10.4f} s")
    print(f"  total time, uniform scaling {res.uniform_duration:10.4f} s  (saved {res.time_saved:.4f} s, "
          f"{100 * res.time_saved / res.uniform_duration:.1f} %)")
    print(f"  peak/limit velocity {np.max(peak['velocity'] / lim.velocity):.6f}, "
          f"acceleration {np.max(peak['acceleration'] / lim.acceleration):.6f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats")
    args = parser.parse_args()
    repeat = 3 if args.quick else 9
    rng = np.random.default_rng(20261213)
    spline_case(1_000, 7, repeat, rng)
    spline_case(100_000, 1, repeat, rng)
    min_time_case(repeat, rng)


if __name__ == "__main__":
    main()
