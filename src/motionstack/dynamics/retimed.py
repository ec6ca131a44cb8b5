"""A geometric path followed with a time law ``s(t)``: the joint trajectory of a retiming.

``q(t) = q(s(t))`` with ``s(t)`` a piecewise polynomial in time (quadratic pieces for a
piecewise-constant ``s̈``, quintic pieces for a jerk-limited law). By the chain rule

    q̇ = q'ṡ,   q̈ = q's̈ + q''ṡ²,   q⃛ = q's⃛ + 3q''ṡs̈ + q'''ṡ³.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import PPoly

from ..errors import InvalidInput, LimitViolation
from ..trajectory import JointSamples
from ..validation import FloatArray, as_float_array
from .path import JointPath, _derivative_coefficients, piecewise_derivatives

__all__ = [
    "RetimedTrajectory",
    "constant_acceleration_law",
    "identity_timing",
    "node_times",
    "node_times_linear_u",
    "quintic_law",
]


def node_times(s: FloatArray, sd: FloatArray) -> FloatArray:
    """Times at the grid nodes for ``ṡ`` linear in time on each interval (``s̈`` constant)."""
    mean = sd[:-1] + sd[1:]
    if np.any(mean <= 0.0):
        n = int(np.argmax(mean <= 0.0))
        raise LimitViolation(
            f"the path speed is zero on both ends of [s = {s[n]:.6g}, {s[n + 1]:.6g}]: the motion would stop "
            "there — hint: a limit leaves no admissible speed on this part of the path")
    return np.concatenate([[0.0], np.cumsum(2.0 * np.diff(s) / mean)])


_GL_T, _GL_W = np.polynomial.legendre.leggauss(6)


def node_times_linear_u(s: FloatArray, x: FloatArray, u: FloatArray) -> FloatArray:
    """Node times for ``s̈ = u`` linear in ``s`` between node values (``x = ṡ²`` quadratic).

    ``Δt = ∫ ds/√x(s)`` by Gauss–Legendre quadrature on each half of every interval with
    ``σ = (Δ/2)τ²`` measured from that half's outer end, which removes the ``1/√σ``
    singularity where the path starts or ends at rest.
    """
    d = np.diff(s)[:, None]
    k = (u[1:] - u[:-1])[:, None] / d
    x0, u0 = x[:-1, None], u[:-1, None]
    tau = 0.5 * (_GL_T + 1.0)                 # nodes on [0, 1]
    w = 0.5 * _GL_W
    total = np.zeros(len(d))
    for left in (True, False):
        sig = 0.5 * d * tau ** 2
        at = sig if left else d - sig
        xs = np.maximum(x0 + 2.0 * u0 * at + k * at * at, 0.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            f = np.where(xs > 0.0, d * tau / np.sqrt(xs), np.inf)   # dσ = Δ τ dτ
        total += np.sum(w * f, axis=1)
    if not np.all(np.isfinite(total)):
        n = int(np.argmax(~np.isfinite(total)))
        raise LimitViolation(f"the path speed vanishes inside [s = {s[n]:.6g}, {s[n + 1]:.6g}]: the motion would stop")
    return np.concatenate([[0.0], np.cumsum(total)])


def constant_acceleration_law(s: FloatArray, sd: FloatArray) -> PPoly:
    """``s(t)`` with constant ``s̈`` per interval through nodes ``(s_n, ṡ_n)`` (TOPP-RA's law)."""
    t = node_times(s, sd)
    h = np.diff(t)
    u = (sd[1:] - sd[:-1]) / h
    c = np.vstack([0.5 * u, sd[:-1], s[:-1]])
    return PPoly(c, t, extrapolate=False)


def quintic_law(s: FloatArray, sd: FloatArray, sdd: FloatArray, t: FloatArray) -> PPoly:
    """``s(t)`` quintic per interval matching ``s, ṡ, s̈`` at every node (C², finite jerk)."""
    h = np.diff(t)[None, :]
    p0, v0, a0 = s[:-1], sd[:-1], sdd[:-1]
    p1, v1, a1 = s[1:], sd[1:], sdd[1:]
    d = p1 - p0
    h1 = h[0]
    c3 = (20 * d - (8 * v1 + 12 * v0) * h1 - (3 * a0 - a1) * h1 ** 2) / (2 * h1 ** 3)
    c4 = (-30 * d + (14 * v1 + 16 * v0) * h1 + (3 * a0 - 2 * a1) * h1 ** 2) / (2 * h1 ** 4)
    c5 = (12 * d - 6 * (v1 + v0) * h1 - (a0 - a1) * h1 ** 2) / (2 * h1 ** 5)
    c = np.vstack([c5, c4, c3, 0.5 * a0, v0, p0])
    return PPoly(c, t, extrapolate=False)


class RetimedTrajectory:
    """A joint trajectory ``q(s(t))``: a path and a time law (a :class:`~motionstack.Trajectory`).

    Parameters
    ----------
    path : JointPath
    law : scipy.interpolate.PPoly
        ``s(t)`` on ``[0, duration]``, non-decreasing, from ``path.s_start`` to ``path.s_end``.

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.interpolate import CubicSpline
    >>> path = JointPath(CubicSpline([0.0, 1.0], [[0.0], [1.0]]))
    >>> traj = RetimedTrajectory(path, constant_acceleration_law(np.array([0.0, 1.0]), np.array([1.0, 1.0])))
    >>> traj.duration, float(traj.sample(0.5).qd[0, 0])
    (1.0, 1.0)
    """

    def __init__(self, path: JointPath, law: PPoly) -> None:
        if not isinstance(path, JointPath) or not isinstance(law, PPoly):
            raise InvalidInput("RetimedTrajectory needs a JointPath and a PPoly s(t)")
        self.path = path
        self.law = law
        self._coeffs = _derivative_coefficients(np.asarray(law.c, dtype=float), 3)
        self._breaks = np.asarray(law.x, dtype=float)

    def __repr__(self) -> str:
        return f"RetimedTrajectory(dof={self.dof}, duration={self.duration:.6g} s)"

    @property
    def duration(self) -> float:
        """Total time, s."""
        return float(self.law.x[-1] - self.law.x[0])

    @property
    def dof(self) -> int:
        return self.path.dof

    @property
    def knot_times(self) -> FloatArray:
        """Times of the grid nodes, s."""
        return np.asarray(self.law.x, dtype=float)

    def path_state(self, t: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """``s, ṡ, s̈, s⃛`` at times ``t`` (clamped to ``[0, duration]``)."""
        t = np.clip(np.atleast_1d(as_float_array("t", t)).ravel(), 0.0, self.duration)
        s, sd, sdd, sddd = piecewise_derivatives(self._coeffs, self._breaks, t)
        return np.clip(s, self.path.s_start, self.path.s_end), sd, sdd, sddd

    def sample(self, t: ArrayLike) -> JointSamples:
        """States at ``t`` (s, scalar or 1-D), arrays of shape (N, dof); clamped to the ends."""
        tt = np.clip(np.atleast_1d(as_float_array("t", t)).ravel(), 0.0, self.duration)
        s, sd, sdd, sddd = piecewise_derivatives(self._coeffs, self._breaks, tt)
        s = np.clip(s, self.path.s_start, self.path.s_end)
        q, dq, ddq, dddq = self.path.derivatives(s)
        v, a, j = sd[:, None], sdd[:, None], sddd[:, None]
        return JointSamples(tt, q, dq * v, dq * a + ddq * v * v, dq * j + 3.0 * ddq * v * a + dddq * v ** 3)


def identity_timing(path: JointPath) -> RetimedTrajectory:
    """The path followed with ``s(t) = s_start + t`` (``ṡ = 1``): a ``PPoly`` q(t) as a Trajectory."""
    s = np.array([path.s_start, path.s_end])
    law = constant_acceleration_law(s, np.ones(2))
    return RetimedTrajectory(path, law)
