"""Jerk-limited motion through waypoints: free pass states against stopping at each one.

A 3-joint arm passes three waypoints. ``point_to_point(..., waypoints=)`` chooses the
pass velocities and accelerations that make the motion near time-optimal; the same call
with zero pass states stops at every waypoint. Prints both durations, the pass times and
states, and the lower bound no motion within the limits can beat.

Run: ``.venv/bin/python examples/waypoints.py`` (a few seconds).
"""

from __future__ import annotations

import numpy as np

from motionstack import JointLimits
from motionstack.joint import point_to_point, waypoint_lower_bound

lim = JointLimits(velocity=[2.0, 1.5, 3.0], acceleration=[5.0, 4.0, 8.0], jerk=[50.0, 30.0, 80.0])
q0 = np.array([0.0, 0.5, -1.0])
waypoints = np.array([[0.8, 0.9, -0.2], [1.5, 0.2, 0.6], [1.2, -0.4, 1.4]])
q1 = np.array([2.0, -1.0, 1.0])

free = point_to_point(q0, q1, limits=lim, waypoints=waypoints)
zero = np.zeros_like(waypoints)
stop = point_to_point(q0, q1, limits=lim, waypoints=waypoints, pass_velocities=zero, pass_accelerations=zero)
given = np.full_like(waypoints, np.nan)  # NaN = free: only joint 1 must pass waypoint 2 at 0.5 rad/s
given[1, 0] = 0.5
partly = point_to_point(q0, q1, limits=lim, waypoints=waypoints, pass_velocities=given)
bound = waypoint_lower_bound(q0, waypoints, q1, limits=lim)

print(f"free pass states     {free.duration:.4f} s   passes at {np.round(free.waypoint_times, 4).tolist()} s")
print(f"joint 1 given at wp2 {partly.duration:.4f} s")
print(f"stop at each         {stop.duration:.4f} s   ({100 * (stop.duration / free.duration - 1):.1f} % slower)")
print(f"lower bound          {bound:.4f} s   (no motion within the limits is faster)")
print("pass velocities (rad/s):\n", np.round(free.pass_velocities, 3))
print("pass accelerations (rad/s²):\n", np.round(free.pass_accelerations, 3))
s = free.sample(free.waypoint_times)
print(f"largest miss at the waypoints: {np.abs(s.q - waypoints).max():.1e} rad")
