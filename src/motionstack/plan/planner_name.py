"""The names of the built-in planners, as a ``Literal`` (light: no numpy, no planner imported).

The registry (:data:`motionstack.plan.PLANNERS`) holds these planners under these names,
and the command line offers them (``motionstack plan --planner``) from this same
``Literal``, without importing the planners.
"""

from __future__ import annotations

from typing import Literal, get_args

__all__ = ["BUILTIN_PLANNERS", "PlannerName"]

#: A built-in planner of :func:`motionstack.plan.plan` (besides ``"ompl:NAME"`` and planners
#: registered with :func:`motionstack.plan.register_planner`).
PlannerName = Literal["rrt-connect", "rrt", "rrtstar", "prm", "lazy-prm", "potential", "grid"]
#: The values of :data:`PlannerName`, in the registry's order.
BUILTIN_PLANNERS: tuple[str, ...] = get_args(PlannerName)
