"""A UR5 swings past a post: plan in joint space (coal distances, certified edges), then
time the path with jerk-limited motions along its straight edges and check the limits."""

from pathlib import Path

import numpy as np

from motionstack import JointLimits
from motionstack.io import load_scene
from motionstack.plan import plan

scene = load_scene(Path(__file__).parent / "scenes" / "ur5_boxes.yaml")
res = plan(scene, planner="rrt-connect", seed=1, time_limit=20.0)
path = res.unwrap()
print(f"{res.status.name}: {len(path)} waypoints, C-space length {res.length:.3f} rad, "
      f"certified clearance {res.clearance * 1e3:.3f} mm, solved in {res.solve_time * 1e3:.1f} ms")
lim = JointLimits(velocity=scene.robot.limits.velocity, acceleration=scene.robot.limits.acceleration,
                  jerk=np.full(scene.dof, 100.0))
traj = res.to_trajectory(limits=lim)
s = traj.sample(np.arange(0.0, traj.duration, 1e-3))
print(f"timed: {traj.duration:.3f} s; peak |qd|/v_max {np.max(np.abs(s.qd) / lim.velocity):.3f}, "
      f"|qdd|/a_max {np.max(np.abs(s.qdd) / lim.acceleration):.3f}")
