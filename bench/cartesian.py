"""Benchmark: a 10 s puma560 line + arc pose trajectory through the lower controller chain.

Generated at 10 ms, inverted by the closed-form IK on one branch, micro-interpolated to
1 ms, checked against the path: total wall time and controller samples per second
(goal: the whole 10,000-sample trajectory in under 50 ms). Robotics Toolbox's ``ctraj`` +
``ikine_a`` on the same 10 ms poses runs beside it when ``roboticstoolbox`` is installed.

Run: ``make bench`` or ``.venv/bin/python bench/cartesian.py``.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from motionstack.cartesian import Arc, CompositePath, Line, SlerpInterpolation, plan_pose_trajectory
from motionstack.execute import FollowResult, follow
from motionstack.limits import CartesianLimits
from motionstack.robot import load_robot


def best_of(fn: Callable[[], object], repeat: int = 7) -> float:
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    robot = load_robot("puma560")
    q0 = np.array([0.1, -0.6, 0.3, 0.2, 0.9, 0.1])
    T0 = robot.fk(q0)
    p0 = T0[:3, 3]
    # a line along +y, then a tangent half circle of radius 5 cm back in the x–y plane
    line = Line(p0, p0 + [0.0, 0.15, 0.0])
    c = line.p1 + [0.05, 0.0, 0.0]
    arc = Arc(c, [0.0, 0.0, -1.0], 0.05, line.p1 - c, np.pi)
    path = CompositePath([line, arc])
    R1 = T0[:3, :3] @ np.array([[np.cos(0.3), -np.sin(0.3), 0], [np.sin(0.3), np.cos(0.3), 0], [0, 0, 1]])
    limits = CartesianLimits(linear_velocity=0.032, linear_acceleration=0.2, linear_jerk=2.0,
                             angular_velocity=0.5, angular_acceleration=1.0)
    pose_traj = plan_pose_trajectory(path, SlerpInterpolation(T0[:3, :3], R1), limits)
    print(f"== puma560 line + arc: {path.length:.3f} m, {pose_traj.duration:.2f} s, 10 ms generator, 1 ms controller")

    def run() -> FollowResult:
        return follow(robot, pose_traj, q0=q0)

    res = run()
    wall = best_of(run)
    n = len(res.samples)
    print(f"motionstack follow : {wall * 1e3:8.2f} ms for {n} controller samples "
          f"({n / wall:,.0f} samples/s; goal < 50 ms)")
    print(f"  generator points : {res.t_generator.size}, max path deviation {res.max_path_deviation * 1e3:.4f} mm, "
          f"peak joint speed {res.report.peak_fractions()['velocity'].max():.3f} of limit")
    t = np.arange(0.0, pose_traj.duration, 0.01)
    poses = pose_traj.sample(t).poses
    ik_wall = best_of(lambda: robot.ik_batch(poses, near=q0))
    print(f"  of which closed-form IK of {t.size} poses (all 8 branches): {ik_wall * 1e3:.2f} ms")
    try:
        import roboticstoolbox as rtb
    except ImportError:
        print("roboticstoolbox not installed: no peer figures in this run")
        return
    puma = rtb.models.DH.Puma560()
    t0 = time.perf_counter()
    for T in poses:
        puma.ikine_a(T)
    print(f"roboticstoolbox ikine_a: {(time.perf_counter() - t0) * 1e3:8.2f} ms for {t.size} poses")


if __name__ == "__main__":
    main()
