"""Performance indices along a joint trajectory ([ZhaChen, §3.3]), vectorised over samples.

- manipulability ``W = √det(J Jᵀ)`` (Yoshikawa; zero at singularities),
- condition index ``σmin / σmax`` ∈ [0, 1] (Angeles; keep it ≥ ε),
- joint-range margin: distance to the nearer position limit as a fraction of half the
  range (1 at mid-range, 0 on a limit, negative outside),
- torque ratio ``|τ| / τmax`` (inverse dynamics of the robot model).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..limits import JointLimits
from ..robot import Robot
from ..validation import FloatArray, as_float_array

__all__ = ["PerformanceIndices", "joint_range_margin", "performance_indices", "torque_ratio"]


def _q2(name: str, q: ArrayLike, dof: int) -> FloatArray:
    Q = as_float_array(name, q)
    if Q.ndim == 1:
        Q = Q[None]
    if Q.ndim != 2 or Q.shape[1] != dof:
        raise InvalidInput(f"wrong argument size: `{name}` must have shape (N, {dof}), got {Q.shape}")
    return Q


def joint_range_margin(q: ArrayLike, limits: JointLimits) -> FloatArray:
    """Margin to the joint position limits, ``min(q − q_min, q_max − q) / ((q_max − q_min)/2)``.

    Parameters
    ----------
    q : array_like, shape (N, dof) or (dof,)
        Joint positions, rad (m).
    limits : JointLimits
        Must define ``position_min`` and ``position_max``.

    Returns
    -------
    ndarray, shape (N, dof)
        1 at mid-range, 0 on a limit, < 0 outside; +inf for an unlimited joint.

    Raises
    ------
    InvalidInput
        The limits have no position range or ``q`` has the wrong shape.
    """
    if not isinstance(limits, JointLimits) or limits.position_min is None or limits.position_max is None:
        raise InvalidInput("`limits` must be JointLimits with position_min and position_max")
    Q = _q2("q", q, limits.dof)
    lo, hi = limits.position_min, limits.position_max
    half = (hi - lo) / 2.0
    with np.errstate(invalid="ignore", divide="ignore"):
        m = np.minimum(Q - lo, hi - Q) / half
    return np.where(np.isfinite(half) & (half > 0), m, np.inf)


def torque_ratio(robot: Robot, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> FloatArray:
    """``|τ| / τ_max`` per sample and joint (robot inverse dynamics; no friction), shape (N, dof).

    Raises
    ------
    InvalidInput
        The robot has no torque limits or no inertial parameters, or shapes disagree.
    """
    tau_max = robot.limits.torque
    if tau_max is None:
        raise InvalidInput(f"{robot.name} has no torque limits — give it JointLimits(torque=...)")
    Q, V, A = (_q2(n, v, robot.dof) for n, v in (("q", q), ("qd", qd), ("qdd", qdd)))
    if not Q.shape == V.shape == A.shape:
        raise InvalidInput(f"`q`, `qd`, `qdd` must share one shape, got {Q.shape}, {V.shape}, {A.shape}")
    return np.abs(robot.inverse_dynamics(Q, V, A)) / tau_max


@dataclass(frozen=True, slots=True, eq=False)
class PerformanceIndices:
    """Indices at N samples.

    Attributes
    ----------
    manipulability, condition_index : ndarray, shape (N,)
    range_margin : ndarray, shape (N, dof) or None
    torque_ratio : ndarray, shape (N, dof) or None
        ``None`` when not computable (no limits, no velocities or no dynamics).
    """

    manipulability: FloatArray
    condition_index: FloatArray
    range_margin: FloatArray | None
    torque_ratio: FloatArray | None

    def summary(self) -> dict[str, float | None]:
        """Worst values: min W, min CI, min margin, max torque ratio."""
        return {
            "min_manipulability": float(self.manipulability.min()),
            "min_condition_index": float(self.condition_index.min()),
            "min_range_margin": None if self.range_margin is None else float(self.range_margin.min()),
            "max_torque_ratio": None if self.torque_ratio is None else float(self.torque_ratio.max()),
        }


def performance_indices(robot: Robot, q: ArrayLike, *, qd: ArrayLike | None = None, qdd: ArrayLike | None = None,
                        axes: Sequence[str] | str | None = None) -> PerformanceIndices:
    """Every index of [ZhaChen, §3.3] along joint samples.

    Parameters
    ----------
    robot : Robot
    q : array_like, shape (N, dof)
        Joint positions, rad (m).
    qd, qdd : array_like, shape (N, dof), optional
        Velocities and accelerations for the torque ratio (rad/s, rad/s²).
    axes : optional
        Task-space rows for W and CI (default the robot's task axes, else the full pose).

    Returns
    -------
    PerformanceIndices

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.robot import load_robot
    >>> arm = load_robot("planar3r")
    >>> ix = performance_indices(arm, [[0.0, np.pi / 2, -np.pi / 2]])
    >>> round(float(ix.manipulability[0]), 12)      # l1·l2·|sin θ2|
    0.16
    """
    if not isinstance(robot, Robot):
        raise InvalidInput(f"`robot` must be a Robot, got {type(robot).__name__}")
    Q = _q2("q", q, robot.dof)
    ax = axes if axes is not None else (None if robot.task_axes is not None else "pose")
    W = np.asarray(robot.manipulability(Q, axes=ax), dtype=float).reshape(-1)
    CI = np.asarray(robot.condition_index(Q, axes=ax), dtype=float).reshape(-1)
    lim = robot.limits
    margin = (joint_range_margin(Q, lim) if lim.position_min is not None and lim.position_max is not None else None)
    ratio = None
    if qd is not None and qdd is not None and lim.torque is not None and robot.has_dynamics:
        ratio = torque_ratio(robot, Q, qd, qdd)
    return PerformanceIndices(W, CI, margin, ratio)
