"""What inverse kinematics returns: one solution, a batch of solutions, a numeric result."""

from __future__ import annotations

import enum
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from ..errors import Unreachable
from ..validation import FloatArray
from .configuration import Configuration

__all__ = ["IKBatch", "IKSolution", "IKSolutions", "IKStatus", "NumericIKBatch", "NumericIKResult"]


@dataclass(frozen=True, slots=True, eq=False)
class IKSolution:
    """One closed-form inverse-kinematics solution.

    Attributes
    ----------
    q : ndarray, shape (dof,)
        Joint positions, rad (m for prismatic joints), within the robot's limits.
    config : Configuration
        The branch this solution lies on (shoulder, elbow, wrist flags).
    singular : bool
        The solution is at (within :data:`~motionstack.robot.SINGULARITY_SINE` of) a
        kinematic singularity: some joints are then not determined by the pose (e.g. q4
        and q6 when q5 = 0 — only their sum is) and velocities near it are unbounded.
    position_error : float
        ‖p(fk(q)) − p_target‖, m (the position residual of the solution).
    orientation_error : float
        Rotation angle between fk(q) and the target, rad (0 for position-only solvers).
    condition_index : float
        σmin/σmax of the task Jacobian at ``q`` ([ZhaChen, §3.3.1]); small near singularities.
    """

    q: FloatArray
    config: Configuration
    singular: bool
    position_error: float
    orientation_error: float
    condition_index: float

    def __repr__(self) -> str:
        return (f"IKSolution(q={np.array2string(self.q, precision=6, separator=', ')}, "
                f"config='{self.config}', singular={self.singular}, "
                f"position_error={self.position_error:.2e})")


class IKSolutions(list):
    """The closed-form solutions of one pose (a list of :class:`IKSolution`), and why if none.

    What :meth:`Robot.ik <motionstack.robot.Robot.ik>` returns, with or without ``config``:
    the solutions that exist, possibly none. An empty result carries the ``reason`` (the
    pose is outside the workspace by so much, the configuration is not available there,
    or every solution violates the joint limits — with the violations);
    :meth:`unwrap` is the single-answer form that raises it.

    Parameters
    ----------
    solutions : iterable of IKSolution
        In the solver's configuration order.
    reason : str, optional
        Why there is no solution; required exactly when ``solutions`` is empty.

    Examples
    --------
    >>> from motionstack.robot import load
    >>> from motionstack.spatial import make_pose
    >>> sols = load("planar2r").ik(make_pose(p=[1.0, 0.0, 0.0]))
    >>> len(sols), sols.reason
    (0, 'pose is unreachable for planar2r: it lies 0.2 m outside the workspace (position [1.0, 0.0, 0.0] m in the world)')
    """

    __slots__ = ("reason",)

    def __init__(self, solutions: Iterable[IKSolution] = (), reason: str | None = None) -> None:
        super().__init__(solutions)
        if (reason is None) == (len(self) == 0):
            raise ValueError("IKSolutions: give a `reason` exactly when there is no solution")
        self.reason = reason

    def unwrap(self) -> IKSolution:
        """The first solution (in the solver's configuration order).

        Returns
        -------
        IKSolution

        Raises
        ------
        Unreachable
            There is none; the message is :attr:`reason`.
        """
        if not self:
            raise Unreachable(self.reason)
        return self[0]

    def __repr__(self) -> str:
        if not self:
            return f"IKSolutions([], reason={self.reason!r})"
        return "IKSolutions([" + ", ".join(repr(s) for s in self) + "])"


@dataclass(frozen=True, slots=True, eq=False)
class IKBatch:
    """Closed-form solutions of N poses, every branch at once.

    Attributes
    ----------
    q : ndarray, shape (N, B, dof)
        Solution of pose ``n`` on branch ``b``; meaningful where ``reachable[n, b]``.
    configs : tuple of Configuration, length B
        The branch of each column.
    reachable : ndarray of bool, shape (N, B)
        The pose is geometrically reachable on this branch.
    within_limits : ndarray of bool, shape (N, B)
        The solution respects the joint position limits.
    singular : ndarray of bool, shape (N, B)
        The solution is at a kinematic singularity (see :class:`IKSolution`).
    """

    q: FloatArray
    configs: tuple[Configuration, ...]
    reachable: np.ndarray
    within_limits: np.ndarray
    singular: np.ndarray

    @property
    def valid(self) -> np.ndarray:
        """``reachable & within_limits``, shape (N, B)."""
        return self.reachable & self.within_limits

    def select(self, config: str | Configuration) -> tuple[FloatArray, np.ndarray]:
        """The first branch matching ``config``: ``q`` of shape (N, dof) and ``valid`` (N,).

        When ``config`` leaves flags unspecified, each pose takes the first valid branch
        among those that match (in the order of :attr:`configs`).
        """
        want = Configuration.parse(config)
        cols = [b for b, c in enumerate(self.configs) if want.matches(c)]
        valid = self.valid[:, cols]
        first = np.argmax(valid, axis=1)
        pick = np.asarray(cols)[first]
        q = self.q[np.arange(self.q.shape[0]), pick]
        return q, valid.any(axis=1)


class IKStatus(enum.Enum):
    """Outcome of a numeric inverse-kinematics solve (no truthiness: compare explicitly)."""

    CONVERGED = "converged"
    """The error is below both tolerances."""
    NOT_CONVERGED = "not_converged"
    """Every restart hit the iteration limit; ``q`` is the best configuration found."""

    def __bool__(self) -> bool:
        raise TypeError("IKStatus has no truth value; compare with IKStatus.CONVERGED")


@dataclass(frozen=True, slots=True, eq=False)
class NumericIKResult:
    """Result of :meth:`Robot.ik_numeric`.

    Attributes
    ----------
    status : IKStatus
    q : ndarray, shape (dof,)
        Best configuration found (within the joint limits).
    position_error : float
        m. orientation_error : float — rad (0 in position-only mode).
    iterations : int
        Total iterations over all attempts.
    restarts : int
        Random restarts used (0 when the seed converged).
    """

    status: IKStatus
    q: FloatArray
    position_error: float
    orientation_error: float
    iterations: int
    restarts: int

    def unwrap(self) -> FloatArray:
        """``q`` if converged, else raise :class:`~motionstack.Unreachable` carrying this result."""
        if self.status is IKStatus.CONVERGED:
            return self.q
        err = Unreachable(
            f"numeric IK did not converge after {self.iterations} iterations and "
            f"{self.restarts} restarts: best position error {self.position_error:.3g} m, "
            f"orientation error {self.orientation_error:.3g} rad — the pose may be outside "
            "the workspace or the joint limits; try another `q_seed` or more `restarts`"
        )
        err.result = self  # type: ignore[attr-defined]
        raise err


@dataclass(frozen=True, slots=True, eq=False)
class NumericIKBatch:
    """Result of :meth:`Robot.ik_numeric_batch` for N poses.

    Attributes
    ----------
    q : ndarray, shape (N, dof)
        Converged (or best) configurations, within the joint limits.
    converged : ndarray of bool, shape (N,)
    position_error, orientation_error : ndarray, shape (N,)
        Residuals, m and rad.
    iterations : ndarray of int, shape (N,)
        Iterations spent on each pose over all attempts.
    """

    q: FloatArray
    converged: np.ndarray
    position_error: FloatArray
    orientation_error: FloatArray
    iterations: np.ndarray

    @property
    def success_rate(self) -> float:
        """Fraction of poses that converged."""
        return float(np.mean(self.converged)) if self.converged.size else 1.0
