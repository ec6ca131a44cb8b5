"""Wheeled mobile robots: models, accessibility, flat-output planning, timing, tracking.

A sibling flow to the arm pipeline (ARCHITECTURE.md): model → plan (flat outputs) →
timing → track → result. [Chowdhury]. The base's limits are a
:class:`motionstack.limits.CartesianLimits` (speed, yaw rate and their rates); a car's
steering rate is the one vehicle-input bound of its own (``steering_velocity``).

The names below load on first use (PEP 562, :mod:`motionstack.lazy_exports`): importing
the package costs nothing until a name is used.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

_EXPORTS = {
    "AccessibilityResult": "controllability",
    "Bracket": "controllability",
    "CarLike": "models",
    "DifferentialDrive": "models",
    "FlatPath": "flat_path",
    "IOLinearization": "controllers",
    "MODEL_NAMES": "models",
    "MobileSamples": "trajectory",
    "MobileTrajectory": "trajectory",
    "Motor": "two_level",
    "Perturbation": "perturbation",
    "PurePursuit": "controllers",
    "RhombicLike": "models",
    "TabulatedTiming": "timing_law",
    "TrackingResult": "tracking_result",
    "Unicycle": "models",
    "UniformTiming": "timing_law",
    "VehicleModel": "models",
    "WheelPID": "two_level",
    "accessibility": "controllability",
    "angle_difference": "angles",
    "initial_state": "closed_loop",
    "lie_bracket": "controllability",
    "lie_bracket_numeric": "controllability",
    "make_model": "models",
    "path_peaks": "timing_law",
    "plan_path": "flat_path",
    "plan_trajectory": "trajectory",
    "references": "references",
    "se2_difference": "angles",
    "se2_integrate": "angles",
    "time_optimal_timing": "timing_law",
    "track": "closed_loop",
    "track_two_level": "two_level",
    "uniform_timing": "timing_law",
    "unwrap_from": "angles",
    "wrap_angle": "angles",
}

__all__ = [
    "AccessibilityResult",
    "Bracket",
    "CarLike",
    "DifferentialDrive",
    "FlatPath",
    "IOLinearization",
    "MODEL_NAMES",
    "MobileSamples",
    "MobileTrajectory",
    "Motor",
    "Perturbation",
    "PurePursuit",
    "RhombicLike",
    "TabulatedTiming",
    "TrackingResult",
    "Unicycle",
    "UniformTiming",
    "VehicleModel",
    "WheelPID",
    "accessibility",
    "angle_difference",
    "initial_state",
    "lie_bracket",
    "lie_bracket_numeric",
    "make_model",
    "path_peaks",
    "plan_path",
    "plan_trajectory",
    "references",
    "se2_difference",
    "se2_integrate",
    "time_optimal_timing",
    "track",
    "track_two_level",
    "uniform_timing",
    "unwrap_from",
    "wrap_angle",
]

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

if TYPE_CHECKING:  # the names as static analysers and the API docs see them
    from . import references
    from .angles import angle_difference, se2_difference, se2_integrate, unwrap_from, wrap_angle
    from .closed_loop import initial_state, track
    from .controllability import (
        AccessibilityResult,
        Bracket,
        accessibility,
        lie_bracket,
        lie_bracket_numeric,
    )
    from .controllers import IOLinearization, PurePursuit
    from .flat_path import FlatPath, plan_path
    from .models import (
        MODEL_NAMES,
        CarLike,
        DifferentialDrive,
        RhombicLike,
        Unicycle,
        VehicleModel,
        make_model,
    )
    from .perturbation import Perturbation
    from .timing_law import (
        TabulatedTiming,
        UniformTiming,
        path_peaks,
        time_optimal_timing,
        uniform_timing,
    )
    from .tracking_result import TrackingResult
    from .trajectory import MobileSamples, MobileTrajectory, plan_trajectory
    from .two_level import Motor, WheelPID, track_two_level
