"""Obstacle-avoiding planning in configuration space, certified collision-free.

* :class:`Scene` — C-space boxes/balls/polygons, or an arm among workspace solids, from
  Python or YAML (:func:`motionstack.io.load_scene`);
* collision checkers behind one protocol, :class:`Checker` — signed distances, a motion
  bound, whether the distance is exact or a certified lower bound, and an optional
  compiled kernel (:class:`CompiledKernel`) for the batch validators: exact geometry for
  C-space scenes (:class:`CSpaceChecker`, compiled), coal through pinocchio for arms
  (:class:`ArmChecker`), or one's own (``plan(scene, checker=…)``);
* certified edges (:class:`Validity`): a bound on how far any robot point moves, against
  the distance to the obstacles, with bisection — never "the samples were free";
* planners in a registry (:data:`PLANNERS`, :func:`register_planner`), each with its
  declared options and their defaults (:class:`PlannerSpec`): ``rrt-connect``, ``rrt``,
  ``rrtstar``, ``prm``, ``lazy-prm``, ``potential``, ``grid`` (the potential-threshold
  planner of [Chowdhury, Q. 4]), plus ``ompl:NAME``; :func:`plan` runs any of them;
* :class:`PlanResult` with a status (no truthiness), the path, its certified clearance,
  ``unwrap()`` and ``to_trajectory(robot=…)``.

The names below load on first use (PEP 562): the command line reads
:data:`BUILTIN_PLANNERS` for its help without importing the planners (numba, coal). This
is a start-up-cost measure, not a way around an import cycle.

Examples
--------
>>> from motionstack.plan import CBox, PlanStatus, Scene, plan
>>> walls = [CBox([0.48, 0.0], [0.52, 0.79]), CBox([0.48, 0.81], [0.52, 1.0])]
>>> scene = Scene.cspace([[0, 1], [0, 1]], walls, [0.1, 0.5], [0.9, 0.5])
>>> res = plan(scene, planner="rrt-connect", seed=1, time_limit=5.0)
>>> res.status is PlanStatus.EXACT and res.clearance > 0.0
True
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

_EXPORTS = {
    "ArmChecker": "arm_checker",
    "BUILTIN_PLANNERS": "planner_name",
    "CBall": "obstacles",
    "CBox": "obstacles",
    "CPolygon": "obstacles",
    "CSpaceChecker": "cspace_checker",
    "Checker": "checker",
    "CompiledKernel": "checker",
    "DEFAULT_LINK_RADIUS": "scene",
    "DISTANCE_BOUNDS": "checker",
    "EdgeCheck": "motion",
    "Outcome": "tree",
    "PLANNERS": "registry",
    "PlanResult": "result",
    "PlanStatus": "result",
    "PlannedTrajectory": "path_timing",
    "PlannerSpec": "registry",
    "Problem": "problem",
    "Scene": "scene",
    "Validity": "motion",
    "WBox": "obstacles",
    "WCylinder": "obstacles",
    "WMesh": "obstacles",
    "WSphere": "obstacles",
    "dense_min_distance": "motion",
    "make_checker": "problem",
    "path_length": "shortening",
    "plan": "planner",
    "planner_names": "registry",
    "pose_from_xyz_rpy": "obstacles",
    "register_planner": "registry",
    "shortcut": "shortening",
    "smooth": "shortening",
    "time_path": "path_timing",
    "unregister_planner": "registry",
    "validate_checker": "checker",
}

__all__ = [
    "ArmChecker",
    "BUILTIN_PLANNERS",
    "CBall",
    "CBox",
    "CPolygon",
    "CSpaceChecker",
    "Checker",
    "CompiledKernel",
    "DEFAULT_LINK_RADIUS",
    "DISTANCE_BOUNDS",
    "EdgeCheck",
    "Outcome",
    "PLANNERS",
    "PlanResult",
    "PlanStatus",
    "PlannedTrajectory",
    "PlannerSpec",
    "Problem",
    "Scene",
    "Validity",
    "WBox",
    "WCylinder",
    "WMesh",
    "WSphere",
    "dense_min_distance",
    "make_checker",
    "path_length",
    "plan",
    "planner_names",
    "pose_from_xyz_rpy",
    "register_planner",
    "shortcut",
    "smooth",
    "time_path",
    "unregister_planner",
    "validate_checker",
]

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

if TYPE_CHECKING:  # the names as static analysers and the API docs see them
    from .arm_checker import ArmChecker
    from .checker import DISTANCE_BOUNDS, Checker, CompiledKernel, validate_checker
    from .cspace_checker import CSpaceChecker
    from .motion import EdgeCheck, Validity, dense_min_distance
    from .obstacles import CBall, CBox, CPolygon, WBox, WCylinder, WMesh, WSphere, pose_from_xyz_rpy
    from .path_timing import PlannedTrajectory, time_path
    from .planner import plan
    from .planner_name import BUILTIN_PLANNERS
    from .problem import Problem, make_checker
    from .registry import PLANNERS, PlannerSpec, planner_names, register_planner, unregister_planner
    from .result import PlanResult, PlanStatus
    from .scene import DEFAULT_LINK_RADIUS, Scene
    from .shortening import path_length, shortcut, smooth
    from .tree import Outcome
