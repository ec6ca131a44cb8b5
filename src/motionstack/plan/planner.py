"""The planning facade :func:`plan`: one call, any planner, a certified :class:`PlanResult`."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import numpy as np

from ..errors import InvalidInput
from .checker import Checker, validate_checker
from .problem import Problem, make_checker
from .registry import planner_spec
from .result import PlanResult, PlanStatus
from .scene import Scene
from .shortening import path_length, shortcut, smooth
from .tree import Outcome

__all__ = ["plan"]


def plan(scene: Scene, *, planner: str = "rrt-connect", seed: int = 0, time_limit: float = 5.0,
         simplify: bool = True, smoothing: int = 0, checker: Checker | None = None, **options: Any) -> PlanResult:
    """Plan a certified collision-free path from ``scene.start`` to ``scene.goal``.

    Parameters
    ----------
    scene : Scene
    planner : str
        A registered planner (:data:`motionstack.plan.PLANNERS`): ``rrt-connect``
        (default), ``rrt``, ``rrtstar``, ``prm``, ``lazy-prm``, ``potential``, ``grid``,
        or one added with :func:`motionstack.plan.register_planner`; or ``ompl:NAME``
        (``ompl:RRTConnect``, ``ompl:RRTstar``…, with the OMPL Python bindings installed;
        validity still certified here).
    seed : int
        Seed of every random choice (sampling, shortcutting): same seed, same result.
    time_limit : float
        Wall-time budget, s, for the search (shortcutting uses what is left, at least a
        tenth of it).
    simplify : bool
        Shortcut the raw path (certified partial shortcuts, :func:`motionstack.plan.shortcut`).
    smoothing : int
        Rounds of certified corner cutting after shortcutting (0: none).
    checker : Checker, optional
        The collision checker (:class:`motionstack.plan.Checker`); default
        :func:`motionstack.plan.make_checker` of the scene.
    **options
        The planner's declared options (``PLANNERS[planner].parameters``: ``range``,
        ``goal_bias``, ``max_nodes``, ``samples``, ``k``, ``resolution``, ``alpha``…);
        for ``ompl:NAME``, OMPL's parameters (``range=0.1`` calls ``setRange(0.1)``).

    Returns
    -------
    PlanResult
        ``status`` EXACT / APPROXIMATE / TIMEOUT / INFEASIBLE; the path is certified
        and ``clearance`` is its smallest certified distance.

    Raises
    ------
    InvalidInput
        Unknown planner (the registered ones are listed) or option (the planner's
        declared options and their defaults are listed), bad seed, time limit, smoothing
        or checker.

    Examples
    --------
    >>> from motionstack.plan import CBox, PlanStatus, Scene, plan
    >>> wall = [CBox([0.45, 0.0], [0.55, 0.8])]
    >>> res = plan(Scene.cspace([[0, 1], [0, 1]], wall, [0.1, 0.2], [0.9, 0.2]), seed=1)
    >>> res.status is PlanStatus.EXACT, res.clearance > 0
    (True, True)
    """
    if isinstance(planner, str) and planner.startswith("ompl:"):
        run: Callable[..., Outcome] = _ompl_run(planner[5:])   # OMPL checks its own parameters
    else:
        spec = planner_spec(planner)
        spec.check_options(options)
        run = spec.run
    if not isinstance(smoothing, int) or isinstance(smoothing, bool) or smoothing < 0:
        raise InvalidInput(f"`smoothing` must be an integer ≥ 0, got {smoothing!r}")
    if not isinstance(scene, Scene):
        raise InvalidInput(f"`scene` must be a Scene, got {type(scene).__name__}")
    checker = make_checker(scene) if checker is None else validate_checker(checker)
    if checker.kernel is not None:
        checker.kernel.warm_up()                  # kernel loading is not solve time
    problem = Problem(scene, seed=seed, time_limit=time_limit, checker=checker)
    outcome = run(problem, **options)
    stats = dict(outcome.stats)
    stats["search_time"] = problem.elapsed()
    path = outcome.path
    v = problem.validity
    clearance, length = 0.0, 0.0
    if path is not None:
        stats["raw_waypoints"] = int(path.shape[0])
        stats["raw_length"] = path_length(path)
        if simplify:
            budget = max(problem.deadline, time.perf_counter() + 0.1 * problem.time_limit)
            path = shortcut(v, path, problem.rng, deadline=budget)
        if smoothing:
            path = smooth(v, path, rounds=smoothing)
        final = v.path(path)                    # re-certify the path that is returned
        if not final.free:                      # cannot happen for certified edges; never hand it out
            return _result(problem, planner, PlanStatus.TIMEOUT, None, 0.0,
                           "internal: the path failed re-certification", stats, outcome)
        clearance = final.clearance
        length = path_length(path)
    stats["checks"] = v.state_checks
    stats["edges"] = v.edge_checks
    return _result(problem, planner, outcome.status, path, clearance, outcome.reason, stats, outcome, length)


def _result(problem: Problem, planner: str, status: PlanStatus, path: np.ndarray | None, clearance: float,
            reason: str, stats: dict, outcome: Outcome, length: float = 0.0) -> PlanResult:
    return PlanResult(status=status, path=path, clearance=float(clearance), length=float(length),
                      solve_time=problem.elapsed(), planner=planner, reason=reason, stats=stats, graph=outcome.graph)


def _ompl_run(name: str) -> Callable[..., Outcome]:
    from .ompl_backend import ompl_planner

    def run(problem: Problem, **parameters: float) -> Outcome:
        return ompl_planner(problem, name, **parameters)

    return run
