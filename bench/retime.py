"""Benchmark: time-optimal retiming of UR5 spline paths, side by side with TOPP-RA.

UR5 URDF from example-robot-data (``Robot.from_urdf(..., tip="tool0")``), not-a-knot cubic
spline through 5 random waypoints at s = 0, .25, .5, .75, 1 (seeded), and

(a) velocity (URDF limits) + acceleration box (10 rad/s²) at N = 100 and 1000 grid intervals;
(b) velocity + torque (URDF effort limits) at N = 100 and 1000.

For each: our solve time (median of repeats) with and without the 1 ms verification, toppra's
(``ParametrizeConstAccel``, its own constant-acceleration law), both durations, and both
trajectories' worst ratio to a limit on 0.2 ms samples (> 1 is a violation).

Run: ``PYTHONPATH=src python bench/retime.py [--seeds 5] [--repeat 7]``
"""

from __future__ import annotations

import argparse
import glob
import os
import statistics
import time

import numpy as np
import pinocchio as pin
import toppra as ta
import toppra.algorithm as algo
import toppra.constraint as constraint
from scipy.interpolate import CubicSpline

from motionstack import JointLimits
from motionstack.dynamics import time_optimal
from motionstack.limits import JointDerivativeConstraint, JointTorqueConstraint, evaluate
from motionstack.robot import Robot


def ur5_urdf() -> str:
    import cmeel  # example-robot-data ships through cmeel

    roots = [os.path.join(os.path.dirname(cmeel.__file__), "..", "cmeel.prefix", "share", "example-robot-data")]
    roots += glob.glob(os.path.join(os.path.dirname(pin.__file__), "..", "..", "..", "..", "share", "example-robot-data"))
    for root in roots:
        hit = glob.glob(os.path.join(root, "robots", "ur_description", "urdf", "ur5_robot.urdf"))
        if hit:
            return os.path.abspath(hit[0])
    raise SystemExit("ur5_robot.urdf not found in example-robot-data")


class _Samples:
    def __init__(self, t, q, qd, qdd):
        self.t, self.q, self.qd, self.qdd = t, q, qd, qdd
        self.qddd = np.zeros_like(q)


def worst_ratio(cons, t, q, qd, qdd) -> float:
    return evaluate(cons, _Samples(t, q, qd, qdd)).worst


def median_time(fn, repeat: int) -> tuple[float, object]:
    out, times = None, []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times) * 1e3, out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    ta.setup_logging("WARNING")
    path_urdf = ur5_urdf()
    robot = Robot.from_urdf(path_urdf, tip="tool0")
    model = pin.buildModelFromUrdf(path_urdf)          # toppra's dynamics: pinocchio's own URDF model
    data = model.createData()
    vlim = np.asarray(robot.limits.velocity)
    tlim = np.asarray(robot.limits.torque)
    alim = np.full(6, 10.0)
    q_test = np.random.default_rng(0).uniform(-1, 1, (3, 6))
    diff = max(np.abs(robot.inverse_dynamics(q, q, q) - pin.rnea(model, data, q, q, q)).max() for q in q_test)
    print(f"UR5 from {path_urdf}\n  our model vs pinocchio's URDF model: max |Δτ| = {diff:.2e} N·m")

    def inv_dyn(q, v, a):
        return pin.rnea(model, data, np.asarray(q, float), np.asarray(v, float), np.asarray(a, float))

    cases = [("vel+acc", 100), ("vel+acc", 1000), ("vel+torque", 100), ("vel+torque", 1000)]
    rows = []
    for seed in range(args.seeds):
        rng = np.random.default_rng(seed)
        ss = np.array([0.0, 0.25, 0.5, 0.75, 1.0])
        wp = rng.uniform(-np.pi, np.pi, (5, 6)) * 0.5
        cs = CubicSpline(ss, wp)                      # not-a-knot (scipy's default)
        tp_path = ta.SplineInterpolator(ss, wp)       # also not-a-knot
        for kind, N in cases:
            if kind == "vel+acc":
                lim = JointLimits(velocity=vlim, acceleration=alim)
                cons = (JointDerivativeConstraint("velocity", vlim), JointDerivativeConstraint("acceleration", alim))

                def tp_cons():
                    return [constraint.JointVelocityConstraint(np.c_[-vlim, vlim]),
                            constraint.JointAccelerationConstraint(np.c_[-alim, alim])]
            else:
                lim = JointLimits(velocity=vlim, torque=tlim)
                cons = (JointDerivativeConstraint("velocity", vlim), JointTorqueConstraint(robot, tlim))

                def tp_cons():
                    return [constraint.JointVelocityConstraint(np.c_[-vlim, vlim]),
                            constraint.JointTorqueConstraint(inv_dyn, np.c_[-tlim, tlim], np.zeros(6))]

            def ours(verify=True, cs=cs, lim=lim, N=N):
                return time_optimal(cs, lim, robot=robot, grid=N, verify_period=1e-3 if verify else 0.1)

            def theirs(tp_cons=tp_cons, tp_path=tp_path, N=N):
                inst = algo.TOPPRA(tp_cons(), tp_path, gridpoints=np.linspace(0, 1, N + 1),
                                   parametrizer="ParametrizeConstAccel")
                return inst.compute_trajectory()

            ours()                                     # warm (numba cache load)
            t_ours, res = median_time(ours, args.repeat)
            t_ours_nv, _ = median_time(lambda: ours(False), args.repeat)
            t_theirs, jnt = median_time(theirs, args.repeat)
            t = np.linspace(0, res.duration, int(res.duration / 2e-4) + 2)
            smp = res.trajectory.sample(t)
            w_ours = worst_ratio(cons, t, smp.q, smp.qd, smp.qdd)
            tt = np.linspace(0, jnt.duration, int(jnt.duration / 2e-4) + 2)
            w_theirs = worst_ratio(cons, tt, jnt(tt), jnt(tt, 1), jnt(tt, 2))
            rows.append((seed, kind, N, t_ours, t_ours_nv, t_theirs, res.duration, jnt.duration, w_ours, w_theirs,
                         res.repairs))
    print(f"\n{'seed':>4} {'case':>10} {'N':>5} | {'ours ms':>8} {'(no 1ms)':>8} {'toppra ms':>9} {'ratio':>6} | "
          f"{'ours T s':>9} {'toppra T s':>10} {'ΔT %':>7} | {'worst ours':>10} {'worst toppra':>12} rep")
    for seed, kind, N, to, tnv, tt_, do, dt_, wo, wt, rep in rows:
        print(f"{seed:>4} {kind:>10} {N:>5} | {to:8.2f} {tnv:8.2f} {tt_:9.2f} {to / tt_:6.2f} | {do:9.5f} {dt_:10.5f} "
              f"{(do / dt_ - 1) * 100:+7.3f} | {wo:10.7f} {wt:12.7f} {rep:>3}")
    print("\nmedians over seeds:")
    for kind, N in cases:
        sel = [r for r in rows if r[1] == kind and r[2] == N]
        med = [statistics.median(r[i] for r in sel) for i in (3, 4, 5)]
        dd = statistics.median((r[6] / r[7] - 1) * 100 for r in sel)
        print(f"  {kind:>10} N={N:<5} ours {med[0]:6.2f} ms (solve only {med[1]:6.2f}), toppra {med[2]:6.2f} ms, "
              f"ratio {med[0] / med[2]:.2f} ({med[1] / med[2]:.2f}); ΔT median {dd:+.3f} %, "
              f"worst ratio ours {max(r[8] for r in sel):.7f} / toppra {max(r[9] for r in sel):.7f}")


if __name__ == "__main__":
    main()
