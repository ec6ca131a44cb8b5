"""Ruckig's duration of a state-to-state problem: the reference the state-to-state tests compare with."""

from __future__ import annotations

import ruckig

from motionstack import JointLimits


def ruckig_duration(q0, q1, v0, a0, v1, a1, lim: JointLimits) -> float | None:
    """Ruckig's synchronised duration (s) with the limits' signed bounds, or None where it refuses."""
    dof = len(q0)
    inp = ruckig.InputParameter(dof)
    inp.current_position, inp.target_position = list(q0), list(q1)
    inp.current_velocity, inp.target_velocity = list(v0), list(v1)
    inp.current_acceleration, inp.target_acceleration = list(a0), list(a1)
    inp.max_velocity, inp.min_velocity = list(lim.velocity_max), list(lim.velocity_min)
    inp.max_acceleration, inp.min_acceleration = list(lim.acceleration_max), list(lim.acceleration_min)
    inp.max_jerk = list(lim.jerk)
    traj = ruckig.Trajectory(dof)
    try:
        res = ruckig.Ruckig(dof).calculate(inp, traj)
    except Exception:  # noqa: BLE001 - RuckigError: Ruckig refuses the problem
        return None
    return traj.duration if res in (ruckig.Result.Working, ruckig.Result.Finished) else None
