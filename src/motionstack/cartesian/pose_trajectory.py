"""The pose-trajectory protocol and the samples it returns (the Cartesian twin of
:mod:`motionstack.trajectory`).

Every timed Cartesian motion in motionstack — a planned path with an orientation
(:class:`~motionstack.cartesian.TimedPosePath`), an over-fly transition
(:class:`~motionstack.cartesian.Transition`), two motions over-flown
(:class:`~motionstack.cartesian.OverflownPoses`) or any of them slowed down
(:class:`TimeScaledPose`) — has ``duration`` (s) and a vectorised ``sample(t)`` returning
:class:`PoseSamples`: position, velocity, acceleration and jerk of the tool point,
rotation, angular velocity and angular acceleration, all in the world frame. Times
outside ``[0, duration]`` clamp to the end states.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..trajectory import Samples, Trajectory
from ..validation import FloatArray, as_positive_scalar, as_times

__all__ = ["POSE_DOF", "PoseSamples", "PoseTrajectory", "TimeScaledPose", "TimeWarp", "TimeWarpedPose"]


#: The number of coordinates of a pose trajectory (a rigid-body pose: 3 of position, 3 of rotation).
POSE_DOF = 6


@dataclass(frozen=True, slots=True, eq=False)
class PoseSamples(Samples):
    """Sampled tool poses (world frame), on the shared samples base (``t`` and named channels).

    Attributes
    ----------
    t : ndarray, shape (N,)
        Sample times, s.
    position : ndarray, shape (N, dim)
        Tool point p, m (dim = 3; 2 for planar over-fly transitions).
    rotation : ndarray, shape (N, 3, 3)
        Tool orientation R.
    velocity, acceleration, jerk : ndarray, shape (N, dim)
        ṗ, p̈, p⃛ in m/s, m/s², m/s³.
    angular_velocity, angular_acceleration : ndarray, shape (N, 3)
        ω and α = ω̇, rad/s and rad/s².
    s, s_dot : ndarray, shape (N,)
        Arc length travelled along the path (m) and the speed along it (m/s).

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.cartesian import Line, ConstantOrientation, plan_pose_trajectory
    >>> from motionstack.limits import CartesianLimits
    >>> tr = plan_pose_trajectory(Line([0, 0, 0], [0.1, 0, 0]), ConstantOrientation(np.eye(3)),
    ...                           CartesianLimits(linear_velocity=0.1, linear_acceleration=1.0))
    >>> ps = tr.sample([0.0, tr.duration])
    >>> ps.position[-1].tolist(), len(ps)
    ([0.1, 0.0, 0.0], 2)
    """

    position: FloatArray
    rotation: FloatArray
    velocity: FloatArray
    acceleration: FloatArray
    jerk: FloatArray
    angular_velocity: FloatArray
    angular_acceleration: FloatArray
    s: FloatArray
    s_dot: FloatArray

    @property
    def poses(self) -> FloatArray:
        """Homogeneous poses, shape (N, 4, 4) (a planar position lies in the plane z = 0)."""
        T = np.zeros((self.t.shape[0], 4, 4))
        T[:, :3, :3] = self.rotation
        T[:, : self.position.shape[1], 3] = self.position
        T[:, 3, 3] = 1.0
        return T

    def __repr__(self) -> str:
        span = f"t ∈ [{self.t[0]:.6g}, {self.t[-1]:.6g}] s" if len(self) else "no samples"
        return f"PoseSamples({len(self)} samples, {span}, dim={self.position.shape[1]})"


@runtime_checkable
class PoseTrajectory(Trajectory, Protocol):
    """A trajectory whose samples are poses: ``duration``, ``dof`` (6) and vectorised ``sample``.

    The one trajectory protocol of :mod:`motionstack.trajectory`, with
    :class:`PoseSamples` as its samples.
    """

    def sample(self, t: ArrayLike) -> PoseSamples:
        """Poses and their derivatives at times ``t`` (s, scalar or 1-D), world frame."""
        ...


class TimeScaledPose:
    """Any pose trajectory slowed uniformly by ``k ≥ 1``: speeds ÷k, accelerations ÷k², jerks ÷k³.

    Parameters
    ----------
    inner : PoseTrajectory
        The motion to slow down.
    k : float
        Time scale, > 0 (the duration becomes ``k·inner.duration``).

    Raises
    ------
    InvalidInput
        ``inner`` is not a pose trajectory or ``k`` is not positive and finite.

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.cartesian import Line, ConstantOrientation, plan_pose_trajectory
    >>> from motionstack.limits import CartesianLimits
    >>> tr = plan_pose_trajectory(Line([0, 0, 0], [0.1, 0, 0]), ConstantOrientation(np.eye(3)),
    ...                           CartesianLimits(linear_velocity=0.1, linear_acceleration=1.0))
    >>> round(TimeScaledPose(tr, 2.0).duration / tr.duration, 12)
    2.0
    """

    def __init__(self, inner: PoseTrajectory, k: float) -> None:
        if not isinstance(inner, PoseTrajectory):
            raise InvalidInput(f"`inner` must be a pose trajectory (duration, sample), got {type(inner).__name__}")
        self.inner = inner
        self.k = as_positive_scalar("k", k)

    @property
    def duration(self) -> float:
        """Total time, s."""
        return self.inner.duration * self.k

    dof = POSE_DOF

    def sample(self, t: ArrayLike) -> PoseSamples:
        """Samples of ``inner`` at ``t / k`` with derivatives divided by the powers of ``k``."""
        times, _ = as_times("t", t)
        k = self.k
        s = self.inner.sample(times / k)
        return PoseSamples(times, s.position, s.rotation, s.velocity / k, s.acceleration / k**2, s.jerk / k**3,
                           s.angular_velocity / k, s.angular_acceleration / k**2, s.s, s.s_dot / k)

    def __repr__(self) -> str:
        return f"TimeScaledPose(k={self.k:.6g}, duration={self.duration:.6g} s, inner={self.inner!r})"


@runtime_checkable
class TimeWarp(Protocol):
    """A time law ``s(t)``: what :class:`TimeWarpedPose` needs (a retimed trajectory has it)."""

    @property
    def duration(self) -> float:
        """Total time, s."""
        ...

    def path_state(self, t: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """``s, ṡ, s̈, s⃛`` at times ``t`` (s), each of shape (N,)."""
        ...


class TimeWarpedPose:
    """A pose trajectory followed with a new time law: ``pose(t) = inner(s(t))``.

    ``inner``'s own time is the path parameter ``s``. By the chain rule
    ``v = v₀ṡ``, ``a = a₀ṡ² + v₀s̈``, ``j = j₀ṡ³ + 3a₀ṡs̈ + v₀s⃛``, ``ω = ω₀ṡ`` and
    ``α = α₀ṡ² + ω₀s̈`` (subscript 0: ``inner`` at ``s``). The geometry never changes; a
    warp with ``ṡ ≤ 1`` never moves the tool faster than ``inner`` does.

    Parameters
    ----------
    inner : PoseTrajectory
    warp : TimeWarp
        ``s(t)`` with ``s ∈ [0, inner.duration]`` (e.g. the ``trajectory`` of
        :func:`motionstack.dynamics.time_optimal` applied to the joint path of ``inner``).

    Raises
    ------
    InvalidInput
        ``inner`` is not a pose trajectory or ``warp`` has no ``path_state``.
    """

    def __init__(self, inner: PoseTrajectory, warp: TimeWarp) -> None:
        if not isinstance(inner, PoseTrajectory):
            raise InvalidInput(f"`inner` must be a pose trajectory (duration, sample), got {type(inner).__name__}")
        if not isinstance(warp, TimeWarp):
            raise InvalidInput(f"`warp` must have `duration` and `path_state(t)`, got {type(warp).__name__}")
        self.inner = inner
        self.warp = warp

    #: A pose has 6 coordinates (3 of position, 3 of rotation): the `dof` of the trajectory protocol.
    dof = POSE_DOF

    @property
    def duration(self) -> float:
        """Total time, s."""
        return float(self.warp.duration)

    def sample(self, t: ArrayLike) -> PoseSamples:
        """Samples of ``inner`` at ``s(t)`` with the chain-rule derivatives."""
        times, _ = as_times("t", t)
        s, sd, sdd, sddd = (np.asarray(x, dtype=float) for x in self.warp.path_state(times))
        p = self.inner.sample(np.clip(s, 0.0, self.inner.duration))
        c1, c2, c3 = sd[:, None], sdd[:, None], sddd[:, None]
        return PoseSamples(times, p.position, p.rotation, p.velocity * c1,
                           p.acceleration * c1**2 + p.velocity * c2,
                           p.jerk * c1**3 + 3.0 * p.acceleration * c1 * c2 + p.velocity * c3,
                           p.angular_velocity * c1, p.angular_acceleration * c1**2 + p.angular_velocity * c2,
                           p.s, p.s_dot * sd)

    def __repr__(self) -> str:
        return f"TimeWarpedPose(duration={self.duration:.6g} s, inner duration={self.inner.duration:.6g} s)"
