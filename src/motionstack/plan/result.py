"""What a planner returns: :class:`PlanStatus` and the immutable :class:`PlanResult`."""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import PlanningFailed
from ..validation import FloatArray
from .path_timing import PlannedTrajectory, time_path

if TYPE_CHECKING:
    from ..limits import JointLimits
    from ..robot import Robot

__all__ = ["PlanResult", "PlanStatus"]


class PlanStatus(enum.Enum):
    """How a planning run ended. Deliberately without truthiness: compare with ``is``.

    * ``EXACT`` — a certified path from start to goal;
    * ``APPROXIMATE`` — a certified path from the start to the reachable configuration
      nearest the goal (only when the caller asked for ``approximate=True``);
    * ``TIMEOUT`` — the time limit ended the search, no path;
    * ``INFEASIBLE`` — the problem has no solution the planner can represent (start or
      goal not free, or no connection exists at the planner's resolution).
    """

    EXACT = "exact"
    APPROXIMATE = "approximate"
    TIMEOUT = "timeout"
    INFEASIBLE = "infeasible"

    def __bool__(self) -> bool:
        raise TypeError("PlanStatus has no truth value: compare `res.status is PlanStatus.EXACT`")


@dataclass(frozen=True, slots=True, eq=False)
class PlanResult:
    """A planning result (spec → engine → result).

    Attributes
    ----------
    status : PlanStatus
    path : ndarray, shape (n, dof), or None
        Certified waypoints (after shortcutting unless disabled); None without a path.
    clearance : float
        Smallest certified distance to the obstacles along the path (joint units for
        C-space scenes, m for arms); 0 without a path.
    length : float
        C-space length of the path (sum of Euclidean edge lengths); 0 without a path.
    solve_time : float
        Wall time of the search and the shortening, s.
    planner : str
    reason : str
        Why the run ended (a sentence; always set).
    stats : Mapping
        Read-only: ``checks`` (configurations evaluated), ``edges`` (edges certified),
        ``nodes``, ``iterations``, ``raw_length`` (before shortcutting), ``raw_waypoints`` …
    graph : tuple of ndarrays, or None
        ``(nodes (k, dof), edges (m, 2) node indices)`` of the tree/roadmap, for figures
        (read-only arrays).
    """

    status: PlanStatus
    path: FloatArray | None
    clearance: float
    length: float
    solve_time: float
    planner: str
    reason: str
    stats: Mapping[str, Any] = field(default_factory=dict)
    graph: tuple[FloatArray, np.ndarray] | None = None

    def __post_init__(self) -> None:
        if self.path is not None:
            object.__setattr__(self, "path", _read_only(self.path, float))
        object.__setattr__(self, "stats", MappingProxyType(dict(self.stats)))
        if self.graph is not None:
            nodes, edges = self.graph
            object.__setattr__(self, "graph", (_read_only(nodes, float), _read_only(edges, np.intp)))

    def __reduce__(self) -> tuple:
        # the read-only mapping does not pickle: rebuild from a plain dict (process pools, Ray)
        return (PlanResult, (self.status, self.path, self.clearance, self.length, self.solve_time, self.planner,
                             self.reason, dict(self.stats), self.graph))

    def __bool__(self) -> bool:
        raise TypeError("PlanResult has no truth value: test `res.status is PlanStatus.EXACT` or call `res.unwrap()`")

    @property
    def solved(self) -> bool:
        """True for an ``EXACT`` result."""
        return self.status is PlanStatus.EXACT

    def unwrap(self) -> FloatArray:
        """The path of an ``EXACT`` result; otherwise raise :class:`PlanningFailed` carrying self.

        Raises
        ------
        PlanningFailed
            Status ``APPROXIMATE``, ``TIMEOUT`` or ``INFEASIBLE``; the message gives the reason.
        """
        if self.status is not PlanStatus.EXACT or self.path is None:
            raise PlanningFailed(f"{self.planner}: {self.status.name}: {self.reason}", result=self)
        return self.path

    def to_trajectory(self, *, robot: Robot | None = None, limits: JointLimits | None = None) -> PlannedTrajectory:
        """A timed joint trajectory along the certified path (see :func:`.path_timing.time_path`).

        Each straight edge is one jerk-limited (double-S, or trapezoidal without jerk
        limits) rest-to-rest motion shared by all joints, so the motion never leaves the
        certified polyline. The time-optimal, non-stop version (TOPP along a smoothed path)
        comes with the ``dynamics`` package.

        Parameters
        ----------
        robot : Robot, optional
            The robot whose limits time the path (when ``limits`` is not given).
        limits : JointLimits, optional
            Velocity and acceleration (jerk optional); default ``robot.limits``.

        Raises
        ------
        PlanningFailed
            The result has no exact path.
        InvalidInput
            No limits, or limits without velocity/acceleration, or of the wrong size.
        """
        return time_path(self.unwrap(), limits=limits, robot=robot)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields: status, planner, solve_time, length, clearance, waypoints, stats."""
        return {
            "status": self.status.name,
            "planner": self.planner,
            "solve_time": self.solve_time,
            "length": self.length,
            "clearance": self.clearance,
            "waypoints": [] if self.path is None else self.path.tolist(),
            "reason": self.reason,
            "stats": {k: (float(v) if isinstance(v, np.floating) else int(v) if isinstance(v, np.integer) else v)
                      for k, v in self.stats.items()},
        }

    def __repr__(self) -> str:
        n = 0 if self.path is None else self.path.shape[0]
        return (f"PlanResult({self.status.name}, planner={self.planner!r}, waypoints={n}, length={self.length:.4g}, "
                f"clearance={self.clearance:.4g}, solve_time={self.solve_time:.4g} s)")


def _read_only(a: np.ndarray, dtype: type) -> np.ndarray:
    out = np.array(a, dtype=dtype)
    out.setflags(write=False)
    return out
