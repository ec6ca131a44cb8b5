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

_EXPORTS = {
    "CONSTRAINT_NAMES": "pose_optimization",
    "CONSTRAINT_TOL": "results",
    "CURVE_KINDS": "curves",
    "ConstraintValue": "results",
    "CoordinatedCurve": "coordination",
    "CurveBasis": "curves",
    "KnotInterpolation": "curves",
    "LinearCurve": "curves",
    "METHODS": "solver",
    "MOTION_LAWS": "coordination",
    "MotionLaw": "coordination",
    "OBJECTIVES": "pose_optimization",
    "OptimizationResult": "results",
    "OptimizationStatus": "results",
    "PerformanceIndices": "indices",
    "PolishingTrajectory": "polishing",
    "TemplateFit": "template_fit",
    "coordinate": "coordination",
    "corresponding_points": "coordination",
    "examples": "examples",
    "fit_template": "template_fit",
    "joint_range_margin": "indices",
    "optimize_pose_trajectory": "pose_optimization",
    "part_frames": "polishing",
    "performance_indices": "indices",
    "polishing_points": "polishing",
    "polishing_trajectory": "polishing",
    "profile_distances": "template_fit",
    "torque_ratio": "indices",
}

__all__ = [
    "CONSTRAINT_NAMES",
    "CONSTRAINT_TOL",
    "CURVE_KINDS",
    "ConstraintValue",
    "CoordinatedCurve",
    "CurveBasis",
    "KnotInterpolation",
    "LinearCurve",
    "METHODS",
    "MOTION_LAWS",
    "MotionLaw",
    "OBJECTIVES",
    "OptimizationResult",
    "OptimizationStatus",
    "PerformanceIndices",
    "PolishingTrajectory",
    "TemplateFit",
    "coordinate",
    "corresponding_points",
    "examples",
    "fit_template",
    "joint_range_margin",
    "optimize_pose_trajectory",
    "part_frames",
    "performance_indices",
    "polishing_points",
    "polishing_trajectory",
    "profile_distances",
    "torque_ratio",
]

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

if TYPE_CHECKING:  # the names as static analysers and the API docs see them
    from . import examples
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
