"""Trapezoidal velocity profiles (linear segment with parabolic blends, LSPB).

[Rocco, pp. 47–49]; [Niku, §5.5.3]. Three forms:

* :func:`trapezoid` — given the duration ``T`` and the blend (acceleration) time ``Ta``;
* :func:`trapezoid_from_cruise` — given ``T`` and the cruise velocity ([Niku, §5.5.3]: ``tb = (qi − qf + ω·tf)/ω``);
* :func:`trapezoid_time_optimal` — the fastest profile under ``|q̇| ≤ v``, ``|q̈| ≤ a``, with the
  triangular case when the cruise velocity is not reached, and with non-zero boundary
  velocities (then the profile may go the other way first when it cannot stop in time).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import as_positive_scalar, as_scalar
from ._axis import axis_inputs
from .piecewise import PiecewisePolynomial
from .time_optimal_profile import (
    PieceTable,
    profile_segments,
    segments_to_coeffs,
    solve_time_optimal,
)

__all__ = ["trapezoid", "trapezoid_from_cruise", "trapezoid_time_optimal", "trapezoid_coeffs"]


def trapezoid_coeffs(q0: ArrayLike, h: ArrayLike, duration: ArrayLike, accel_time: ArrayLike) -> PieceTable:
    """Breakpoints (..., 4) and cubic coefficients (..., 3, 4) of symmetric trapezoids.

    Vectorised over joints: ``q0``, ``h`` (rad) broadcast with ``duration`` and
    ``accel_time`` (s). Cruise velocity ``h/(T − Ta)``, acceleration ``h/(Ta·(T − Ta))``.
    """
    q0, h, big_t, ta = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in (q0, h, duration, accel_time)))
    with np.errstate(divide="ignore", invalid="ignore"):
        vc = np.where(big_t > 0, h / (big_t - ta), 0.0)
        acc = np.where(ta > 0, vc / ta, 0.0)
    zero = np.zeros_like(h)
    breaks = np.stack([zero, ta, big_t - ta, big_t], axis=-1)
    q = np.stack([q0, q0 + 0.5 * vc * ta, q0 + h - 0.5 * vc * ta], axis=-1)
    v = np.stack([zero, vc, vc], axis=-1)
    a = np.stack([acc, zero, -acc], axis=-1)
    coeffs = np.stack([q, v, 0.5 * a, np.zeros_like(a)], axis=-1)
    return PieceTable(breaks, coeffs)


def trapezoid(q0: float, q1: float, *, duration: float, accel_time: float) -> PiecewisePolynomial:
    """Rest-to-rest trapezoidal profile of given duration and acceleration time.

    Parameters
    ----------
    q0, q1 : float
        Start and end position, rad.
    duration : float
        ``T`` > 0, s.
    accel_time : float
        ``Ta``, 0 < Ta ≤ T/2, s (``Ta = T/2`` is the triangular profile).

    Examples
    --------
    The TVP example of [Rocco, p. 49] (``T`` = 4 s, ``Ta`` = 1 s, 0 → 30°) cruises at 10°/s:

    >>> p = trapezoid(0.0, 30.0, duration=4.0, accel_time=1.0)
    >>> float(p.sample(2.0).qd[0, 0])
    10.0
    """
    q0 = as_scalar("q0", q0)
    q1 = as_scalar("q1", q1)
    big_t = as_positive_scalar("duration", duration)
    ta = as_positive_scalar("accel_time", accel_time)
    if ta > 0.5 * big_t * (1.0 + 1e-12):
        raise InvalidInput(
            f"`accel_time` = {ta!r} s must be at most half of `duration` = {big_t!r} s "
            "(acceleration and deceleration do not overlap)"
        )
    ta = min(ta, 0.5 * big_t)
    breaks, coeffs = trapezoid_coeffs(q0, q1 - q0, big_t, ta)
    return PiecewisePolynomial(breaks[None, :], coeffs[None, :, :])


def trapezoid_from_cruise(q0: float, q1: float, *, duration: float, cruise_velocity: float) -> PiecewisePolynomial:
    """Rest-to-rest trapezoid of given duration and cruise speed ([Niku, §5.5.3]).

    The blend time is ``tb = (qi − qf + ω·T)/ω``; it exists when ``|h|/T < |ω| ≤ 2|h|/T``.
    """
    q0 = as_scalar("q0", q0)
    q1 = as_scalar("q1", q1)
    big_t = as_positive_scalar("duration", duration)
    omega = abs(as_positive_scalar("cruise_velocity", abs(cruise_velocity) if cruise_velocity else 0.0))
    h = abs(q1 - q0)
    if not (h / big_t < omega <= 2.0 * h / big_t * (1.0 + 1e-12)):
        raise InvalidInput(
            f"`cruise_velocity` = {omega!r} must satisfy |h|/T < ω ≤ 2|h|/T = "
            f"({h / big_t!r}, {2 * h / big_t!r}] for |h| = {h!r} in T = {big_t!r} s"
        )
    tb = (omega * big_t - h) / omega
    return trapezoid(q0, q1, duration=big_t, accel_time=min(tb, 0.5 * big_t))


def trapezoid_time_optimal(
    q0: float,
    q1: float,
    *,
    velocity: float,
    acceleration: float,
    v0: float = 0.0,
    v1: float = 0.0,
) -> PiecewisePolynomial:
    """Time-optimal trapezoidal profile under velocity and acceleration limits.

    Rest to rest: ``Ta = v/a`` and ``T = (|h|·a + v²)/(a·v)`` when ``|h| > v²/a``,
    otherwise triangular with ``T = 2√(|h|/a)``. With boundary velocities ``v0``, ``v1``
    (``|v0|, |v1| ≤ v``) the fastest profile through a peak velocity is found.

    Parameters
    ----------
    q0, q1 : float
        Start and end position, rad.
    velocity, acceleration : float
        Limits ``v`` (rad/s) and ``a`` (rad/s²), > 0.
    v0, v1 : float
        Start and end velocity, rad/s.

    Returns
    -------
    PiecewisePolynomial
        One joint, up to three pieces with acceleration ``±a`` or 0.

    Raises
    ------
    InvalidInput
        Non-finite values, non-positive limits, or a boundary velocity above ``velocity``.

    Examples
    --------
    >>> p = trapezoid_time_optimal(0.0, 3.0, velocity=1.0, acceleration=1.0)  # |h| > v²/a
    >>> p.duration  # |h|/v + v/a
    4.0
    """
    q0, q1, v0, v1, v = axis_inputs(q0, q1, v0, v1, velocity)
    a = as_positive_scalar("acceleration", acceleration)
    shape = solve_time_optimal(q1 - q0, v0, v1, v, a, np.inf)
    segs = profile_segments(q0, v0, v1, shape.vp, shape.tv, a, np.inf)
    breaks, coeffs = segments_to_coeffs(*segs)
    return PiecewisePolynomial(breaks[None, :], coeffs[None, :, :])
