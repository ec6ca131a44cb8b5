"""Benchmark: batch point-to-point durations and sampling, beside Ruckig in the same run.

10,000 seeded random 7-DOF rest-to-rest problems (start/target uniform in [−3, 3] rad,
v = 2, a = 5, j = 50 rad/s… per joint). Prints our batch time per problem, Ruckig's
per-call ``calculate`` time, their ratio and the largest duration difference; then random
start states (v0, a0) to rest, and start states to target states (v1, a1) (durations
against Ruckig's, refusals; our batch on all cores and on one, Ruckig on one — it has no
batch API); then the cost per 7-DOF sample of ``sample()`` at 1 kHz beside Ruckig's ``at_time``.

Run: ``make bench`` or ``.venv/bin/python bench/ptp.py [--problems N]``.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from types import ModuleType

import numba
import numpy as np

from motionstack import JointLimits
from motionstack.joint import point_to_point, point_to_point_durations

DOF = 7
V, A, J = 2.0, 5.0, 50.0


def best_of(fn: Callable[[], object], repeat: int = 5) -> float:
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def ruckig_inputs(ruckig: ModuleType, q0: np.ndarray, q1: np.ndarray, v0: np.ndarray, v1: np.ndarray,
                  a0: np.ndarray | None = None, a1: np.ndarray | None = None) -> list:
    inputs = []
    for i in range(q0.shape[0]):
        inp = ruckig.InputParameter(DOF)
        inp.current_position = q0[i].tolist()
        inp.target_position = q1[i].tolist()
        inp.current_velocity = v0[i].tolist()
        inp.target_velocity = v1[i].tolist()
        if a0 is not None:
            inp.current_acceleration = a0[i].tolist()
            inp.target_acceleration = a1[i].tolist()
        inp.max_velocity = [V] * DOF
        inp.max_acceleration = [A] * DOF
        inp.max_jerk = [J] * DOF
        inputs.append(inp)
    return inputs


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=int, default=10_000)
    args = parser.parse_args()
    try:
        import ruckig
    except ImportError:  # pragma: no cover - ruckig is a test dependency
        ruckig = None
        print("ruckig not installed: printing our figures only")

    rng = np.random.default_rng(2026)
    p = args.problems
    q0 = rng.uniform(-3, 3, (p, DOF))
    q1 = rng.uniform(-3, 3, (p, DOF))
    lim = JointLimits(velocity=[V] * DOF, acceleration=[A] * DOF, jerk=[J] * DOF)
    zeros = np.zeros_like(q0)

    print(f"== rest to rest, {p} problems x {DOF} DOF (v={V}, a={A}, j={J})")
    ours_t = best_of(lambda: point_to_point_durations(q0, q1, limits=lim, law="double_s"))
    ours = point_to_point_durations(q0, q1, limits=lim, law="double_s")
    print(f"motionstack batch : {ours_t / p * 1e6:8.3f} us/problem")
    if ruckig is not None:
        otg = ruckig.Ruckig(DOF)
        traj = ruckig.Trajectory(DOF)
        inputs = ruckig_inputs(ruckig, q0, q1, zeros, zeros)

        def run_ruckig() -> np.ndarray:
            out = np.empty(p)
            for i, inp in enumerate(inputs):
                otg.calculate(inp, traj)
                out[i] = traj.duration
            return out

        rk_t = best_of(run_ruckig, repeat=3)
        ref = run_ruckig()
        print(f"ruckig calculate  : {rk_t / p * 1e6:8.3f} us/problem")
        print(f"speed-up          : {rk_t / ours_t:8.1f} x   (goal >= 10 x)")
        print(f"max |dT|          : {np.max(np.abs(ours - ref)):.3e} s (goal <= 1e-6 s)")

    sets = {
        "start state (v0, a0) to rest": (rng.uniform(-V, V, (p, DOF)), rng.uniform(-A, A, (p, DOF)), zeros, zeros),
        "start state to target state (v1, a1)": (rng.uniform(-V, V, (p, DOF)), rng.uniform(-A, A, (p, DOF)),
                                                 rng.uniform(-V, V, (p, DOF)), rng.uniform(-A, A, (p, DOF))),
    }
    for title, (v0, a0, v1, a1) in sets.items():
        print(f"== {title}, {p} problems")
        if ruckig is not None:
            inputs = ruckig_inputs(ruckig, q0, q1, v0, v1, a0, a1)

            def run_ruckig_states(inputs: list = inputs) -> np.ndarray:
                out = np.full(p, np.nan)
                for i, inp in enumerate(inputs):
                    try:
                        if otg.calculate(inp, traj) in (ruckig.Result.Working, ruckig.Result.Finished):
                            out[i] = traj.duration
                    except ruckig.RuckigError:  # Ruckig refuses (target state not reachable)
                        pass
                return out

            rk_vt = best_of(run_ruckig_states, repeat=3)
            ref_v = run_ruckig_states()
            ok = np.isfinite(ref_v)
        else:
            ok = np.ones(p, dtype=bool)
        args = (q0[ok], q1[ok])
        kw = dict(limits=lim, law="double_s", v0=v0[ok], a0=a0[ok], v1=v1[ok], a1=a1[ok])
        threads = numba.get_num_threads()
        numba.set_num_threads(1)
        ours_1 = best_of(lambda: point_to_point_durations(*args, **kw), repeat=5)  # noqa: B023
        numba.set_num_threads(threads)
        ours_vt = best_of(lambda: point_to_point_durations(*args, **kw), repeat=5)  # noqa: B023
        ours_v = point_to_point_durations(*args, **kw)
        print(f"motionstack batch : {ours_vt / ok.sum() * 1e6:8.3f} us/problem on {threads} threads, "
              f"{ours_1 / ok.sum() * 1e6:.3f} on 1 ({ok.sum()} problems Ruckig solves)")
        if ruckig is not None:
            print(f"ruckig calculate  : {rk_vt / p * 1e6:8.3f} us/problem (one thread; no batch API)")
            print(f"speed-up          : {rk_vt / p / (ours_vt / ok.sum()):8.2f} x   (goal >= 3 x); "
                  f"{rk_vt / p / (ours_1 / ok.sum()):.2f} x on one thread")
            print(f"max |dT|          : {np.max(np.abs(ours_v - ref_v[ok])):.3e} s (goal <= 1e-9 s), "
                  f"refused: {int(np.sum(~np.isfinite(ours_v)))}")

    print("== sampling at 1 kHz over a whole trajectory")
    i = int(np.argmax(ours))
    ours_traj = point_to_point(q0[i], q1[i], limits=lim, law="double_s")
    t = np.arange(0.0, ours_traj.duration, 1e-3)
    st = best_of(lambda: ours_traj.sample(t), repeat=20)
    print(f"motionstack sample: {st / t.size * 1e9:8.1f} ns per {DOF}-DOF sample "
          f"({t.size} samples, {ours_traj.sync} synchronised)")
    tt = point_to_point(q0[i], q1[i], limits=lim, law="double_s", sync="time")
    stt = best_of(lambda: tt.sample(t), repeat=20)
    print(f"  (time-synchronised, per-joint profiles: {stt / t.size * 1e9:8.1f} ns/sample)")
    if ruckig is not None:
        otg.calculate(ruckig_inputs(ruckig, q0[i : i + 1], q1[i : i + 1], zeros[:1], zeros[:1])[0], traj)
        at = traj.at_time
        rt = best_of(lambda: [at(x) for x in t.tolist()], repeat=5)
        print(f"ruckig at_time    : {rt / t.size * 1e9:8.1f} ns per sample")
        print(f"speed-up          : {rt / st:8.1f} x   (goal >= 10 x)")


if __name__ == "__main__":
    main()
