"""Benchmark: how close ``through_waypoints`` is to the time-optimal motion, and what it costs.

Seeded random 7-DOF problems of two families (per-joint limits drawn at random):

* ``random`` — 4 waypoints uniform in [−1.5, 1.5] rad: most joints reverse at most
  waypoints (pass states matter little, the choice of where to stop matters);
* ``path`` — 6 waypoints on a smooth random curve (sums of sines): most joints keep
  their direction (pass velocities matter a lot).

For each problem: our plan (free pass velocities and accelerations), the same with zero
pass accelerations, the stop-at-every-waypoint plan, a **reference** optimum — the best
of a much more expensive global search (scipy differential evolution on the exact total
time over every pass state, polished by our local search, plus random-restart local
searches) and ours — and the lower bound of :func:`waypoint_lower_bound` (valid for every
motion within the limits). Prints the gaps (%), how often the expensive search beat us,
and the time per plan (optimiser alone, and the whole ``through_waypoints`` call with its
trajectory construction and verification).

Run: ``.venv/bin/python bench/waypoints.py [--problems N] [--de-iter K] [--restarts R]``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from scipy.optimize import differential_evolution

from motionstack import JointLimits
from motionstack.joint import through_waypoints, waypoint_lower_bound
from motionstack.joint.pass_states import PassStateSpace, optimise_pass_states, total_durations

DOF = 7


def random_problem(rng: np.random.Generator, family: str) -> tuple[np.ndarray, JointLimits]:
    lim = JointLimits(velocity=rng.uniform(1.0, 3.0, DOF), acceleration=rng.uniform(3.0, 10.0, DOF),
                      jerk=rng.uniform(20.0, 100.0, DOF))
    if family == "random":
        return rng.uniform(-1.5, 1.5, (6, DOF)), lim
    s = np.linspace(0.0, 1.0, 8)[:, None]
    amp, freq, phase = rng.uniform(0.3, 1.5, DOF), rng.uniform(0.2, 0.9, DOF), rng.uniform(0, 2 * np.pi, DOF)
    return amp * np.sin(2 * np.pi * freq * s + phase), lim


def space_of(points: np.ndarray, lim: JointLimits, *, zero_acc: bool = False) -> PassStateSpace:
    w = points.shape[0] - 2
    z = np.zeros(DOF)
    acc = np.zeros((w, DOF)) if zero_acc else np.full((w, DOF), np.nan)
    return PassStateSpace(np.diff(points, axis=0), (z, z), (z, z), np.full((w, DOF), np.nan), acc,
                          lim.velocity, lim.acceleration, lim.jerk)


def reference(space: PassStateSpace, rng: np.random.Generator, de_iter: int, restarts: int) -> tuple[float, float]:
    """(reference total, DE-alone total): DE polished by our local search, random restarts."""
    shape = space.shape

    def f(x: np.ndarray) -> np.ndarray:
        x = np.atleast_2d(x.T) if x.ndim > 1 else x[None]
        return total_durations(space, x.reshape((-1,) + shape))

    n = int(np.prod(shape))
    de = differential_evolution(f, [(-1.0, 1.0)] * n, vectorized=True, updating="deferred", seed=rng,
                                maxiter=de_iter, popsize=15, tol=1e-12, polish=False)
    best = float(de.fun)
    _, polished = optimise_pass_states(space, starts=de.x.reshape((1,) + shape))
    best = min(best, polished)
    for _ in range(restarts):
        _, t = optimise_pass_states(space, starts=rng.uniform(-1.0, 1.0, (1,) + shape))
        best = min(best, t)
    return best, float(de.fun)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=int, default=6, help="problems per family")
    parser.add_argument("--de-iter", type=int, default=120, help="differential-evolution generations")
    parser.add_argument("--restarts", type=int, default=10, help="random-restart local searches")
    args = parser.parse_args()
    rng = np.random.default_rng(16)
    warm = random_problem(rng, "random")
    through_waypoints(warm[0][0], warm[0][1:-1], warm[0][-1], limits=warm[1])  # compile the kernels
    print(f"{'family':8s} {'gap ref %':>18s} {'beaten':>7s} {'DE alone %':>11s} {'gap LB %':>16s} "
          f"{'a=0 %':>7s} {'stop %':>7s} {'opt ms':>7s} {'plan ms':>8s}")
    for family in ("random", "path"):
        rows = []
        for _ in range(args.problems):
            pts, lim = random_problem(rng, family)
            space = space_of(pts, lim)
            t0 = time.perf_counter()
            _, ours = optimise_pass_states(space)
            t_opt = time.perf_counter() - t0
            t0 = time.perf_counter()
            m = through_waypoints(pts[0], pts[1:-1], pts[-1], limits=lim)
            t_plan = time.perf_counter() - t0
            _, zero_acc = optimise_pass_states(space_of(pts, lim, zero_acc=True))
            stop = float(total_durations(space, np.zeros((1,) + space.shape))[0])
            ref, de_alone = reference(space, rng, args.de_iter, args.restarts)
            lb = waypoint_lower_bound(pts[0], pts[1:-1], pts[-1], limits=lim)
            ref = min(ref, ours)
            rows.append((ours / ref - 1, ref < ours * (1 - 1e-9), de_alone / ours - 1, ours / lb - 1,
                         zero_acc / ours - 1, stop / ours - 1, t_opt, t_plan, m.duration / ours - 1))
        r = np.array(rows, dtype=np.float64)
        print(f"{family:8s} {100 * r[:, 0].mean():8.4f} / {100 * r[:, 0].max():7.4f} {int(r[:, 1].sum()):4d}/{len(r):<2d}"
              f" {100 * r[:, 2].mean():+11.3f} {100 * r[:, 3].mean():7.2f} / {100 * r[:, 3].max():6.2f}"
              f" {100 * r[:, 4].mean():+7.2f} {100 * r[:, 5].mean():+7.2f} {1e3 * r[:, 6].mean():7.1f}"
              f" {1e3 * r[:, 7].mean():8.1f}")
        print(f"{'':8s} built plans slower than the optimised pass states (profile-construction repairs): "
              f"{int((r[:, 8] > 1e-9).sum())}/{len(r)}, mean {100 * r[:, 8].mean():.3f} %")
    print("gap ref: ours above the reference optimum (mean / max); beaten: problems where the expensive search "
          "found a shorter motion; DE alone: differential evolution's result against ours (+ = slower than ours); "
          "gap LB: ours above the lower bound (mean / max; the bound relaxes jerk, so not tight); a=0: zero pass "
          "accelerations against free; stop: rest at every waypoint against ours; opt ms: the pass-state search; "
          "plan ms: the whole through_waypoints call (search + trajectory + verification).")


if __name__ == "__main__":
    main()
