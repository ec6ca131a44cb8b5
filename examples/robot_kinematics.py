"""Robot kinematics in a few lines: load a model, FK, every IK solution, numeric IK, torques.

Run: ``python examples/robot_kinematics.py``. Prints a PUMA 560 pose as a PDL2 POSITION
(mm, deg), its closed-form solutions within the joint limits with their configuration
flags, a numeric
solution for the 7-DOF arm, and the gravity torques of the UR5 on the floor and on the
ceiling.
"""

from __future__ import annotations

import numpy as np

from motionstack.robot import load_robot
from motionstack.spatial import make_pose, pose_to_position, position_to_mm_deg, rotx


def main() -> None:
    np.set_printoptions(precision=4, suppress=True)

    puma = load_robot("puma560")
    q = np.array([0.3, 0.6, -1.9, 0.4, 0.8, -0.5])            # rad
    T = puma.fk(q)                                               # T_world_tcp, m
    print("PUMA 560 TCP at q =", q)
    print("  POSITION (x, y, z mm; A, B, C deg, ZYZ):", position_to_mm_deg(pose_to_position(T)))

    print("  closed-form solutions within the joint limits:")
    for s in puma.ik(T):
        print(f"    {str(s.config):<18s} PDL2 '{s.config.pdl2}':  q = {s.q}  "
              f"(error {s.position_error:.0e} m, condition index {s.condition_index:.3f})")
    branch = puma.configuration(q)
    only = puma.ik(T, config=branch).unwrap()         # the single-answer form: q, or Unreachable
    print("  the branch q came from:", branch, "→", only)
    left = puma.ik(T, config="S")                   # may be empty: then it says why
    print(f"  left shoulder: {len(left)} solution(s) — {left.reason}")

    arm7 = load_robot("arm7")
    target = arm7.fk(np.array([0.2, 0.6, -0.3, -1.2, 0.4, 0.9, 0.1]))
    res = arm7.ik_numeric(target, np.zeros(7), secondary="joint_limits")
    print(f"arm7 numeric IK: {res.status.value} after {res.iterations} iterations, "
          f"error {res.position_error:.1e} m; q = {res.unwrap()}")

    ur5 = load_robot("ur5")
    q_ur = np.array([0.0, -1.2, 1.0, -0.5, 1.2, 0.0])
    ceiling = ur5.with_base(make_pose(rotx(np.pi), [0.0, 0.0, 2.5]))
    print("UR5 gravity torques (N·m) on the floor:  ", ur5.gravity(q_ur))
    print("UR5 gravity torques (N·m) on the ceiling:", ceiling.gravity(q_ur))


if __name__ == "__main__":
    main()
