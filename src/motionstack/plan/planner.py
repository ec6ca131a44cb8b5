"""The planning facade :func:`plan`: one call, any planner, a certified :class:`PlanResult`."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import numpy as np

from ..errors import InvalidInput
from ._kernels import warm_up
from .problem import Problem
from .result import PlanResult, PlanStatus
from .scene import Scene
from .shortcut import path_length, shortcut, smooth
from .tree import Outcome

__all__ = ["PLANNERS", "plan"]

#: Planner names accepted by :func:`plan` (plus ``"ompl:NAME"`` when OMPL is installed).
PLANNERS: tuple[str, ...] = ("rrt-connect", "rrt", "rrtstar", "prm", "lazy-prm", "potential", "grid")


_ENGINES: dict[str, tuple[str, str]] = {
    "rrt-connect": ("rrt", "rrt_connect"), "rrt": ("rrt", "rrt"), "rrtstar": ("rrt", "rrt_star"),
    "prm": ("prm", "prm"), "lazy-prm": ("prm", "lazy_prm"), "potential": ("potential", "potential_field"),
    "grid": ("grid", "grid_planner"),
}


def _engine(name: str) -> Callable[..., Outcome]:
    import importlib

    module, function = _ENGINES[name]
    return getattr(importlib.import_module(f"{__package__}.{module}"), function)


def plan(scene: Scene, planner: str = "rrt-connect", *, seed: int = 0, time_limit: float = 5.0,
         simplify: bool = True, smoothing: int = 0, **options: Any) -> PlanResult:
    """Plan a certified collision-free path from ``scene.start`` to ``scene.goal``.

    Parameters
    ----------
    scene : Scene
    planner : str
        ``rrt-connect`` (default), ``rrt``, ``rrtstar``, ``prm``, ``lazy-prm``,
        ``potential``, ``grid``, or ``ompl:NAME`` (``ompl:RRTConnect``, ``ompl:RRTstar``…,
        with the OMPL Python bindings installed; validity still certified here).
    seed : int
        Seed of every random choice (sampling, shortcutting): same seed, same result.
    time_limit : float
        Wall-time budget, s, for the search (shortcutting uses what is left, at least a
        tenth of it).
    simplify : bool
        Shortcut the raw path (certified partial shortcuts, :func:`.shortcut.shortcut`).
    smoothing : int
        Rounds of certified corner cutting after shortcutting (0: none).
    **options
        Planner options (``range``, ``goal_bias``, ``max_nodes``, ``samples``, ``k``,
        ``resolution``, ``alpha``, ``beta``…; see each planner). Unknown ones raise.

    Returns
    -------
    PlanResult
        ``status`` EXACT / APPROXIMATE / TIMEOUT / INFEASIBLE; the path is certified
        and ``clearance`` is its smallest certified distance.

    Raises
    ------
    InvalidInput
        Unknown planner or option, bad seed or time limit.

    Examples
    --------
    >>> from motionstack.plan import CBox, PlanStatus, Scene, plan
    >>> wall = [CBox([0.45, 0.0], [0.55, 0.8])]
    >>> res = plan(Scene.cspace([[0, 1], [0, 1]], wall, [0.1, 0.2], [0.9, 0.2]), seed=1)
    >>> res.status is PlanStatus.EXACT, res.clearance > 0
    (True, True)
    """
    if not isinstance(planner, str):
        raise InvalidInput(f"`planner` must be a string, got {planner!r}")
    if not isinstance(smoothing, int) or isinstance(smoothing, bool) or smoothing < 0:
        raise InvalidInput(f"`smoothing` must be an integer ≥ 0, got {smoothing!r}")
    if isinstance(scene, Scene) and not scene.is_arm:
        warm_up()                                 # kernel loading is not solve time
    problem = Problem(scene, seed=seed, time_limit=time_limit)
    if planner.startswith("ompl:"):
        from .ompl_backend import ompl_planner

        run: Callable[..., Outcome] = lambda p, **kw: ompl_planner(p, planner[5:], **kw)  # noqa: E731
    else:
        if planner not in _ENGINES:
            raise InvalidInput(f"unknown `planner` {planner!r}; choose one of: {', '.join(PLANNERS)}, ompl:NAME")
        run = _engine(planner)
    try:
        outcome = run(problem, **options)
    except TypeError as exc:
        if "unexpected keyword" in str(exc):
            bad = str(exc).split("'")[1] if "'" in str(exc) else "?"
            raise InvalidInput(f"planner {planner!r} has no option `{bad}`") from None
        raise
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
            return _result(problem, planner, PlanStatus.TIMEOUT, None, 0.0, "internal: the path failed re-certification", stats, outcome)
        clearance = final.clearance
        length = path_length(path)
    stats["checks"] = v.state_checks
    stats["edges"] = v.edge_checks
    return _result(problem, planner, outcome.status, path, clearance, outcome.reason, stats, outcome, length)


def _result(problem: Problem, planner: str, status: PlanStatus, path: np.ndarray | None, clearance: float,
            reason: str, stats: dict, outcome: Outcome, length: float = 0.0) -> PlanResult:
    return PlanResult(status=status, path=path, clearance=float(clearance), length=float(length),
                      solve_time=problem.elapsed(), planner=planner, reason=reason, stats=stats, graph=outcome.graph)
