"""motionstack — robot motion planning: time-optimal, limit-respecting trajectories.

The top level re-exports the shared vocabulary: the error family, :class:`JointLimits`
and the :class:`Trajectory` / :class:`JointSamples` types. Algorithms live in subpackages
(``motionstack.timing``, ``motionstack.joint``, ...).

The re-exports load on first use (PEP 562), so that ``import motionstack`` itself costs
nothing: the console script can then catch a Ctrl-C during the (slow) start-up of the
command line. This is a start-up-cost measure, not a way around an import cycle.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .lazy_exports import lazy_exports

__version__ = "0.1.0"

_EXPORTS = {
    "AssumedLimitsWarning": "errors",
    "InvalidInput": "errors",
    "LimitViolation": "errors",
    "LimitWarning": "errors",
    "MotionError": "errors",
    "PlanningFailed": "errors",
    "ProgramError": "errors",
    "ProgramLocation": "errors",
    "Singularity": "errors",
    "Unreachable": "errors",
    "CartesianLimits": "limits",
    "JointLimits": "limits",
    "JointSamples": "trajectory",
    "Samples": "trajectory",
    "Trajectory": "trajectory",
    "TrajectoryResult": "trajectory",
}

__all__ = [
    "AssumedLimitsWarning",
    "CartesianLimits",
    "InvalidInput",
    "JointLimits",
    "LimitViolation",
    "LimitWarning",
    "MotionError",
    "PlanningFailed",
    "ProgramError",
    "ProgramLocation",
    "JointSamples",
    "Samples",
    "Singularity",
    "Trajectory",
    "TrajectoryResult",
    "Unreachable",
    "__version__",
]

if TYPE_CHECKING:
    from .errors import (
        AssumedLimitsWarning,
        InvalidInput,
        LimitViolation,
        LimitWarning,
        MotionError,
        PlanningFailed,
        ProgramError,
        ProgramLocation,
        Singularity,
        Unreachable,
    )
    from .limits import CartesianLimits, JointLimits
    from .trajectory import JointSamples, Samples, Trajectory, TrajectoryResult


__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)
