"""The execution pipeline: instructions → trajectories → IK → micro-interpolation → checks → controller.

The names load on first use (:mod:`motionstack.lazy_exports`): the command line reads the
execution choices (:mod:`.modes`: the controller law, the dynamics and fly modes) without
importing the pipeline (numpy, pinocchio). This is a start-up-cost measure, not a way
around an import cycle.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

_EXPORTS = {
    "AxisSimulator": "controller",
    "CONTROL_LAWS": "modes",
    "CollisionWatch": "collision_watch",
    "ControlLaw": "modes",
    "ControllerDiverged": "controller",
    "ControllerGains": "controller",
    "ControllerResult": "controller",
    "DEFAULT_CARTESIAN_LIMITS": "settings",
    "DYNAMICS_MODES": "modes",
    "DynamicsMode": "modes",
    "Event": "results",
    "ExecutionSettings": "settings",
    "FLY_MODES": "modes",
    "FlyMode": "modes",
    "FollowResult": "pose_following",
    "JointSpline": "micro_interpolation",
    "MicroInterpolation": "micro_interpolation",
    "PathMotion": "path_motion",
    "RunChunk": "results",
    "RunResult": "results",
    "SINGULARITY_EPS": "pose_following",
    "Segment": "timeline",
    "Sink": "results",
    "StartSpec": "start",
    "Timeline": "timeline",
    "TimelineSampler": "timeline",
    "TimelineSamples": "timeline",
    "TorqueRetiming": "torque_retiming",
    "execute_instructions": "executor",
    "execute_path": "runner",
    "follow": "pose_following",
    "micro_interpolate": "micro_interpolation",
    "read_run_scene": "collision_watch",
    "retime_for_torque": "torque_retiming",
    "run_program": "runner",
    "run_program_file": "runner",
    "sample_timeline": "timeline",
    "simulate_axes": "controller",
    "start_configuration": "start",
}

__all__ = [
    "AxisSimulator",
    "CONTROL_LAWS",
    "CollisionWatch",
    "ControlLaw",
    "ControllerDiverged",
    "ControllerGains",
    "ControllerResult",
    "DEFAULT_CARTESIAN_LIMITS",
    "DYNAMICS_MODES",
    "DynamicsMode",
    "Event",
    "ExecutionSettings",
    "FLY_MODES",
    "FlyMode",
    "FollowResult",
    "JointSpline",
    "MicroInterpolation",
    "PathMotion",
    "RunChunk",
    "RunResult",
    "SINGULARITY_EPS",
    "Segment",
    "Sink",
    "StartSpec",
    "Timeline",
    "TimelineSampler",
    "TimelineSamples",
    "TorqueRetiming",
    "execute_instructions",
    "execute_path",
    "follow",
    "micro_interpolate",
    "read_run_scene",
    "retime_for_torque",
    "run_program",
    "run_program_file",
    "sample_timeline",
    "simulate_axes",
    "start_configuration",
]

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

if TYPE_CHECKING:  # the names as static analysers and the API docs see them
    from .collision_watch import CollisionWatch, read_run_scene
    from .controller import (
        AxisSimulator,
        ControllerDiverged,
        ControllerGains,
        ControllerResult,
        simulate_axes,
    )
    from .executor import execute_instructions
    from .micro_interpolation import JointSpline, MicroInterpolation, micro_interpolate
    from .modes import CONTROL_LAWS, DYNAMICS_MODES, FLY_MODES, ControlLaw, DynamicsMode, FlyMode
    from .path_motion import PathMotion
    from .pose_following import SINGULARITY_EPS, FollowResult, follow
    from .results import Event, RunChunk, RunResult, Sink
    from .runner import execute_path, run_program, run_program_file
    from .settings import DEFAULT_CARTESIAN_LIMITS, ExecutionSettings
    from .start import StartSpec, start_configuration
    from .timeline import Segment, Timeline, TimelineSampler, TimelineSamples, sample_timeline
    from .torque_retiming import TorqueRetiming, retime_for_torque
