"""Obstacle-avoiding planning in configuration space, certified collision-free.

* :class:`Scene` — C-space boxes/balls/polygons, or an arm among workspace solids, from
  Python or YAML (:func:`motionstack.io.load_scene`);
* collision distances by exact geometry (C-space) or coal through pinocchio (arms);
* certified edges (:class:`Validity`): a bound on how far any robot point moves, against
  the distance to the obstacles, with bisection — never "the samples were free";
* planners (:func:`plan`): ``rrt-connect``, ``rrt``, ``rrtstar``, ``prm``, ``lazy-prm``,
  ``potential``, ``grid`` (the potential-threshold planner of [Chowdhury, Q. 4]), ``ompl:NAME``;
* :class:`PlanResult` with a status (no truthiness), the path, its certified clearance,
  ``unwrap()`` and ``to_trajectory(limits)``.

Examples
--------
>>> from motionstack.plan import CBox, PlanStatus, Scene, plan
>>> walls = [CBox([0.48, 0.0], [0.52, 0.79]), CBox([0.48, 0.81], [0.52, 1.0])]
>>> scene = Scene.cspace([[0, 1], [0, 1]], walls, [0.1, 0.5], [0.9, 0.5])
>>> res = plan(scene, "rrt-connect", seed=1, time_limit=5.0)
>>> res.status is PlanStatus.EXACT and res.clearance > 0.0
True
"""

from .motion import EdgeCheck, Validity, dense_min_distance
from .obstacles import CBall, CBox, CPolygon, WBox, WCylinder, WMesh, WSphere
from .path_timing import PlannedTrajectory, time_path
from .planner import PLANNERS, plan
from .problem import Problem, make_checker
from .result import PlanResult, PlanStatus
from .scene import Scene
from .shortcut import path_length, shortcut, smooth

__all__ = [
    "PLANNERS",
    "CBall",
    "CBox",
    "CPolygon",
    "EdgeCheck",
    "PlanResult",
    "PlanStatus",
    "PlannedTrajectory",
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
    "shortcut",
    "smooth",
    "time_path",
]
