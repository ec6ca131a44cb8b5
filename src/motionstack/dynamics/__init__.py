"""Dynamics in the timing: path dynamics, dynamic scaling, time-optimal path parameterisation.

- :func:`path_dynamics` — ``τ = a(s)·s̈ + b(s)·ṡ² + c(s)`` along a joint path (RNEA).
- :func:`scale_uniform`, :func:`scale_variable` — the source's dynamic scaling of a timed
  trajectory ([Rocco, pp. 57–62]): one stretch ``k`` for the whole motion, or a slowdown only
  where torque saturates.
- :func:`time_optimal` — TOPP-RA reachability analysis with velocity, acceleration,
  torque (and torque–speed curves), TCP speed and jerk limits, verified at every 1 ms
  sample.

Examples
--------
>>> import numpy as np
>>> from scipy.interpolate import CubicSpline
>>> from motionstack import JointLimits
>>> from motionstack.dynamics import time_optimal
>>> path = CubicSpline([0.0, 1.0], [[0.0, 0.0], [1.0, 2.0]])
>>> res = time_optimal(path, JointLimits(velocity=[1.0, 1.0], acceleration=[4.0, 4.0]), grid=100)
>>> res.report.violations()
[]

Every timed result is the trajectory it computed (``res.duration``, ``res.dof``,
``res.sample(t)``) and carries its ``report`` and ``warnings``.
"""

from .actuator import TorqueSpeedCurve
from .optimal_timing import BindingSpan, TimeOptimalResult, time_optimal
from .path import JointPath, PathGeometry, as_path
from .path_dynamics import PathDynamics, path_dynamics
from .retimed import RetimedTrajectory, identity_timing
from .scaling import (
    StretchedTrajectory,
    UniformScaling,
    VariableScaling,
    scale_uniform,
    scale_variable,
)

__all__ = [
    "BindingSpan",
    "JointPath",
    "PathDynamics",
    "PathGeometry",
    "RetimedTrajectory",
    "StretchedTrajectory",
    "TimeOptimalResult",
    "TorqueSpeedCurve",
    "UniformScaling",
    "VariableScaling",
    "as_path",
    "identity_timing",
    "path_dynamics",
    "scale_uniform",
    "scale_variable",
    "time_optimal",
]
