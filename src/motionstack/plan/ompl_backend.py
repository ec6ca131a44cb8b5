"""Optional OMPL backend: ``plan(scene, planner="ompl:RRTConnect")`` and friends.

OMPL's geometric planners (``pip install ompl``, the official Python bindings) search a
``RealVectorStateSpace`` over the scene bounds; state validity and — unlike OMPL's own
discrete motion validator — **motion validity are ours** (:class:`Validity`, certified),
so OMPL's paths are as certified as ours and the comparison is about search only.
"""

from __future__ import annotations

import numpy as np

from ..errors import InvalidInput
from .problem import Problem
from .result import PlanStatus
from .rrt import _endpoints, _stats
from .tree import Outcome

__all__ = ["import_ompl", "ompl_planner"]


def import_ompl():  # noqa: ANN201
    """``(ompl.base, ompl.geometric, ompl.util)``, or InvalidInput saying how to install it."""
    try:
        from ompl import base as ob
        from ompl import geometric as og
        from ompl import util as ou
    except ImportError as exc:
        raise InvalidInput("`planner` 'ompl:…' needs the OMPL Python bindings, which are not installed — "
                           "hint: pip install ompl (or pip install 'motionstack[ompl]')") from exc
    ou.setLogLevel(ou.LogLevel.LOG_NONE)
    return ob, og, ou


def ompl_planner(problem: Problem, name: str, **options: float) -> Outcome:
    """Run OMPL's geometric planner ``name`` (e.g. ``RRTConnect``, ``RRTstar``, ``PRM``, ``BITstar``).

    ``options`` are OMPL planner parameters, set through the planner's setters
    (``range=0.1`` calls ``setRange(0.1)``). The seed seeds OMPL's global RNG.
    """
    ob, og, ou = import_ompl()
    ou.RNG.setSeed(int(problem.rng.integers(1, 2**31 - 1))) if hasattr(ou, "RNG") else None
    cls = getattr(og, name, None)
    if cls is None or not isinstance(cls, type) or not issubclass(cls, ob.Planner):
        known = sorted(n for n in dir(og) if isinstance(getattr(og, n), type) and issubclass(getattr(og, n), ob.Planner)
                       and n != "Planner")
        raise InvalidInput(f"unknown OMPL planner {name!r}; OMPL offers: {', '.join(known[:25])}…")
    ends = _endpoints(problem)
    if isinstance(ends, Outcome):
        return ends
    dof = problem.dof
    v = problem.validity
    space = ob.RealVectorStateSpace(dof)
    bounds = ob.RealVectorBounds(dof)
    for i in range(dof):
        bounds.setLow(i, float(problem.lower[i]))
        bounds.setHigh(i, float(problem.upper[i]))
    space.setBounds(bounds)
    ss = og.SimpleSetup(space)
    si = ss.getSpaceInformation()

    def as_array(s) -> np.ndarray:  # noqa: ANN001
        return np.array([s[i] for i in range(dof)])

    ss.setStateValidityChecker(lambda s: bool(v.free(as_array(s)[None])[0]))

    class Certified(ob.MotionValidator):
        def checkMotion(self, s1, s2, *rest) -> bool:  # noqa: ANN001, ANN002, N802
            return v.edge(as_array(s1), as_array(s2)).free

    validator = Certified(si)
    si.setMotionValidator(validator)
    start, goal = space.allocState(), space.allocState()
    for i in range(dof):
        start[i], goal[i] = float(problem.start[i]), float(problem.goal[i])
    ss.setStartAndGoalStates(start, goal)
    planner = cls(si)
    for key, value in options.items():                 # e.g. range=0.1 -> planner.setRange(0.1)
        setter = getattr(planner, "set" + key[:1].upper() + key[1:], None)
        if setter is None:
            raise InvalidInput(f"OMPL planner {name} has no parameter `{key}`")
        setter(value)
    ss.setPlanner(planner)
    remaining = max(problem.deadline - __import__("time").perf_counter(), 1e-3)
    solved = ss.solve(remaining)
    exact = bool(ss.haveExactSolutionPath())
    stats = _stats(problem, 0, 0) | {"ompl_status": str(solved)}
    if not exact:
        return Outcome(PlanStatus.TIMEOUT, None, f"OMPL {name}: {solved} within {problem.time_limit:g} s", stats)
    p = ss.getSolutionPath()
    path = np.array([as_array(p.getState(i)) for i in range(p.getStateCount())])
    return Outcome(PlanStatus.EXACT, path, f"OMPL {name}: exact solution (certified motion validator)", stats)
