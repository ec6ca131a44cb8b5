"""Wheeled mobile robots: models, accessibility, flat-output planning, timing, tracking.

A sibling flow to the arm pipeline (ARCHITECTURE.md): model → plan (flat outputs) →
timing → track → result. [Chowdhury]. The base's limits are a
:class:`motionstack.limits.CartesianLimits` (speed, yaw rate and their rates); a car's
steering rate is the one vehicle-input bound of its own (``steering_velocity``).
"""

from .accessibility import (
    AccessibilityResult,
    Bracket,
    accessibility,
    lie_bracket,
    lie_bracket_numeric,
)
from .angles import angle_difference, se2_difference, se2_integrate, unwrap_from, wrap_angle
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
from .timing_law import (
    TabulatedTiming,
    UniformTiming,
    path_peaks,
    time_optimal_timing,
    uniform_timing,
)
from .trajectory import MobileSamples, MobileTrajectory, plan_trajectory

__all__ = [
    "MODEL_NAMES",
    "AccessibilityResult",
    "Bracket",
    "CarLike",
    "DifferentialDrive",
    "FlatPath",
    "MobileSamples",
    "MobileTrajectory",
    "RhombicLike",
    "TabulatedTiming",
    "Unicycle",
    "UniformTiming",
    "VehicleModel",
    "accessibility",
    "angle_difference",
    "lie_bracket",
    "lie_bracket_numeric",
    "make_model",
    "path_peaks",
    "plan_path",
    "plan_trajectory",
    "se2_difference",
    "se2_integrate",
    "time_optimal_timing",
    "uniform_timing",
    "unwrap_from",
    "wrap_angle",
]

from . import references  # noqa: E402
from .closed_loop import initial_state, track  # noqa: E402
from .controllers import IOLinearization, PurePursuit  # noqa: E402
from .perturbation import Perturbation  # noqa: E402
from .tracking_result import TrackingResult  # noqa: E402

__all__ += ["IOLinearization", "Perturbation", "PurePursuit", "TrackingResult", "initial_state", "references", "track"]
from .two_level import Motor, WheelPID, track_two_level  # noqa: E402

__all__ += ["Motor", "WheelPID", "track_two_level"]
