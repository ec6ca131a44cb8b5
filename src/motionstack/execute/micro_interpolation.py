"""Micro-interpolation: from generator points (e.g. every 10 ms) to the controller period (e.g. 1 ms).

[Rocco, pp. 95–97]: the trajectory generator emits joint points at a fixed period; the axis
controllers need set-points at a shorter one. We join the generator points with a cubic
spline (continuous position, velocity and acceleration — the "continuous-acceleration
scheme"), clamped to the given end velocities, and sample it at the controller period.
``scipy.interpolate.CubicSpline`` computes the spline; it is held as a
:class:`~motionstack.timing.PiecewisePolynomial`, so its peaks are exact
(:func:`motionstack.timing.extrema`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import CubicSpline

from ..errors import InvalidInput
from ..timing import PiecewisePolynomial
from ..trajectory import JointSamples, TrajectoryResult
from ..validation import FloatArray, as_float_array, as_positive_scalar

__all__ = ["JointSpline", "MicroInterpolation", "micro_interpolate"]


class JointSpline(PiecewisePolynomial):
    """A C² cubic spline through joint points, clamped to end velocities.

    A :class:`~motionstack.timing.PiecewisePolynomial` (one cubic piece per generator
    interval), hence a :class:`~motionstack.Trajectory` whose time starts at the first point.

    Parameters
    ----------
    t : array_like, shape (N,)
        Strictly increasing generator times, s (N ≥ 2).
    q : array_like, shape (N, dof)
        Joint points, rad (m for prismatic joints).
    v0, v1 : array_like, shape (dof,), optional
        Joint velocities at the first and last point, rad/s (m/s) (default: rest).

    Raises
    ------
    InvalidInput
        Fewer than two points, a count mismatch or non-increasing times.

    Examples
    --------
    >>> sp = JointSpline([0.0, 0.01, 0.02], [[0.0], [0.001], [0.002]], v0=[0.1], v1=[0.1])
    >>> round(float(sp.sample(0.005).qd[0, 0]), 12), sp.duration
    (0.1, 0.02)
    """

    __slots__ = ()

    def __init__(self, t: ArrayLike, q: ArrayLike, *, v0: ArrayLike | None = None, v1: ArrayLike | None = None) -> None:
        t = as_float_array("t", t, ndim=1)
        q = as_float_array("q", q, ndim=2)
        if q.shape[0] != t.shape[0] or t.shape[0] < 2:
            raise InvalidInput(f"need ≥ 2 points with one time each, got {t.shape[0]} times for {q.shape[0]} points")
        if np.any(np.diff(t) <= 0):
            i = int(np.flatnonzero(np.diff(t) <= 0)[0])
            raise InvalidInput(f"generator times must increase: t[{i + 1}] = {t[i + 1]!r} ≤ t[{i}] = {t[i]!r}")
        dof = q.shape[1]
        d0 = np.zeros(dof) if v0 is None else as_float_array("v0", v0, ndim=1)
        d1 = np.zeros(dof) if v1 is None else as_float_array("v1", v1, ndim=1)
        for name, d in (("v0", d0), ("v1", d1)):
            if d.shape != (dof,):
                raise InvalidInput(f"wrong argument size: `{name}` expected {dof} values, got {d.shape[0]}")
        spline = CubicSpline(t - t[0], q, axis=0, bc_type=((1, d0), (1, d1)))
        # scipy: descending coefficients c[m, piece, joint]; ours: ascending [joint, piece, m]
        super().__init__(spline.x, spline.c[::-1].transpose(2, 1, 0))

    def __repr__(self) -> str:
        return f"JointSpline(dof={self.dof}, pieces={self.coeffs.shape[1]}, duration={self.duration:.6g} s)"


@dataclass(frozen=True, slots=True, eq=False, repr=False)
class MicroInterpolation(TrajectoryResult):
    """The micro-interpolating spline and its samples at the controller period.

    A trajectory: ``duration``, ``dof`` and ``sample(t)`` are those of ``trajectory``.

    Attributes
    ----------
    trajectory : JointSpline
        The spline through the generator points.
    samples : JointSamples
        Its states every ``period`` seconds, end included.
    period : float
        Controller period, s.
    """

    trajectory: JointSpline
    samples: JointSamples
    period: float

    def __repr__(self) -> str:
        return (f"MicroInterpolation({len(self.samples)} samples every {self.period * 1e3:g} ms, "
                f"duration={self.duration:.6g} s, dof={self.dof})")


def micro_interpolate(t: ArrayLike, q: ArrayLike, *, period: float = 1e-3,
                      v0: ArrayLike | None = None, v1: ArrayLike | None = None) -> MicroInterpolation:
    """Spline the generator points and sample them every ``period`` seconds (end included).

    Parameters
    ----------
    t, q : array_like
        Generator times (N,), s, and joint points (N, dof).
    period : float
        Controller period, s (> 0).
    v0, v1 : array_like, optional
        End joint velocities, rad/s (m/s) (default: rest).

    Returns
    -------
    MicroInterpolation
        A trajectory (that of ``trajectory``, the spline) with its ``samples``.

    Raises
    ------
    InvalidInput
        See :class:`JointSpline`; a non-positive ``period``.

    Examples
    --------
    >>> mi = micro_interpolate([0.0, 0.01], [[0.0], [0.01]], v0=[1.0], v1=[1.0])
    >>> len(mi.samples), round(float(mi.samples.q[5, 0]), 12)
    (11, 0.005)
    """
    period = as_positive_scalar("period", period)
    spline = JointSpline(t, q, v0=v0, v1=v1)
    n = int(np.floor(spline.duration / period + 1e-9))
    times: FloatArray = np.arange(n + 1) * period
    if times[-1] < spline.duration - 1e-12:
        times = np.append(times, spline.duration)
    return MicroInterpolation(spline, spline.sample(times), period)
