"""Shared inputs of the viz tests (plain functions, cached): a two-joint double-S move, a duck-typed run result.

A module rather than a conftest.py so that other branches adding viz tests cannot collide with it.
"""

from functools import cache
from types import SimpleNamespace

import numpy as np

from motionstack.execute import Event
from motionstack.joint import point_to_point
from motionstack.limits import JointLimits
from motionstack.trajectory import JointSamples

LIMITS = JointLimits(position_min=[-2.0, -0.3], position_max=[2.0, 0.4], velocity=[1.0, 0.2],
                     acceleration=[2.0, 1.0], jerk=[10.0, 8.0], torque=[50.0, 80.0])


@cache
def move_samples() -> JointSamples:
    """Joint 1 rad 0 → 1 (reaches its velocity limit), joint 2 (prismatic, m) 0 → 0.1; only q̇ ≥ 0."""
    traj = point_to_point([0.0, 0.0], [1.0, 0.1], limits=LIMITS, law="double_s")
    return traj.sample(np.linspace(0.0, traj.duration, 400))


def _concat(a: JointSamples, b: JointSamples, dt: float) -> JointSamples:
    t = np.concatenate([a.t, b.t + a.t[-1] + dt])
    return JointSamples(t, *(np.vstack([getattr(a, n), getattr(b, n)]) for n in ("q", "qd", "qdd", "qddd")))


@cache
def run_result() -> SimpleNamespace:
    """A RunResult-like object: the move out and back (two cycles), a fly-by, torques, errors."""
    m = move_samples()
    back = JointSamples(m.t, m.q[::-1], -m.qd[::-1], m.qdd[::-1], -m.qddd[::-1])
    s = _concat(m, back, 1e-3)
    T1 = float(m.t[-1])
    T = float(s.t[-1])
    events = [Event(0.0, 8, "move_start", {"motion": "joint", "target": "feeder"}),
              Event(T1, 8, "move_end", {"motion": "joint"}),
              Event(T1 + 1e-3, 12, "move_start", {"motion": "joint", "target": "table"}),
              Event(0.75 * T, 12, "fly", {"overlap": 0.2}),
              Event(T, 14, "move_end", {"motion": "joint"})]
    torque = np.column_stack([30.0 * np.sin(s.t), 40.0 + 0.0 * s.t])
    return SimpleNamespace(samples=s, torque=torque, controller=SimpleNamespace(error=1e-4 * s.qd),
                           events=events, cycle_times=[T1 + 1e-3, T - T1 - 1e-3], peak_fractions={"velocity": 1.0,
                           "acceleration": 0.9, "torque": 0.6}, warnings=["slowed joint 2 by 1.2×"], segments=[],
                           duration=T)
