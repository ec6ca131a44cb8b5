"""Cartesian paths, over-fly blending, orientation interpolation and pose trajectories.

Every timed Cartesian motion implements the :class:`PoseTrajectory` protocol
(``duration``, ``sample(t) -> PoseSamples``): :class:`TimedPosePath` (from
:func:`plan_pose_trajectory`), :class:`Transition` (from :func:`overfly` / :func:`blend`),
:class:`OverflownPoses` and :class:`TimeScaledPose`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

_EXPORTS = {
    "AREA_FORMS": "ruled",
    "Arc": "paths",
    "AxisAngleInterpolation": "orientation",
    "BaseCurve": "ruled",
    "Circle": "paths",
    "CompositePath": "paths",
    "ConstantOrientation": "orientation",
    "EulerInterpolation": "orientation",
    "Line": "paths",
    "ORIENTATION_METHODS": "orientation_methods",
    "OrientationMethod": "orientation_methods",
    "OrientationSpline": "orientation",
    "OverflownPoses": "overfly_transitions",
    "POSE_DOF": "pose_trajectory",
    "Path": "paths",
    "Polyline": "paths",
    "PoseRuledSurface": "ruled",
    "PoseSamples": "pose_trajectory",
    "PoseTrajectory": "pose_trajectory",
    "QuadraticBlend": "paths",
    "RuledPoseTrajectory": "ruled",
    "SlerpInterpolation": "orientation",
    "Stationary": "paths",
    "SurfaceArea": "ruled",
    "TimeScaledPose": "pose_trajectory",
    "TimeWarp": "pose_trajectory",
    "TimeWarpedPose": "pose_trajectory",
    "TimedPosePath": "timed_pose_path",
    "Transition": "overfly_transitions",
    "as_base_curve": "ruled",
    "blend": "overfly_transitions",
    "orientation_interpolator": "orientation",
    "overfly": "overfly_transitions",
    "plan_pose_trajectory": "timed_pose_path",
    "polyline": "paths",
    "sqrt_quadratic_integral": "ruled",
}

__all__ = [
    "AREA_FORMS",
    "Arc",
    "AxisAngleInterpolation",
    "BaseCurve",
    "Circle",
    "CompositePath",
    "ConstantOrientation",
    "EulerInterpolation",
    "Line",
    "ORIENTATION_METHODS",
    "OrientationMethod",
    "OrientationSpline",
    "OverflownPoses",
    "POSE_DOF",
    "Path",
    "Polyline",
    "PoseRuledSurface",
    "PoseSamples",
    "PoseTrajectory",
    "QuadraticBlend",
    "RuledPoseTrajectory",
    "SlerpInterpolation",
    "Stationary",
    "SurfaceArea",
    "TimeScaledPose",
    "TimeWarp",
    "TimeWarpedPose",
    "TimedPosePath",
    "Transition",
    "as_base_curve",
    "blend",
    "orientation_interpolator",
    "overfly",
    "plan_pose_trajectory",
    "polyline",
    "sqrt_quadratic_integral",
]

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

if TYPE_CHECKING:  # the names as static analysers and the API docs see them
    from .orientation import (
        AxisAngleInterpolation,
        ConstantOrientation,
        EulerInterpolation,
        OrientationSpline,
        SlerpInterpolation,
        orientation_interpolator,
    )
    from .orientation_methods import ORIENTATION_METHODS, OrientationMethod
    from .overfly_transitions import OverflownPoses, Transition, blend, overfly
    from .paths import (
        Arc,
        Circle,
        CompositePath,
        Line,
        Path,
        Polyline,
        QuadraticBlend,
        Stationary,
        polyline,
    )
    from .pose_trajectory import (
        POSE_DOF,
        PoseSamples,
        PoseTrajectory,
        TimeScaledPose,
        TimeWarp,
        TimeWarpedPose,
    )
    from .ruled import (
        AREA_FORMS,
        BaseCurve,
        PoseRuledSurface,
        RuledPoseTrajectory,
        SurfaceArea,
        as_base_curve,
        sqrt_quadratic_integral,
    )
    from .timed_pose_path import TimedPosePath, plan_pose_trajectory
