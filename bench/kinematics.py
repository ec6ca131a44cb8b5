"""Benchmark: forward/inverse kinematics and inverse dynamics of motionstack.robot.

Run ``python bench/kinematics.py`` (``--quick`` for a short run). Prints rates for
N = 10,000 configurations: vectorised FK and Jacobians (puma560, ur5) against a per-sample
pinocchio loop; closed-form IK in batch (all branches) and per pose; numeric IK median time
per solve (ur5, 7-DOF arm7) to 1e-9 m / 1e-9 rad, single and batched (compiled with numba;
serial and threaded batch) against its goals (``GOAL_*`` below), and the numba compile time
of the first call with and without the on-disk cache; inverse dynamics samples per second. Where
Robotics Toolbox for Python imports (``roboticstoolbox``), its ``ikine_a``, ``ikine_LM``
(C++) and ``rne`` are timed in the same run.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pinocchio as pin

from motionstack.robot import load_robot
from motionstack.robot.compiled_kinematics import fk_jacobian, lm_batch
from motionstack.robot.numeric_ik import IKModel
from motionstack.spatial import pose_distance

#: Goals for numeric IK at compiled speed: median µs per solve from a random seed and from a
#: seed within ~0.1 rad, and poses per second of the batch from near seeds.
GOAL_RANDOM_US, GOAL_NEAR_US, GOAL_BATCH_RATE = 40.0, 10.0, 50_000.0


def rate(fn, n_items: int, repeat: int = 3) -> tuple[float, float]:
    """Best-of-``repeat`` wall time (s) of ``fn()`` and items per second."""
    best = min(_time(fn) for _ in range(repeat))
    return best, n_items / best


def _time(fn) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def cpu_rate(fn, n_items: int, repeat: int = 7) -> float:
    """Items per CPU-second of this process (best of ``repeat``): insensitive to the time
    slices a loaded machine takes away, unlike the wall-clock :func:`rate`."""
    best = math.inf
    for _ in range(repeat):
        c0 = time.process_time()
        fn()
        best = min(best, time.process_time() - c0)
    return n_items / max(best, 1e-9)


def random_q(robot, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.uniform(robot.limits.position_min, robot.limits.position_max, (n, robot.dof))


def line(label: str, value: str) -> None:
    print(f"  {label:<58s} {value}")


def bench_fk(N: int) -> None:
    print(f"Forward kinematics and Jacobians, N = {N:,} configurations")
    for name in ("puma560", "ur5"):
        r = load_robot(name)
        Q = random_q(r, N, seed=1)
        t, rps = rate(lambda r=r, Q=Q: r.fk(Q), N)
        line(f"{name} fk (vectorised numpy)", f"{rps / 1e6:6.2f} M/s  ({t * 1e3:.1f} ms)")
        t, rps = rate(lambda r=r, Q=Q: r.jacobian(Q), N)
        line(f"{name} jacobian (vectorised numpy)", f"{rps / 1e6:6.2f} M/s  ({t * 1e3:.1f} ms)")
        model = r.pinocchio_model
        data = model.createData()
        fid = model.getFrameId("tcp")

        def pin_loop(model=model, data=data, fid=fid, Q=Q):
            out = np.empty((Q.shape[0], 4, 4))
            for k in range(Q.shape[0]):
                pin.framesForwardKinematics(model, data, Q[k])
                out[k] = data.oMf[fid].homogeneous
            return out

        t, rps = rate(pin_loop, N, repeat=1)
        line(f"{name} fk (pinocchio, Python loop per sample)", f"{rps / 1e6:6.2f} M/s  ({t * 1e3:.1f} ms)")
        m = IKModel.from_robot(r)
        fk_jacobian(m.between, m.revolute, Q[:2])
        t, rps = rate(lambda m=m, Q=Q: fk_jacobian(m.between, m.revolute, Q), N)
        line(f"{name} fk + jacobian (numba kernel, one call)", f"{rps / 1e6:6.2f} M/s  ({t * 1e3:.1f} ms)")


def bench_ik_closed(N: int, rtb) -> None:
    print(f"Closed-form IK, N = {N:,} poses (every branch)")
    for name in ("puma560", "ur5"):
        r = load_robot(name)
        T = r.fk(random_q(r, N, seed=2))
        t, rps = rate(lambda r=r, T=T: r.ik_batch(T), N)
        b = r.ik_batch(T)
        line(f"{name} ik_batch: poses/s (x{len(b.configs)} branches)", f"{rps:10,.0f}  ({t * 1e3:.1f} ms)")
        per = [_time(lambda r=r, Tk=T[k]: r.ik(Tk)) for k in range(min(N, 2000))]
        line(f"{name} ik (one pose, list of IKSolution), median", f"{statistics.median(per) * 1e6:8.1f} µs")
    if rtb is not None:
        puma = rtb.models.DH.Puma560()
        ours = load_robot("puma560")
        T = ours.fk(random_q(ours, 500, seed=3))
        from spatialmath import SE3

        poses = [SE3(Tk, check=False) for Tk in T]
        per = [_time(lambda p=p: puma.ikine_a(p)) for p in poses]
        line("Robotics Toolbox Puma560.ikine_a (one config), median", f"{statistics.median(per) * 1e6:8.1f} µs")


def bench_ik_numeric(n: int, rtb) -> None:
    print(f"Numeric IK to 1e-9 m / 1e-9 rad, {n} random reachable poses (compiled, numba)")
    goals = []
    for name in ("ur5", "arm7"):
        r = load_robot(name)
        Q = random_q(r, n, seed=4)
        T = r.fk(Q)
        seeds = random_q(r, n, seed=5)
        near = np.clip(Q + np.random.default_rng(6).normal(0, 0.1, Q.shape), r.limits.position_min, r.limits.position_max)
        r.ik_numeric(T[0], seeds[0])                # load the compiled kernels
        for label, S, goal in (("random seed", seeds, GOAL_RANDOM_US), ("seed within ~0.1 rad", near, GOAL_NEAR_US)):
            times, results = [], []
            for k in range(n):                      # back to back, as a path follower calls it
                t0 = time.perf_counter()
                res = r.ik_numeric(T[k], S[k])
                times.append(time.perf_counter() - t0)
                results.append(res)
            checked = []
            ok, err = 0, 0.0
            for k in range(n):                      # each solve followed by its check
                t0 = time.perf_counter()
                res = r.ik_numeric(T[k], S[k])
                checked.append(time.perf_counter() - t0)
                if res.status.value == "converged":
                    ok += 1
                    err = max(err, float(pose_distance(r.fk(res.q), T[k])[0]))
            iters = [res.iterations for res in results]
            restarts = [res.restarts for res in results]
            median = statistics.median(times) * 1e6
            line(f"{name} ik_numeric, {label}: median per solve",
                 f"{median:8.1f} µs  (success {ok / n:.1%}, max err {err:.1e} m, "
                 f"median {statistics.median(iters):g} iterations, {statistics.mean(restarts):.2f} restarts/solve)")
            line(f"{name} ik_numeric, {label}: same, each solve followed by its fk check",
                 f"{statistics.median(checked) * 1e6:8.1f} µs  (caches shared with numpy between solves)")
            goals.append((f"{name} {label}: median ≤ {goal:g} µs, 100 % success", median <= goal and ok == n))
            r.ik_numeric_batch(T[:2], S[:2])
            t, _ = rate(lambda r=r, T=T, S=S: r.ik_numeric_batch(T, S), n, repeat=7)
            cpu = cpu_rate(lambda r=r, T=T, S=S: r.ik_numeric_batch(T, S), n)
            b = r.ik_numeric_batch(T, S)
            line(f"{name} ik_numeric_batch, {label}: time per pose",
                 f"{t / n * 1e6:8.1f} µs  ({n / t:9,.0f} poses/s wall, {cpu:9,.0f} per CPU-s, "
                 f"success {b.success_rate:.1%})")
            if S is near:
                goals.append((f"{name} batch from near seeds ≥ {GOAL_BATCH_RATE:,.0f} poses/s (wall)", n / t >= GOAL_BATCH_RATE))
        m = IKModel.from_robot(r)
        big = 20 * n
        Qb = random_q(r, big, seed=11)
        Tb = r.fk(Qb)
        Sb = np.clip(Qb + np.random.default_rng(12).normal(0, 0.1, Qb.shape), m.lower, m.upper)
        for threads in (False, True):
            def run(m=m, Tb=Tb, Sb=Sb, threads=threads):
                return lm_batch(m.between, m.revolute, m.bounds, Tb, Sb, True, 1e-9, 1e-9, 30, 40, 0, parallel=threads)
            run()
            _, rps = rate(run, big)
            line(f"{name} batch kernel, {big:,} poses near seeds, {'numba threads' if threads else 'one thread'}",
                 f"{rps:10,.0f} poses/s wall" + ("" if threads else f", {cpu_rate(run, big, 3):9,.0f} per CPU-s"))
    for text, met in goals:
        line(f"goal: {text}", "met" if met else "NOT met")
    if rtb is not None:

        for label, model in (("UR5", rtb.models.DH.UR5()), ("Panda (7-DOF)", rtb.models.Panda())):
            ets = model.ets()                       # the C++ solver, called without conversions
            rng = np.random.default_rng(7)
            qlim = np.asarray(model.qlim)
            poses = [model.fkine(q).A for q in rng.uniform(qlim[0], qlim[1], (n, model.n))]
            for tol_label, kw in (("default tol", {}), ("tol 1e-18", {"tol": 1e-18, "ilimit": 100})):
                times, ok, err = [], 0, 0.0
                for Tp in poses:
                    t0 = time.perf_counter()
                    sol = ets.ik_LM(Tp, **kw)
                    times.append(time.perf_counter() - t0)
                    if sol.success:
                        ok += 1
                        err = max(err, float(np.linalg.norm(model.fkine(sol.q).A[:3, 3] - Tp[:3, 3])))
                line(f"Robotics Toolbox {label} ets.ik_LM (C++), {tol_label}: median",
                     f"{statistics.median(times) * 1e6:8.0f} µs  (success {ok / n:.1%}, max err {err:.1e} m)")


_FIRST_CALL = """
import time, numpy as np
t0 = time.perf_counter()
from motionstack.robot import load_robot
r = load_robot("ur5"); T = r.fk(np.full(6, 0.3))
t1 = time.perf_counter(); r.ik_numeric(T, np.zeros(6)); t2 = time.perf_counter()
r.ik_numeric_batch(np.stack([T] * 300), np.zeros(6)); t3 = time.perf_counter()
print(t1 - t0, t2 - t1, t3 - t2)
"""


def bench_compile() -> None:
    """First-call times in fresh interpreters: an empty numba cache, then a warm one."""
    print("Numba compile time of the numeric IK kernels (first call, fresh interpreter)")
    src = str(Path(__file__).resolve().parents[1] / "src")
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "NUMBA_CACHE_DIR": cache,
               "PYTHONPATH": src + os.pathsep + os.environ.get("PYTHONPATH", "")}
        for label in ("empty cache (compiles)", "warm cache (loads)"):
            out = subprocess.run([sys.executable, "-c", _FIRST_CALL], env=env, capture_output=True,
                                 text=True, check=True).stdout.split()
            imp, one, batch = map(float, out)
            line(f"{label}: ik_numeric / ik_numeric_batch first call",
                 f"{one:6.2f} s / {batch:5.2f} s  (import motionstack.robot + load: {imp:.2f} s)")


def bench_dynamics(N: int, rtb) -> None:
    print(f"Inverse dynamics, N = {N:,} samples")
    rng = np.random.default_rng(8)
    for name in ("puma560", "ur5", "arm7"):
        r = load_robot(name)
        Q = random_q(r, N, seed=9)
        V, A = rng.normal(size=(2, N, r.dof))
        t, rps = rate(lambda r=r, Q=Q, V=V, A=A: r.inverse_dynamics(Q, V, A), N)
        line(f"{name} inverse_dynamics (pinocchio RNEA per sample)", f"{rps:10,.0f} samples/s")
    if rtb is not None:
        puma = rtb.models.DH.Puma560().nofriction(coulomb=True, viscous=True)
        ours = load_robot("puma560")
        Q = random_q(ours, 2000, seed=10)
        V, A = rng.normal(size=(2, 2000, 6))
        puma.gravity = [0.0, 0.0, -9.80665]
        t, rps = rate(lambda: puma.rne(Q, V, A), 2000, repeat=1)
        tau_rtb = np.asarray(puma.rne(Q[:50], V[:50], A[:50]))
        tau = ours.inverse_dynamics(Q[:50], V[:50], A[:50])
        line("Robotics Toolbox Puma560.rne (no Coulomb/viscous friction)", f"{rps:10,.0f} samples/s  (max |Δτ| vs ours {np.abs(tau - tau_rtb).max():.1e} N·m)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer samples (a smoke run)")
    args = parser.parse_args()
    N = 1000 if args.quick else 10_000
    n_numeric = 50 if args.quick else 300
    try:
        import roboticstoolbox as rtb
    except ImportError:
        rtb = None
    print("Robotics Toolbox for Python:", "found, compared below" if rtb is not None else "not installed (comparison skipped)")
    bench_fk(N)
    bench_ik_closed(N, rtb)
    bench_ik_numeric(n_numeric, rtb)
    bench_compile()
    bench_dynamics(N, rtb)


if __name__ == "__main__":
    main()
