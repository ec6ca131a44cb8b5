"""Geometric joint paths ``q(s)`` for path parameterisation, and their derivatives on a grid.

A *path* here is geometry without time: any joint :class:`~motionstack.Trajectory`
(its time is read as the path parameter ``s ∈ [0, duration]``) or a scipy
:class:`~scipy.interpolate.PPoly` / :class:`~scipy.interpolate.CubicSpline` ``q(s)``.
:class:`JointPath` gives both one interface: ``q, q', q'', q'''`` at any ``s``, vectorised.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numba
import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import PPoly

from ..errors import InvalidInput
from ..trajectory import Trajectory
from ..validation import FloatArray, as_float_array

__all__ = ["JointPath", "PathGeometry", "as_path", "piecewise_derivatives"]


def _derivative_coefficients(c: FloatArray, orders: int) -> list[FloatArray]:
    """Coefficient arrays (highest power first, as scipy's PPoly) of the first ``orders`` derivatives."""
    out = [c]
    for _ in range(orders):
        k = out[-1].shape[0]
        if k <= 1:
            out.append(np.zeros_like(out[-1][:1]))
            continue
        powers = np.arange(k - 1, 0, -1, dtype=float).reshape((k - 1,) + (1,) * (c.ndim - 1))
        out.append(out[-1][:-1] * powers)
    return out


@numba.njit(cache=True)
def _ppoly_kernel(c, breaks, x, orders):  # pragma: no cover - compiled
    """Values and derivatives 0..orders-1 of c[k, piece, m] at x: out[order, n, m] (Horner)."""
    k, pieces, m = c.shape
    out = np.zeros((orders, x.shape[0], m))
    for n in range(x.shape[0]):
        lo, hi = 0, pieces - 1
        xv = x[n]
        while lo < hi:                      # the last break <= x (clamped to the pieces)
            mid = (lo + hi + 1) // 2
            if breaks[mid] <= xv:
                lo = mid
            else:
                hi = mid - 1
        d = xv - breaks[lo]
        for j in range(m):
            for nu in range(orders):
                acc = 0.0
                for i in range(k - nu):
                    e = k - 1 - i
                    f = 1.0
                    for r in range(nu):
                        f *= e - r
                    acc = acc * d + f * c[i, lo, j]
                out[nu, n, j] = acc
    return out


def piecewise_derivatives(coeffs: list[FloatArray], breaks: FloatArray, x: FloatArray) -> list[FloatArray]:
    """Evaluate a piecewise polynomial and its derivatives (scipy PPoly layout) at ``x``.

    ``coeffs`` is :func:`_derivative_coefficients` of ``c[k, piece, ...]``: one interval
    search and one gather for all orders, then a sum of monomials: the vectorised core of
    :meth:`JointPath.derivatives` and of sampling a time law. The numpy code below is the
    readable reference of the compiled :func:`_ppoly_kernel` used when ``x`` is long.
    """
    c0 = coeffs[0]
    if x.shape[0] > 64 and c0.ndim in (2, 3):
        c3 = c0 if c0.ndim == 3 else c0[:, :, None]
        out = _ppoly_kernel(np.ascontiguousarray(c3, dtype=np.float64), np.ascontiguousarray(breaks, dtype=np.float64),
                            np.ascontiguousarray(x, dtype=np.float64), len(coeffs))
        return [out[nu] if c0.ndim == 3 else out[nu, :, 0] for nu in range(len(coeffs))]
    return piecewise_derivatives_reference(coeffs, breaks, x)


def piecewise_derivatives_reference(coeffs: list[FloatArray], breaks: FloatArray, x: FloatArray) -> list[FloatArray]:
    """Numpy version of :func:`piecewise_derivatives`."""
    idx = np.clip(np.searchsorted(breaks, x, side="right") - 1, 0, len(breaks) - 2)
    d = x - breaks[idx]
    c = coeffs[0]
    C = c[:, idx]
    k = C.shape[0]
    dd = d.reshape(d.shape + (1,) * (C.ndim - 2))
    powers = [np.ones_like(dd)]
    for _ in range(k - 1):
        powers.append(powers[-1] * dd)
    out = []
    for nu in range(len(coeffs)):
        acc = np.zeros(C.shape[1:])
        for j in range(k - nu):      # C[j] multiplies s^(k-1-j); its nu-th derivative s^(k-1-j-nu)
            e = k - 1 - j
            fac = float(np.prod(np.arange(e, e - nu, -1))) if nu else 1.0
            acc += (fac * C[j]) * powers[e - nu]
        out.append(acc)
    return out


@dataclass(frozen=True, slots=True, eq=False)
class PathGeometry:
    """A path's derivatives with respect to ``s`` at grid points (what ``path_form`` reads).

    Attributes
    ----------
    s : ndarray, shape (N,)
    q, dq, ddq, dddq : ndarray, shape (N, dof)
        ``q(s)``, ``q'``, ``q''``, ``q'''`` (rad, rad per unit ``s`` …).
    tcp_velocity, tcp_angular_velocity : ndarray, shape (N, 3), optional
        ``dp/ds`` of the TCP position (m per unit ``s``) and its angular counterpart.
    """

    s: FloatArray
    q: FloatArray
    dq: FloatArray
    ddq: FloatArray
    dddq: FloatArray
    tcp_velocity: FloatArray | None = None
    tcp_angular_velocity: FloatArray | None = None


class JointPath:
    """A geometric joint path ``q(s)``, ``s ∈ [s_start, s_end]``.

    Parameters
    ----------
    source : Trajectory or scipy.interpolate.PPoly
        A joint trajectory (its time is ``s``) or a piecewise polynomial ``q(s)`` whose
        values have shape ``(dof,)`` (a scalar ``PPoly`` is a one-joint path). A
        ``PPoly`` must be at least three times differentiable where jerk is limited.

    Raises
    ------
    InvalidInput
        ``source`` is neither, or its range is empty.

    Examples
    --------
    >>> from scipy.interpolate import CubicSpline
    >>> path = JointPath(CubicSpline([0.0, 0.5, 1.0], [[0.0, 0.0], [0.5, 1.0], [1.0, 0.0]]))
    >>> path.dof, path.s_start, path.s_end
    (2, 0.0, 1.0)
    """

    def __init__(self, source: Any) -> None:
        if isinstance(source, JointPath):
            self._pp, self._traj = source._pp, source._traj
            self._coeffs, self._breaks = getattr(source, "_coeffs", None), getattr(source, "_breaks", None)
            self.s_start, self.s_end, self.dof = source.s_start, source.s_end, source.dof
            return
        self._pp: PPoly | None = None
        self._traj: Trajectory | None = None
        if isinstance(source, PPoly):
            if source.c.ndim not in (2, 3):
                raise InvalidInput(f"`path`: a PPoly of values with shape (dof,) is needed, got c.shape {source.c.shape}")
            self._pp = source
            self.s_start, self.s_end = float(source.x[0]), float(source.x[-1])
            self.dof = 1 if source.c.ndim == 2 else int(source.c.shape[2])
            c = np.asarray(source.c, dtype=float)
            self._coeffs = _derivative_coefficients(c if c.ndim == 3 else c[:, :, None], 3)
            self._breaks = np.asarray(source.x, dtype=float)
            if not all(np.all(np.isfinite(k)) for k in self._coeffs):
                raise InvalidInput("`path`: the PPoly has non-finite coefficients")
        elif isinstance(source, Trajectory):
            self._traj = source
            self.s_start, self.s_end, self.dof = 0.0, float(source.duration), int(source.dof)
        else:
            raise InvalidInput(
                f"`path` must be a joint Trajectory or a scipy PPoly/CubicSpline q(s), got {type(source).__name__}")
        if not (np.isfinite(self.s_start) and np.isfinite(self.s_end) and self.s_end > self.s_start):
            raise InvalidInput(f"`path` must span a range of s > 0, got [{self.s_start!r}, {self.s_end!r}]")

    def __repr__(self) -> str:
        return f"JointPath(dof={self.dof}, s=[{self.s_start:g}, {self.s_end:g}])"

    @property
    def length(self) -> float:
        """Range of the path parameter, ``s_end − s_start``."""
        return self.s_end - self.s_start

    def derivatives(self, s: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """``q, q', q'', q'''`` at ``s`` (clipped to the path's range), each (N, dof)."""
        s = np.clip(np.atleast_1d(as_float_array("s", s, ndim=None)).ravel(), self.s_start, self.s_end)
        if self._pp is not None:  # finite coefficients (checked once) give finite values
            q, dq, ddq, dddq = piecewise_derivatives(self._coeffs, self._breaks, s)
            return q, dq, ddq, dddq
        else:
            smp = self._traj.sample(s)  # type: ignore[union-attr]
            out = [np.asarray(getattr(smp, f), dtype=float).reshape(s.shape[0], self.dof)
                   for f in ("q", "qd", "qdd", "qddd")]
        for name, arr in zip(("q", "q'", "q''", "q'''"), out, strict=True):
            if not np.all(np.isfinite(arr)):
                raise InvalidInput(f"`path`: {name}(s) is not finite on [{s[0]:g}, {s[-1]:g}]")
        return out[0], out[1], out[2], out[3]

    def geometry(self, s: ArrayLike, *, robot: Any | None = None, tcp: bool = False) -> PathGeometry:
        """The :class:`PathGeometry` at ``s``; with ``tcp`` the TCP rates ``dp/ds = J(q) q'``."""
        s = np.atleast_1d(np.asarray(s, dtype=float))
        q, dq, ddq, dddq = self.derivatives(s)
        v = w = None
        if tcp:
            if robot is None:
                raise InvalidInput("a TCP constraint along a joint path needs `robot` (for the Jacobian)")
            J = np.asarray(robot.jacobian(q)).reshape(q.shape[0], 6, self.dof)
            twist = np.einsum("nij,nj->ni", J, dq)
            v, w = twist[:, :3], twist[:, 3:]
        return PathGeometry(s, q, dq, ddq, dddq, v, w)


def as_path(path: Any) -> JointPath:
    """``path`` as a :class:`JointPath` (see there for what is accepted)."""
    return path if isinstance(path, JointPath) else JointPath(path)
