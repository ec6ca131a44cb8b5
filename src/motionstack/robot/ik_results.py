"""What inverse kinematics returns: one solution, a batch of solutions, a numeric result."""

from __future__ import annotations

import enum
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from typing import overload

import numpy as np

from ..errors import InvalidInput, Unreachable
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


@dataclass(frozen=True, slots=True, eq=False, init=False)
class IKSolutions(Sequence[IKSolution]):
    """The closed-form solutions of one pose (an immutable sequence of :class:`IKSolution`), and why if none.

    What :meth:`Robot.ik <motionstack.robot.Robot.ik>` returns, with or without ``config``:
    the solutions that exist, possibly none. An empty result carries the ``reason`` (the
    pose is outside the workspace by so much, the configuration is not available there,
    or every solution violates the joint limits — with the violations);
    :meth:`unwrap` is the single-answer form that raises it.

    It has no truth value (``if sols:`` raises :class:`TypeError`): test
    ``len(sols) == 0`` or ``sols.reason is not None``, or call :meth:`unwrap`.

    Parameters
    ----------
    solutions : iterable of IKSolution
        In the solver's configuration order (kept as a tuple).
    reason : str, optional
        Why there is no solution; required exactly when ``solutions`` is empty.

    Attributes
    ----------
    solutions : tuple of IKSolution
    reason : str or None

    Raises
    ------
    InvalidInput
        ``reason`` is given with solutions, or missing without any.

    Examples
    --------
    >>> from motionstack.robot import load_robot
    >>> from motionstack.spatial import make_pose
    >>> sols = load_robot("planar2r").ik(make_pose(p=[1.0, 0.0, 0.0]))
    >>> len(sols), sols.reason
    (0, 'pose is unreachable for planar2r: it lies 0.2 m outside the workspace (position [1.0, 0.0, 0.0] m in the world)')
    """

    solutions: tuple[IKSolution, ...]
    reason: str | None

    def __init__(self, solutions: Iterable[IKSolution] = (), reason: str | None = None) -> None:
        sols = tuple(solutions)
        if (reason is None) == (len(sols) == 0):
            raise InvalidInput("IKSolutions: give a `reason` exactly when there is no solution "
                               f"(got {len(sols)} solutions and reason={reason!r})")
        object.__setattr__(self, "solutions", sols)
        object.__setattr__(self, "reason", reason)

    @overload
    def __getitem__(self, index: int) -> IKSolution: ...
    @overload
    def __getitem__(self, index: slice) -> tuple[IKSolution, ...]: ...

    def __getitem__(self, index: int | slice) -> IKSolution | tuple[IKSolution, ...]:
        return self.solutions[index]

    def __len__(self) -> int:
        return len(self.solutions)

    def __iter__(self) -> Iterator[IKSolution]:
        return iter(self.solutions)

    def __bool__(self) -> bool:
        raise TypeError("IKSolutions has no truth value: test `len(sols) == 0` (then `sols.reason` says why) "
                        "or call `sols.unwrap()` for the first solution's `q`")

    def unwrap(self) -> FloatArray:
        """The joint vector ``q`` of the first solution (in the solver's configuration order).

        Returns
        -------
        ndarray, shape (dof,)
            Joint positions, rad (m for prismatic joints); ``sols[0].q``. The whole first
            solution (its configuration, residuals) is ``sols[0]``.

        Raises
        ------
        Unreachable
            There is none; the message is :attr:`reason` and ``error.result`` is this result.
        """
        if not self.solutions:
            raise Unreachable(str(self.reason), result=self)
        return self.solutions[0].q

    def __repr__(self) -> str:
        if not self.solutions:
            return f"IKSolutions([], reason={self.reason!r})"
        return "IKSolutions([" + ", ".join(repr(s) for s in self.solutions) + "])"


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

    def __bool__(self) -> bool:
        raise TypeError("NumericIKResult has no truth value: test `res.status is IKStatus.CONVERGED` "
                        "or call `res.unwrap()` for `q`")

    def unwrap(self) -> FloatArray:
        """The joint vector ``q`` of a converged solve.

        Returns
        -------
        ndarray, shape (dof,)
            Joint positions, rad (m for prismatic joints).

        Raises
        ------
        Unreachable
            The solve did not converge; ``error.result`` is this result (its ``q`` is the
            best configuration found).
        """
        if self.status is IKStatus.CONVERGED:
            return self.q
        raise Unreachable(
            f"numeric IK did not converge after {self.iterations} iterations and "
            f"{self.restarts} restarts: best position error {self.position_error:.3g} m, "
            f"orientation error {self.orientation_error:.3g} rad — the pose may be outside "
            "the workspace or the joint limits; try another `q_seed` or more `restarts`",
            result=self,
        )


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
