"""Time-optimal retiming of a UR5 waypoint path, beside uniform and variable dynamic scaling.

A not-a-knot spline through five joint waypoints is timed three ways under the same torque
limits ([Rocco, pp. 57–62]): the lecture's uniform stretch ``k`` (one factor for the whole
motion), variable scaling (slow down only where torque saturates), and TOPP-RA's time-optimal
timing with velocity, acceleration and torque limits; then once more with a jerk limit.
Every result is verified at 1 ms samples by the constraint layer.

    python examples/retime.py
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline

from motionstack import JointLimits
from motionstack.dynamics import (
    JointPath,
    identity_timing,
    scale_uniform,
    scale_variable,
    time_optimal,
)
from motionstack.robot import load_robot


def main() -> None:
    ur5 = load_robot("ur5")
    waypoints = np.array([[0.0, -1.2, 1.0, 0.0, 0.5, 0.0],
                          [0.6, -0.9, 1.4, -0.4, 0.8, 0.3],
                          [1.2, -1.4, 0.6, 0.2, 0.2, 0.8],
                          [1.6, -0.7, 1.1, 0.6, -0.3, 0.4],
                          [2.0, -1.1, 0.9, 0.0, 0.4, 0.0]])
    path = CubicSpline([0.0, 0.5, 1.0, 1.5, 2.0], waypoints)            # not-a-knot, s in [0, 2]
    torque = ur5.limits.torque * 0.4

    nominal = identity_timing(JointPath(path))                           # t = s: 2 s, too fast somewhere
    uni = scale_uniform(ur5, nominal, torque=torque)
    var = scale_variable(ur5, nominal, torque=torque)
    opt = time_optimal(path, JointLimits(torque=torque), robot=ur5, grid=1000)
    print(f"torque limits only, nominal 2 s: uniform scaling k = {uni.k:.4f} → {uni.duration:.4f} s; "
          f"variable scaling → {var.duration:.4f} s (slowed on {100 * var.slowed.mean():.0f} % of the motion); "
          f"time-optimal → {opt.duration:.4f} s")

    limits = JointLimits(velocity=ur5.limits.velocity, acceleration=ur5.limits.acceleration, torque=torque)
    res = time_optimal(path, limits, robot=ur5, grid=1000)
    share: dict[str, float] = {}                                          # fraction of the path each limit binds on
    for span in res.binding_spans:
        share[span.binding.label] = share.get(span.binding.label, 0.0) + (span.s1 - span.s0) / (res.s[-1] - res.s[0])
    runs = list(share.items())
    print(f"time-optimal (velocity, acceleration, torque): {res.duration:.4f} s, largest fraction of a limit "
          f"{res.report.worst:.6f} at 1 ms samples; binding: "
          + ", ".join(f"{n} {100 * share:.0f} %" for n, share in sorted(runs, key=lambda r: -r[1])[:4]))

    jerk = time_optimal(path, JointLimits(velocity=ur5.limits.velocity, acceleration=ur5.limits.acceleration,
                                          jerk=np.full(6, 150.0)), grid=300)
    print(f"with |jerk| ≤ 150 rad/s³: {jerk.duration:.4f} s, at most {100 * jerk.optimality_gap:.2f} % above "
          f"the optimum (lower bound {jerk.lower_bound:.4f} s)")


if __name__ == "__main__":
    main()
