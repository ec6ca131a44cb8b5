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

# Imported at once: `accessibility` has its module's name, which a later import of the
# module would otherwise bind on the package in the function's place; `references` is a
# public namespace of its own (both light: numpy only).
from . import references
from .accessibility import accessibility

_EXPORTS = {
    "AccessibilityResult": "accessibility",
    "Bracket": "accessibility",
    "lie_bracket": "accessibility",
    "lie_bracket_numeric": "accessibility",
    "angle_difference": "angles",
    "se2_difference": "angles",
    "se2_integrate": "angles",
    "unwrap_from": "angles",
    "wrap_angle": "angles",
    "initial_state": "closed_loop",
    "track": "closed_loop",
    "IOLinearization": "controllers",
    "PurePursuit": "controllers",
    "FlatPath": "flat_path",
    "plan_path": "flat_path",
    "MODEL_NAMES": "models",
    "CarLike": "models",
    "DifferentialDrive": "models",
    "RhombicLike": "models",
    "Unicycle": "models",
    "VehicleModel": "models",
    "make_model": "models",
    "Perturbation": "perturbation",
    "TabulatedTiming": "timing_law",
    "UniformTiming": "timing_law",
    "path_peaks": "timing_law",
    "time_optimal_timing": "timing_law",
    "uniform_timing": "timing_law",
    "TrackingResult": "tracking_result",
    "MobileSamples": "trajectory",
    "MobileTrajectory": "trajectory",
    "plan_trajectory": "trajectory",
    "Motor": "two_level",
    "WheelPID": "two_level",
    "track_two_level": "two_level",
}

__all__ = [
    "MODEL_NAMES",
    "accessibility",
    "AccessibilityResult",
    "angle_difference",
    "Bracket",
    "CarLike",
    "DifferentialDrive",
    "FlatPath",
    "initial_state",
    "IOLinearization",
    "lie_bracket",
    "lie_bracket_numeric",
    "make_model",
    "MobileSamples",
    "MobileTrajectory",
    "Motor",
    "path_peaks",
    "Perturbation",
    "plan_path",
    "plan_trajectory",
    "PurePursuit",
    "references",
    "RhombicLike",
    "se2_difference",
    "se2_integrate",
    "TabulatedTiming",
    "time_optimal_timing",
    "track",
    "track_two_level",
    "TrackingResult",
    "Unicycle",
    "uniform_timing",
    "UniformTiming",
    "unwrap_from",
    "VehicleModel",
    "WheelPID",
    "wrap_angle",
]

if TYPE_CHECKING:
    from .accessibility import AccessibilityResult, Bracket, lie_bracket, lie_bracket_numeric
    from .angles import angle_difference, se2_difference, se2_integrate, unwrap_from, wrap_angle
    from .closed_loop import initial_state, track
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


__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)
