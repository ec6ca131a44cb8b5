"""Pose-trajectory optimisation, coordination, polishing paths and template fitting [ZhaChen].

- :mod:`.indices`: manipulability, condition index, joint-range margins, torque ratios;
- :func:`optimize_pose_trajectory`: polynomial or spline pose trajectories through knot
  poses minimising ∫∫ (1/W) dA and friends under joint and singularity constraints;
- :func:`planar3r_example`: Example 1 of [ZhaChen, §5.2]; :func:`puma_welding_example`: Example 2;
- :mod:`.coordination`: the two base curves driven by arc length under motion laws;
- :mod:`.polishing`: (X, Y, Z, A, B, C) path points from part and tool frames, spline motion;
- :func:`fit_template`: optimal 2-D template fitting ([ZhaChen, eq. 32]).
"""

from .coordination import MOTION_LAWS, CoordinatedCurve, MotionLaw, coordinate, corresponding_points
from .curves import CURVE_KINDS, CurveBasis, KnotInterpolation, LinearCurve
from .indices import PerformanceIndices, joint_range_margin, performance_indices, torque_ratio
from .planar_example import (
    PLANAR3R_LINKS,
    SEED_COEFFICIENTS,
    PublishedCheck,
    check_published_coefficients,
    planar3r_example,
    planar3r_objective,
)
from .polishing import PolishingTrajectory, part_frames, polishing_points, polishing_trajectory
from .pose_optimization import CONSTRAINT_NAMES, OBJECTIVES, optimize_pose_trajectory
from .results import CONSTRAINT_TOL, ConstraintValue, OptimizationResult, OptimizationStatus
from .solver import METHODS
from .template_fit import TABLE3_WEIGHTS, TemplateFit, fit_template, profile_distances
from .welding_example import WELD_CONFIGURATIONS, puma_welding_example, welding_knots

__all__ = [
    "CONSTRAINT_NAMES",
    "CONSTRAINT_TOL",
    "OBJECTIVES",
    "CURVE_KINDS",
    "METHODS",
    "MOTION_LAWS",
    "PLANAR3R_LINKS",
    "SEED_COEFFICIENTS",
    "WELD_CONFIGURATIONS",
    "ConstraintValue",
    "CoordinatedCurve",
    "CurveBasis",
    "KnotInterpolation",
    "LinearCurve",
    "MotionLaw",
    "OptimizationResult",
    "OptimizationStatus",
    "PerformanceIndices",
    "PolishingTrajectory",
    "PublishedCheck",
    "TABLE3_WEIGHTS",
    "TemplateFit",
    "check_published_coefficients",
    "coordinate",
    "corresponding_points",
    "fit_template",
    "joint_range_margin",
    "optimize_pose_trajectory",
    "part_frames",
    "performance_indices",
    "planar3r_example",
    "planar3r_objective",
    "polishing_points",
    "polishing_trajectory",
    "profile_distances",
    "puma_welding_example",
    "torque_ratio",
    "welding_knots",
]
