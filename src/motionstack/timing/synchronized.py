"""Phase-synchronised joint motion: every joint follows one normalised profile.

``q(t) = q0 + h·σ(t)`` with one scalar path parameter σ going from 0 to 1: all joints
start, accelerate, cruise and stop at the same instants, and the joint-space path is a
straight line ([Niku, §5.4], "normalised joint motion"). Sampling evaluates σ once per time
and forms outer products, so it costs little more than writing the output arrays.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike

from ..trajectory import JointSamples
from ..validation import FloatArray, as_times
from .laws import LawValues, NormalizedLaw
from .piecewise import PiecewisePolynomial

__all__ = ["PathParameter", "LawParameter", "ProfileParameter", "SynchronizedTrajectory"]


class PathParameter(Protocol):
    """A scalar timing σ(t), σ(0) = 0, σ(duration) = 1, with derivatives."""

    @property
    def duration(self) -> float:
        """Duration of the timing, s."""
        ...

    def evaluate(self, t: FloatArray) -> LawValues:
        """σ (dimensionless), σ̇ (1/s), σ̈ (1/s²), σ⃛ (1/s³) at times ``t`` (s, 1-D)."""
        ...


class LawParameter:
    """σ(t) = law(t/T): a normalised law stretched over ``duration`` seconds."""

    __slots__ = ("law", "_duration")

    def __init__(self, law: NormalizedLaw, duration: float) -> None:
        self.law = law
        self._duration = float(duration)

    @property
    def duration(self) -> float:
        """Duration ``T``, s."""
        return self._duration

    def evaluate(self, t: FloatArray) -> LawValues:
        """σ, σ̇ (1/s), σ̈ (1/s²), σ⃛ (1/s³) at times ``t`` (s, 1-D); σ = 1 throughout when ``T = 0``."""
        big_t = self._duration
        if big_t == 0.0:
            z = np.zeros_like(t)
            return LawValues(np.ones_like(t), z, z, z)
        s, sd, sdd, sddd = self.law.evaluate(t / big_t)
        return LawValues(s, sd / big_t, sdd / big_t**2, sddd / big_t**3)


class ProfileParameter:
    """σ(t) given by a one-joint :class:`PiecewisePolynomial` from 0 to 1."""

    __slots__ = ("profile",)

    def __init__(self, profile: PiecewisePolynomial) -> None:
        self.profile = profile

    @property
    def duration(self) -> float:
        """Duration of the profile, s."""
        return self.profile.duration

    def evaluate(self, t: FloatArray) -> LawValues:
        """σ, σ̇ (1/s), σ̈ (1/s²), σ⃛ (1/s³) at times ``t`` (s, 1-D)."""
        s = self.profile.sample(t)
        return LawValues(s.q[:, 0], s.qd[:, 0], s.qdd[:, 0], s.qddd[:, 0])


class SynchronizedTrajectory:
    """Joints moving in phase along the straight line from ``q0`` to ``q0 + h``.

    Parameters
    ----------
    q0 : ndarray, shape (dof,)
        Start configuration, rad.
    h : ndarray, shape (dof,)
        Displacement per joint, rad.
    parameter : PathParameter
        The common normalised timing σ(t).
    """

    __slots__ = ("q0", "h", "parameter")

    def __init__(self, q0: FloatArray, h: FloatArray, parameter: PathParameter) -> None:
        self.q0 = np.asarray(q0, dtype=np.float64)
        self.h = np.asarray(h, dtype=np.float64)
        self.parameter = parameter

    @property
    def duration(self) -> float:
        """Total time, s."""
        return self.parameter.duration

    @property
    def dof(self) -> int:
        """Number of joints."""
        return int(self.q0.shape[0])

    def sample(self, t: ArrayLike) -> JointSamples:
        """States at times ``t`` (s, scalar or 1-D); arrays of shape (N, dof)."""
        times, _ = as_times("t", t)
        tc = np.clip(times, 0.0, self.duration)
        s, sd, sdd, sddd = self.parameter.evaluate(tc)
        # Joint-major layout: the inner loop runs over the samples (long), not over the
        # joints (7), which makes the products ~4x faster; outputs are (N, dof) views.
        out = np.empty((4, self.dof, tc.shape[0]))
        col = self.h[:, None]
        for k, x in enumerate((s, sd, sdd, sddd)):
            np.multiply(col, x, out=out[k])
        out[0] += self.q0[:, None]
        return JointSamples(times, out[0].T, out[1].T, out[2].T, out[3].T)

    def __repr__(self) -> str:
        return f"SynchronizedTrajectory(dof={self.dof}, duration={self.duration:.6g})"
