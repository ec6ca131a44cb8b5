"""Dynamics in the timing: path dynamics, dynamic scaling, time-optimal path parameterisation.

- :func:`path_dynamics` — ``τ = a(s)·s̈ + b(s)·ṡ² + c(s)`` along a joint path (RNEA).
- :func:`scale_uniform`, :func:`scale_variable` — the source's dynamic scaling of a timed
  trajectory ([Rocco, pp. 57–62]): one stretch ``k`` for the whole motion, or a slowdown only
  where torque saturates.
- :func:`time_optimal` — TOPP-RA reachability analysis with velocity, acceleration,
  torque (and torque–speed curves), TCP speed and jerk limits, verified at every 1 ms
  sample.
- :func:`speed_limit_curves` — each constraint's own limit on the path speed along a
  time-optimal result (the curves ``motionstack retime --plot`` draws).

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

The names load on first use (:mod:`motionstack.lazy_exports`): importing the package
compiles nothing until a name is used.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

_EXPORTS = {
    "BindingSpan": "optimal_timing",
    "JointPath": "path",
    "PathDynamics": "path_torques",
    "PathGeometry": "path",
    "RetimedTrajectory": "retimed",
    "StretchedTrajectory": "scaling",
    "TimeOptimalResult": "optimal_timing",
    "TorqueSpeedCurve": "actuator",
    "UniformScaling": "scaling",
    "VariableScaling": "scaling",
    "as_path": "path",
    "identity_timing": "retimed",
    "path_dynamics": "path_torques",
    "scale_uniform": "scaling",
    "scale_variable": "scaling",
    "speed_limit_curves": "speed_limits",
    "time_optimal": "optimal_timing",
}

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
    "speed_limit_curves",
    "time_optimal",
]

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

if TYPE_CHECKING:  # the names as static analysers and the API docs see them
    from .actuator import TorqueSpeedCurve
    from .optimal_timing import BindingSpan, TimeOptimalResult, time_optimal
    from .path import JointPath, PathGeometry, as_path
    from .path_torques import PathDynamics, path_dynamics
    from .retimed import RetimedTrajectory, identity_timing
    from .scaling import (
        StretchedTrajectory,
        UniformScaling,
        VariableScaling,
        scale_uniform,
        scale_variable,
    )
    from .speed_limits import speed_limit_curves
