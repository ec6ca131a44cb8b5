"""Timing laws and profiles: normalised laws, trapezoidal and double-S, scaling, synchronisation.

The names load on first use (:mod:`motionstack.lazy_exports`): the command line reads the
synchronisation choices (:mod:`.sync_modes`) without importing numpy.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

_EXPORTS = {
    "BindingQuantity": "scaling",
    "Extrema": "piecewise_extrema",
    "LAWS": "laws",
    "LAW_NAMES": "axis_motion",
    "LawChoice": "axis_motion",
    "LawExtrema": "laws",
    "LawName": "laws",
    "LawParameter": "synchronized",
    "LawValues": "laws",
    "MAX_PROFILES": "state_profiles",
    "MotionSpec": "axis_motion",
    "NormalizedLaw": "laws",
    "ONLINE_SYNC": "sync_modes",
    "OnlineSync": "sync_modes",
    "POINT_TO_POINT_SYNC": "sync_modes",
    "PROFILE_LAWS": "axis_motion",
    "PathParameter": "synchronized",
    "PiecewisePolynomial": "piecewise",
    "PointToPointSync": "sync_modes",
    "ProfileParameter": "synchronized",
    "SYNC_MODES": "sync_modes",
    "ScalingResult": "scaling",
    "Sync": "sync_modes",
    "SynchronizedMotion": "axis_motion",
    "SynchronizedTrajectory": "synchronized",
    "TINY_MOTION": "axis_motion",
    "WORK_SIZE": "state_profiles",
    "axis_solution": "state_sync",
    "batch_blocks": "state_sync",
    "batch_durations": "state_sync",
    "batch_durations_parallel": "state_sync",
    "check_given_duration": "axis_motion",
    "common_duration": "profile_synchronization",
    "cubic_coefficients": "polynomials",
    "double_s": "double_s_profile",
    "duration_table": "time_optimal_profile",
    "exact_report": "limit_report",
    "extrema": "piecewise_extrema",
    "get_law": "laws",
    "keep_in_range": "position_limited",
    "limit_ratios": "piecewise_extrema",
    "minimum_duration": "scaling",
    "motion_spec": "multi_axis",
    "peak_nodes": "time_optimal_profile",
    "peak_roots": "time_optimal_profile",
    "plan_state_to_state": "state_motion",
    "profile_limits": "profile_synchronization",
    "quintic_coefficients": "polynomials",
    "rest_to_rest_duration": "rest_to_rest",
    "segments_to_coeffs": "time_optimal_profile",
    "signed_profile_limits": "profile_synchronization",
    "solve_time_optimal": "time_optimal_profile",
    "synchronize": "multi_axis",
    "trapezoid": "trapezoidal",
    "trapezoid_coeffs": "trapezoidal",
    "trapezoid_from_cruise": "trapezoidal",
    "trapezoid_time_optimal": "trapezoidal",
    "verify_limits": "piecewise_extrema",
    "verify_motion": "axis_motion",
}

__all__ = [
    "BindingQuantity",
    "Extrema",
    "LAWS",
    "LAW_NAMES",
    "LawChoice",
    "LawExtrema",
    "LawName",
    "LawParameter",
    "LawValues",
    "MAX_PROFILES",
    "MotionSpec",
    "NormalizedLaw",
    "ONLINE_SYNC",
    "OnlineSync",
    "POINT_TO_POINT_SYNC",
    "PROFILE_LAWS",
    "PathParameter",
    "PiecewisePolynomial",
    "PointToPointSync",
    "ProfileParameter",
    "SYNC_MODES",
    "ScalingResult",
    "Sync",
    "SynchronizedMotion",
    "SynchronizedTrajectory",
    "TINY_MOTION",
    "WORK_SIZE",
    "axis_solution",
    "batch_blocks",
    "batch_durations",
    "batch_durations_parallel",
    "check_given_duration",
    "common_duration",
    "cubic_coefficients",
    "double_s",
    "duration_table",
    "exact_report",
    "extrema",
    "get_law",
    "keep_in_range",
    "limit_ratios",
    "minimum_duration",
    "motion_spec",
    "peak_nodes",
    "peak_roots",
    "plan_state_to_state",
    "profile_limits",
    "quintic_coefficients",
    "rest_to_rest_duration",
    "segments_to_coeffs",
    "signed_profile_limits",
    "solve_time_optimal",
    "synchronize",
    "trapezoid",
    "trapezoid_coeffs",
    "trapezoid_from_cruise",
    "trapezoid_time_optimal",
    "verify_limits",
    "verify_motion",
]

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

if TYPE_CHECKING:  # the names as static analysers and the API docs see them
    from .axis_motion import (
        LAW_NAMES,
        PROFILE_LAWS,
        TINY_MOTION,
        LawChoice,
        MotionSpec,
        SynchronizedMotion,
        check_given_duration,
        verify_motion,
    )
    from .double_s_profile import double_s
    from .laws import LAWS, LawExtrema, LawName, LawValues, NormalizedLaw, get_law
    from .limit_report import exact_report
    from .multi_axis import motion_spec, synchronize
    from .piecewise import PiecewisePolynomial
    from .piecewise_extrema import Extrema, extrema, limit_ratios, verify_limits
    from .polynomials import cubic_coefficients, quintic_coefficients
    from .position_limited import keep_in_range
    from .profile_synchronization import common_duration, profile_limits, signed_profile_limits
    from .rest_to_rest import rest_to_rest_duration
    from .scaling import BindingQuantity, ScalingResult, minimum_duration
    from .state_motion import plan_state_to_state
    from .state_profiles import MAX_PROFILES, WORK_SIZE
    from .state_sync import axis_solution, batch_blocks, batch_durations, batch_durations_parallel
    from .sync_modes import (
        ONLINE_SYNC,
        POINT_TO_POINT_SYNC,
        SYNC_MODES,
        OnlineSync,
        PointToPointSync,
        Sync,
    )
    from .synchronized import LawParameter, PathParameter, ProfileParameter, SynchronizedTrajectory
    from .time_optimal_profile import (
        duration_table,
        peak_nodes,
        peak_roots,
        segments_to_coeffs,
        solve_time_optimal,
    )
    from .trapezoidal import (
        trapezoid,
        trapezoid_coeffs,
        trapezoid_from_cruise,
        trapezoid_time_optimal,
    )
