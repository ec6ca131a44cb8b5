"""The planner registry: each planner with its declared parameters and their defaults.

A planner is a function ``run(problem, *, option=default, …) -> Outcome`` of a
:class:`~motionstack.plan.Problem` (the scene's validity, seeded samples, the clock). Its
**keyword-only parameters are its declared options**: :class:`PlannerSpec` reads them, and
their defaults, from the function's signature — one source of truth, nothing to keep in
step. :func:`motionstack.plan.plan` looks the planner up here, refuses an option the
planner does not declare (naming it and listing the declared ones), and refuses an unknown
planner (listing the registered ones). ``"ompl:NAME"`` is OMPL's planner ``NAME``
(:mod:`motionstack.plan.ompl_backend`), outside the registry: OMPL declares its own
parameters.

Examples
--------
>>> from motionstack.plan import PLANNERS
>>> dict(PLANNERS["prm"].parameters)
{'samples': 100, 'k': 10, 'max_nodes': 20000}

A planner of one's own — the straight edge, when it is free:

>>> import numpy as np
>>> from motionstack.plan import Outcome, PlannerSpec, PlanStatus, register_planner, unregister_planner
>>> def straight(problem, *, note="straight"):
...     free = problem.validity.edge(problem.start, problem.goal).free
...     path = np.stack([problem.start, problem.goal]) if free else None
...     return Outcome(PlanStatus.EXACT if free else PlanStatus.INFEASIBLE, path, note)
>>> spec = register_planner(PlannerSpec(name="straight", run=straight, summary="the straight edge"))
>>> dict(spec.parameters)
{'note': 'straight'}
>>> _ = unregister_planner("straight")
"""

from __future__ import annotations

import difflib
import inspect
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from ..errors import InvalidInput
from .grid import grid_planner
from .planner_name import BUILTIN_PLANNERS
from .potential import potential_field
from .prm import lazy_prm, prm
from .rrt import rrt, rrt_connect, rrt_star
from .tree import Outcome

__all__ = ["PLANNERS", "PLAN_OPTIONS", "PlannerSpec", "planner_names", "planner_spec", "register_planner",
           "unregister_planner"]

#: The options of :func:`motionstack.plan.plan` itself, shared by every planner: no planner
#: may declare a parameter of these names.
PLAN_OPTIONS: tuple[str, ...] = ("planner", "seed", "time_limit", "simplify", "smoothing", "checker")


@dataclass(frozen=True, slots=True, kw_only=True)
class PlannerSpec:
    """A planner: its name, the function that runs it, its declared parameters, a summary.

    Attributes
    ----------
    name : str
        The name :func:`motionstack.plan.plan` takes (``planner="rrt-connect"``).
    run : callable
        ``run(problem, *, option=default, …) -> Outcome``: the problem positional, every
        option keyword-only with a default.
    summary : str
        One line for listings (default: the first line of ``run``'s docstring).
    parameters : Mapping[str, Any]
        Read-only, derived from ``run``'s signature: each option's name and default.

    Raises
    ------
    InvalidInput
        A bad name (empty, with spaces, or ``ompl:…``), a ``run`` that is not callable, or a
        signature that is not ``(problem, *, option=default, …)`` (the parameter is named).
    """

    name: str
    run: Callable[..., Outcome]
    summary: str = ""
    parameters: Mapping[str, Any] = field(init=False)

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name or self.name != self.name.strip() or " " in self.name:
            raise InvalidInput(f"`name` of a planner must be a non-empty word, got {self.name!r}")
        if self.name.startswith("ompl:"):
            raise InvalidInput(f"`name` {self.name!r}: names `ompl:…` are OMPL's planners")
        if not callable(self.run):
            raise InvalidInput(f"`run` of planner {self.name!r} must be callable, got {type(self.run).__name__}")
        object.__setattr__(self, "parameters", MappingProxyType(_declared_parameters(self.name, self.run)))
        if not self.summary:
            doc = inspect.getdoc(self.run) or ""
            object.__setattr__(self, "summary", doc.split("\n\n")[0].replace("\n", " ").strip())

    def describe_parameters(self) -> str:
        """The declared parameters as ``name=default, …`` (``none`` when there are none)."""
        return ", ".join(f"{k}={v!r}" for k, v in self.parameters.items()) or "none"

    def check_options(self, options: Mapping[str, Any]) -> None:
        """Refuse an option the planner does not declare, naming it and listing the declared ones.

        Raises
        ------
        InvalidInput
            An unknown option (with the nearest declared name when one is close).
        """
        unknown = [k for k in options if k not in self.parameters]
        if unknown:
            bad = unknown[0]
            near = difflib.get_close_matches(bad, list(self.parameters), n=1)
            hint = f" (did you mean `{near[0]}`?)" if near else ""
            raise InvalidInput(f"planner {self.name!r} has no option `{bad}`{hint}; its options (with defaults): "
                               f"{self.describe_parameters()}; plan's own: {', '.join(PLAN_OPTIONS[1:])}")


def _declared_parameters(name: str, run: Callable[..., Any]) -> dict[str, Any]:
    try:
        params = list(inspect.signature(run).parameters.values())
    except (TypeError, ValueError) as exc:
        raise InvalidInput(f"`run` of planner {name!r} has no readable signature: {exc}") from None
    positional = (inspect.Parameter.POSITIONAL_ONLY, inspect.Parameter.POSITIONAL_OR_KEYWORD)
    if not params or params[0].kind not in positional or params[0].default is not inspect.Parameter.empty:
        raise InvalidInput(f"`run` of planner {name!r} must take the problem as its first, positional "
                           "parameter: run(problem, *, option=default, …)")
    declared = {}
    for p in params[1:]:
        if p.kind is not inspect.Parameter.KEYWORD_ONLY or p.default is inspect.Parameter.empty:
            raise InvalidInput(f"`run` of planner {name!r}: parameter `{p.name}` must be keyword-only with a default "
                               "(run(problem, *, option=default, …)), so that it is a declared option")
        if p.name in PLAN_OPTIONS:
            raise InvalidInput(f"`run` of planner {name!r}: parameter `{p.name}` is an option of plan() itself; "
                               "rename it")
        declared[p.name] = p.default
    return declared


_REGISTRY: dict[str, PlannerSpec] = {}
#: The registered planners by name (read-only view; :func:`register_planner` adds to it).
PLANNERS: Mapping[str, PlannerSpec] = MappingProxyType(_REGISTRY)


def register_planner(spec: PlannerSpec, *, replace: bool = False) -> PlannerSpec:
    """Add ``spec`` to :data:`PLANNERS` under ``spec.name``, and return it.

    Raises
    ------
    InvalidInput
        Not a :class:`PlannerSpec`, or the name is taken and ``replace`` is False; a
        built-in planner is never replaced.
    """
    if not isinstance(spec, PlannerSpec):
        raise InvalidInput(f"`spec` must be a PlannerSpec, got {type(spec).__name__}")
    if spec.name in _REGISTRY and (not replace or spec.name in BUILTIN_PLANNERS):
        why = "a built-in planner" if spec.name in BUILTIN_PLANNERS else "already registered (pass replace=True)"
        raise InvalidInput(f"planner {spec.name!r} is {why}")
    _REGISTRY[spec.name] = spec
    return spec


def unregister_planner(name: str) -> PlannerSpec:
    """Remove the planner ``name`` registered by :func:`register_planner`, and return its spec.

    Raises
    ------
    InvalidInput
        A built-in planner, or a name that is not registered.
    """
    if name in BUILTIN_PLANNERS:
        raise InvalidInput(f"planner {name!r} is a built-in planner; it cannot be removed")
    if name not in _REGISTRY:
        raise InvalidInput(f"planner {name!r} is not registered; registered: {', '.join(_REGISTRY)}")
    return _REGISTRY.pop(name)


def planner_names() -> tuple[str, ...]:
    """The names of the registered planners: the built-ins first, then in registration order."""
    return tuple(_REGISTRY)


def planner_spec(name: str) -> PlannerSpec:
    """The registered planner ``name``.

    Raises
    ------
    InvalidInput
        Not a string, or not registered: the message lists the registered planners (and
        the nearest name when one is close).
    """
    if not isinstance(name, str):
        raise InvalidInput(f"`planner` must be a string, got {name!r}")
    spec = _REGISTRY.get(name)
    if spec is None:
        near = difflib.get_close_matches(name, list(_REGISTRY), n=1)
        hint = f" (did you mean {near[0]!r}?)" if near else ""
        raise InvalidInput(f"unknown `planner` {name!r}{hint}; choose one of: {', '.join(_REGISTRY)}, "
                           "or ompl:NAME (OMPL's planner NAME)")
    return spec


for _spec in (
    PlannerSpec(name="rrt-connect", run=rrt_connect, summary="bidirectional RRT with the greedy CONNECT heuristic"),
    PlannerSpec(name="rrt", run=rrt, summary="single-tree RRT from the start with goal bias"),
    PlannerSpec(name="rrtstar", run=rrt_star, summary="RRT*: asymptotically optimal in path length"),
    PlannerSpec(name="prm", run=prm, summary="probabilistic roadmap, batched rounds of samples"),
    PlannerSpec(name="lazy-prm", run=lazy_prm, summary="lazy PRM: certify only the candidate path's edges"),
    PlannerSpec(name="potential", run=potential_field,
                summary="artificial potential field with random-walk escapes from local minima"),
    PlannerSpec(name="grid", run=grid_planner, summary="the potential-threshold grid planner of [Chowdhury, Q. 4]"),
):
    _REGISTRY[_spec.name] = _spec
del _spec
