"""Benchmark: plan + time + track random parking problems; closed-loop throughput at 1 kHz.

Run:  PYTHONPATH=src python bench/mobile.py [--problems 1000]

Goal: ≥ 10× the simulation throughput of a Python-per-step simulator
(Robotics Toolbox's Bicycle/Unicycle step ≈ 8–11 µs ⇒ ≈ 100 simulated s per wall s at
1 kHz), i.e. ≥ 1000 simulated seconds per wall second.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from motionstack import MotionError
from motionstack.limits import CartesianLimits
from motionstack.mobile import (
    CarLike,
    IOLinearization,
    Perturbation,
    Unicycle,
    plan_trajectory,
    references,
    track,
)


def parking(n: int, seed: int = 0) -> None:
    rng = np.random.default_rng(seed)
    limits = CartesianLimits(linear_velocity=1.0, angular_velocity=1.5)
    ctrl = IOLinearization(offset=0.2, gains=(2.0, 2.0))
    uni = Unicycle()
    ok = failed = 0
    sim_seconds = 0.0
    t_plan = t_track = 0.0
    for k in range(n):
        qi = np.array([*rng.uniform(0, 5, 2), rng.uniform(-np.pi, np.pi)])
        qf = np.array([*rng.uniform(0, 5, 2), rng.uniform(-np.pi, np.pi)])
        try:
            t0 = time.perf_counter()
            traj = plan_trajectory(uni, qi, qf, cartesian=limits, timing="optimal")
            t1 = time.perf_counter()
            res = track(uni, references.from_trajectory(traj), controller=ctrl, duration=traj.duration,
                        perturbation=Perturbation(offset=0.1, seed=k), method="rk4")
            t2 = time.perf_counter()
        except MotionError:
            failed += 1
            continue
        assert np.isfinite(res.final_error)
        ok += 1
        t_plan += t1 - t0
        t_track += t2 - t1
        sim_seconds += traj.duration
    print(f"parking problems: {ok} solved, {failed} rejected (cusp or degenerate), unicycle")
    print(f"  plan + time-optimal timing: {1e3 * t_plan / ok:8.3f} ms/problem")
    print(f"  track (RK4 1 kHz, {sim_seconds / ok:.1f} s simulated on average): {1e3 * t_track / ok:8.3f} ms/problem")
    print(f"  total: {1e3 * (t_plan + t_track) / ok:8.3f} ms/problem")
    car = CarLike(wheelbase=0.3)
    t0 = time.perf_counter()
    done = 0
    for _ in range(n):
        qi = np.array([*rng.uniform(0, 5, 2), rng.uniform(-np.pi, np.pi), 0.0])
        qf = np.array([*rng.uniform(0, 5, 2), rng.uniform(-np.pi, np.pi), 0.0])
        try:
            plan_trajectory(car, qi, qf, cartesian=CartesianLimits(linear_velocity=1.0), steering_velocity=1.5)
            done += 1
        except MotionError:
            pass
    print(f"  car plan (quintic) + uniform timing: {1e3 * (time.perf_counter() - t0) / max(done, 1):8.3f} ms/problem "
          f"({done} of {n} planned)")


def throughput(seconds: float = 200.0) -> None:
    ctrl = IOLinearization(offset=0.2, gains=(2.0, 2.0))
    ref = references.circle()
    car = CarLike(wheelbase=0.5)
    track(car, ref, controller=ctrl, duration=1.0, method="rk4")        # compile / load the cache
    t0 = time.perf_counter()
    res = track(car, ref, controller=ctrl, duration=seconds, perturbation=Perturbation(offset=0.3, noise=0.01, slip=0.02),
                method="rk4")
    wall = time.perf_counter() - t0
    from motionstack.mobile.fast_loop import rk4_loop

    th = np.linspace(0, seconds, int(2 * seconds * 1000) + 1)
    zd, zdd, _ = ref.evaluate(th)
    noise = np.zeros_like(zd)
    q0 = res.state[0]
    t1 = time.perf_counter()
    rk4_loop(1, np.array([0.5, 0.2, 2.0, 2.0]), q0, zd, zdd, noise, 1.0, 1.0, 1e-3, 1.4)
    kernel = time.perf_counter() - t1
    steps = seconds * 1000
    print(f"closed loop, car, RK4 at 1 kHz, {seconds:g} s simulated:")
    print(f"  whole track() call: {seconds / wall:10.0f} simulated s per wall s ({1e6 * wall / steps:.3f} µs/step)")
    print(f"  kernel only:        {seconds / kernel:10.0f} simulated s per wall s ({1e6 * kernel / steps:.3f} µs/step)")
    print("  Python-per-step baseline at 10 µs/step: 100 simulated s per wall s; goal ≥ 1000")
    t2 = time.perf_counter()
    track(car, ref, controller=ctrl, duration=10.0, method="solve_ivp")
    ivp = time.perf_counter() - t2
    print(f"  solve_ivp reference (DOP853, rtol 1e-9): {10.0 / ivp:10.1f} simulated s per wall s")


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--problems", type=int, default=1000)
    args = ap.parse_args()
    parking(args.problems)
    throughput()
