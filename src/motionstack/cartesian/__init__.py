"""Cartesian paths, over-fly blending, orientation interpolation and pose trajectories.

Every timed Cartesian motion implements the :class:`PoseTrajectory` protocol
(``duration``, ``sample(t) -> PoseSamples``): :class:`TimedPosePath` (from
:func:`plan_pose_trajectory`), :class:`Transition` (from :func:`overfly` / :func:`blend`),
:class:`OverflownPoses` and :class:`TimeScaledPose`.
"""

from ..limits import CartesianLimits
from .orientation import (
    AxisAngleInterpolation,
    ConstantOrientation,
    EulerInterpolation,
    OrientationSpline,
    SlerpInterpolation,
    orientation_interpolator,
)
from .overfly import OverflownPoses, Transition, blend, overfly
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
)
from .timed_pose_path import TimedPosePath, plan_pose_trajectory

__all__ = [
    "Arc",
    "AxisAngleInterpolation",
    "CartesianLimits",
    "Circle",
    "CompositePath",
    "ConstantOrientation",
    "EulerInterpolation",
    "Line",
    "OverflownPoses",
    "OrientationSpline",
    "Path",
    "Polyline",
    "POSE_DOF",
    "PoseSamples",
    "PoseTrajectory",
    "QuadraticBlend",
    "SlerpInterpolation",
    "Stationary",
    "TimeScaledPose",
    "TimeWarp",
    "TimeWarpedPose",
    "AREA_FORMS",
    "BaseCurve",
    "PoseRuledSurface",
    "RuledPoseTrajectory",
    "SurfaceArea",
    "as_base_curve",
    "TimedPosePath",
    "Transition",
    "blend",
    "orientation_interpolator",
    "overfly",
    "plan_pose_trajectory",
    "polyline",
]
