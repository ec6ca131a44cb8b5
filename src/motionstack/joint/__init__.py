"""Joint-space trajectories: point-to-point motions and multi-point interpolation.

* :func:`point_to_point` — every joint starts and stops together (laws, trapezoidal,
  double-S; phase/time synchronisation); :func:`point_to_point_durations` for batches.
* :func:`through_waypoints` (or ``point_to_point(..., waypoints=)``) — jerk-limited and
  near time-optimal through intermediate waypoints with free or given pass states.
* :class:`OnlineGenerator` — the next state of a jerk-limited motion every control
  cycle (:class:`MotionState` in, :class:`OnlineStep` out), re-planned when the target moves.
* :func:`interpolate` — through via points: ``polynomial``, ``cubic``, ``spline``,
  ``lspb``, ``tvp``, ``353``, ``434``; :func:`min_time_spline` for the fastest spline timing.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

_EXPORTS = {
    "COND_WARN": "polynomial_fit",
    "IllConditioned": "polynomial_fit",
    "InterpolatedTrajectory": "interpolated",
    "LAW_NAMES": "point_to_point_motion",
    "METHODS": "interpolation_methods",
    "METHOD_OPTIONS": "interpolation",
    "Method": "interpolation_methods",
    "MotionState": "online",
    "OnlineGenerator": "online",
    "OnlineStep": "online",
    "PointToPoint": "point_to_point_motion",
    "SPLINE_ENDS": "interpolation_methods",
    "SplineEnds": "interpolation_methods",
    "TravelTimeResult": "travel_time",
    "WaypointMotion": "waypoints",
    "interpolate": "interpolation",
    "min_time_spline": "travel_time",
    "point_to_point": "point_to_point_motion",
    "point_to_point_durations": "point_to_point_batch",
    "through_waypoints": "waypoints",
    "waypoint_lower_bound": "waypoint_bound",
}

__all__ = [
    "COND_WARN",
    "IllConditioned",
    "InterpolatedTrajectory",
    "LAW_NAMES",
    "METHODS",
    "METHOD_OPTIONS",
    "Method",
    "MotionState",
    "OnlineGenerator",
    "OnlineStep",
    "PointToPoint",
    "SPLINE_ENDS",
    "SplineEnds",
    "TravelTimeResult",
    "WaypointMotion",
    "interpolate",
    "min_time_spline",
    "point_to_point",
    "point_to_point_durations",
    "through_waypoints",
    "waypoint_lower_bound",
]

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

if TYPE_CHECKING:  # the names as static analysers and the API docs see them
    from .interpolated import InterpolatedTrajectory
    from .interpolation import METHOD_OPTIONS, interpolate
    from .interpolation_methods import METHODS, SPLINE_ENDS, Method, SplineEnds
    from .online import MotionState, OnlineGenerator, OnlineStep
    from .point_to_point_batch import point_to_point_durations
    from .point_to_point_motion import LAW_NAMES, PointToPoint, point_to_point
    from .polynomial_fit import COND_WARN, IllConditioned
    from .travel_time import TravelTimeResult, min_time_spline
    from .waypoint_bound import waypoint_lower_bound
    from .waypoints import WaypointMotion, through_waypoints
