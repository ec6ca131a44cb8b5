"""Pose-trajectory optimisation, coordination, polishing paths and template fitting [ZhaChen].

- :mod:`.indices`: manipulability, condition index, joint-range margins, torque ratios;
- :func:`optimize_pose_trajectory`: polynomial or spline pose trajectories through knot
  poses minimising ∫∫ (1/W) dA and friends under joint and singularity constraints;
- :mod:`.coordination`: the two base curves driven by arc length under motion laws;
- :mod:`.polishing`: (X, Y, Z, A, B, C) path points from part and tool frames, spline motion;
- :func:`fit_template`: optimal 2-D template fitting ([ZhaChen, eq. 32]).

The paper's worked examples (the planar 3R path, the PUMA welding path, the Table 3 weights)
live in :mod:`motionstack.optimize.examples`, not in this API (the CLI and the tests run them).

The names below load on first use (PEP 562, :mod:`motionstack.lazy_exports`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

# The paper's worked examples: a namespace of its own (its facade is lazy too, so binding
# it costs nothing until one of its names is read).
from . import examples

_EXPORTS = {
    "MOTION_LAWS": "coordination",
    "CoordinatedCurve": "coordination",
    "MotionLaw": "coordination",
    "coordinate": "coordination",
    "corresponding_points": "coordination",
    "CURVE_KINDS": "curves",
    "CurveBasis": "curves",
    "KnotInterpolation": "curves",
    "LinearCurve": "curves",
    "PerformanceIndices": "indices",
    "joint_range_margin": "indices",
    "performance_indices": "indices",
    "torque_ratio": "indices",
    "PolishingTrajectory": "polishing",
    "part_frames": "polishing",
    "polishing_points": "polishing",
    "polishing_trajectory": "polishing",
    "CONSTRAINT_NAMES": "pose_optimization",
    "OBJECTIVES": "pose_optimization",
    "optimize_pose_trajectory": "pose_optimization",
    "CONSTRAINT_TOL": "results",
    "ConstraintValue": "results",
    "OptimizationResult": "results",
    "OptimizationStatus": "results",
    "METHODS": "solver",
    "TemplateFit": "template_fit",
    "fit_template": "template_fit",
    "profile_distances": "template_fit",
}

__all__ = [
    "CONSTRAINT_NAMES",
    "CONSTRAINT_TOL",
    "CURVE_KINDS",
    "METHODS",
    "MOTION_LAWS",
    "OBJECTIVES",
    "ConstraintValue",
    "coordinate",
    "CoordinatedCurve",
    "corresponding_points",
    "CurveBasis",
    "examples",
    "fit_template",
    "joint_range_margin",
    "KnotInterpolation",
    "LinearCurve",
    "MotionLaw",
    "OptimizationResult",
    "OptimizationStatus",
    "optimize_pose_trajectory",
    "part_frames",
    "performance_indices",
    "PerformanceIndices",
    "polishing_points",
    "polishing_trajectory",
    "PolishingTrajectory",
    "profile_distances",
    "TemplateFit",
    "torque_ratio",
]

if TYPE_CHECKING:
    from .coordination import (
        MOTION_LAWS,
        CoordinatedCurve,
        MotionLaw,
        coordinate,
        corresponding_points,
    )
    from .curves import CURVE_KINDS, CurveBasis, KnotInterpolation, LinearCurve
    from .indices import PerformanceIndices, joint_range_margin, performance_indices, torque_ratio
    from .polishing import PolishingTrajectory, part_frames, polishing_points, polishing_trajectory
    from .pose_optimization import CONSTRAINT_NAMES, OBJECTIVES, optimize_pose_trajectory
    from .results import CONSTRAINT_TOL, ConstraintValue, OptimizationResult, OptimizationStatus
    from .solver import METHODS
    from .template_fit import TemplateFit, fit_template, profile_distances


__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)
