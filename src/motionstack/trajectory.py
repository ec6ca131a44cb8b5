"""The shared trajectory protocol and the samples it returns.

Every trajectory in motionstack — joint, Cartesian or mobile; point-to-point,
multi-point, or a timed result that carries a report — has ``duration`` (s), ``dof`` and a vectorised ``sample(t)``. Shape rule: ``sample(t)``
returns arrays of shape ``(N, dof)`` where ``N = len(t)`` (``N = 1`` for a scalar
``t``), never squeezed for one joint. Times outside ``[0, duration]`` clamp to the end
states: a sample before 0 is the start state, one after ``duration`` the end state.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike

from .validation import FloatArray

__all__ = ["JointSamples", "Samples", "Trajectory", "TrajectoryResult"]


@dataclass(frozen=True, slots=True, eq=False)
class Samples:
    """The base of every set of samples: times ``t`` and named channels.

    Joint (:class:`JointSamples`), pose (``motionstack.cartesian.PoseSamples``) and
    vehicle (``motionstack.mobile.MobileSamples``) samples derive from it; each adds its
    channels as fields, every one with the sample axis first.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Sample times, s.
    """

    t: FloatArray

    def __len__(self) -> int:
        return int(self.t.shape[0])

    @property
    def channels(self) -> dict[str, FloatArray]:
        """The named channels (every field but ``t``), in field order."""
        return {f.name: getattr(self, f.name) for f in fields(self) if f.name != "t"}


@dataclass(frozen=True, slots=True, eq=False)
class JointSamples(Samples):
    """Sampled joint states of a trajectory.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Sample times, s.
    q, qd, qdd, qddd : ndarray, shape (N, dof)
        Position (rad or m), velocity (/s), acceleration (/s²) and jerk (/s³).
    """

    q: FloatArray
    qd: FloatArray
    qdd: FloatArray
    qddd: FloatArray

    @property
    def dof(self) -> int:
        """Number of joints."""
        return int(self.q.shape[1])

    @property
    def peak(self) -> dict[str, FloatArray]:
        """Largest absolute velocity, acceleration and jerk per joint, shape (dof,) each (over the samples)."""
        def amax(a: FloatArray) -> FloatArray:
            return np.max(np.abs(a), axis=0) if a.shape[0] else np.zeros(a.shape[1])

        return {"velocity": amax(self.qd), "acceleration": amax(self.qdd), "jerk": amax(self.qddd)}


@runtime_checkable
class Trajectory(Protocol):
    """What every trajectory offers: a duration, a number of joints, vectorised sampling."""

    @property
    def duration(self) -> float:
        """Total time, s."""
        ...

    @property
    def dof(self) -> int:
        """Number of joints (or coordinates)."""
        ...

    def sample(self, t: ArrayLike) -> Samples:
        """States at times ``t`` (s, scalar or 1-D), arrays of shape (N, dof)."""
        ...


class TrajectoryResult:
    """A computed result that *is* the trajectory it computed (scipy style).

    A mixin for the frozen result dataclasses of the timing functions (time-optimal
    parameterisation, scaling, retiming, following a pose trajectory, a program run):
    ``duration``, ``dof`` and ``sample(t)`` are those of the result's ``trajectory``
    field, so the result can be sampled, verified and exported like any trajectory,
    while it also carries what was computed about it (``report``, ``warnings``).
    """

    __slots__ = ()
    trajectory: Trajectory

    @property
    def duration(self) -> float:
        """Total time, s."""
        return float(self.trajectory.duration)

    @property
    def dof(self) -> int:
        """Number of joints (or coordinates)."""
        return int(self.trajectory.dof)

    def sample(self, t: ArrayLike) -> Samples:
        """The trajectory's states at times ``t`` (s, scalar or 1-D)."""
        return self.trajectory.sample(t)
