"""A Cartesian line then an arc on a PUMA 560, inverted at 10 ms and micro-interpolated to 1 ms.

Shows the pieces of Cartesian planning ([Rocco, pp. 83–97], [Niku, §5.6]; theory:
docs/theory/cartesian.md) working together: the over-fly of [Niku, §5.6], paths by arc
length, SLERP orientation, synchronised timing under Cartesian limits, closed-form IK on one
branch, the 1 ms spline and its deviation from the true path.

    python examples/cartesian_move.py
"""

from __future__ import annotations

import numpy as np

from motionstack.cartesian import Arc, Line, SlerpInterpolation, overfly, plan_pose_trajectory
from motionstack.execute import follow
from motionstack.limits import CartesianLimits
from motionstack.robot import load_robot
from motionstack.spatial import rotz


def main() -> None:
    tr = overfly([3, 3], [1, 9], [8, 9], 1.0, 2.0, depart=3.0)
    print(f"over-fly [Niku, §5.6]: ΔT = {tr.duration:g} s, A′ = {tr.depart_point.round(4).tolist()}, C′ = {tr.land_point.tolist()}")

    puma = load_robot("puma560")
    q0 = np.array([0.1, -0.6, 0.3, 0.2, 0.9, 0.1])
    T0 = puma.fk(q0)
    limits = CartesianLimits(linear_velocity=0.25, linear_acceleration=1.0, linear_jerk=10.0,
                             angular_velocity=1.0, angular_acceleration=3.0)
    R1 = rotz(0.4) @ T0[:3, :3]
    line = Line(T0[:3, 3], T0[:3, 3] + [0.1, 0.1, -0.08])
    first = plan_pose_trajectory(line, SlerpInterpolation(T0[:3, :3], R1), limits)
    res1 = follow(puma, first, q0=q0)
    print(f"line : {first.path_length:.3f} m in {res1.duration:.3f} s, max deviation "
          f"{res1.max_path_deviation * 1e3:.5f} mm, branch '{res1.config}'")

    q1 = res1.q_generator[-1]
    T1 = puma.fk(q1)
    arc = Arc.through(T1[:3, 3], T1[:3, 3] + [0.05, 0.06, 0.02], T1[:3, 3] + [0.0, 0.12, 0.0])
    second = plan_pose_trajectory(arc, SlerpInterpolation(T1[:3, :3], T1[:3, :3]), limits)
    res2 = follow(puma, second, q0=q1)
    print(f"arc  : radius {arc.radius:.3f} m, {second.path_length:.3f} m in {res2.duration:.3f} s, "
          f"max deviation {res2.max_path_deviation * 1e3:.5f} mm")
    speed = max(r.report.peak_fractions()["velocity"].max() for r in (res1, res2))
    print(f"peak joint speed {speed:.3f} of the limit")


if __name__ == "__main__":
    main()
