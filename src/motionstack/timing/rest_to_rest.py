"""The time-optimal rest-to-rest duration in closed form — the one place motionstack computes it.

Used by the trapezoidal and double-S profiles (:mod:`.time_optimal_profile`), batch
point-to-point durations, knot times from limits and the overlapping-trapezoid timing
([Biagiotti, §3.4]; [Rocco, pp. 47–49]).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from ..validation import FloatArray

__all__ = ["rest_to_rest_duration"]

_TINY_MOTION = 1e-14  # rad: a shorter rest-to-rest move lasts 0 s (its timing would underflow)


def rest_to_rest_duration(h: ArrayLike, v: ArrayLike, a: ArrayLike, *, j: ArrayLike = math.inf) -> FloatArray:
    """Time-optimal rest-to-rest duration over ``|h|`` under limits ``v``, ``a``, ``j``, s.

    The one place motionstack computes it (point-to-point timing and profiles, batch
    durations, knot times, overlap windows). With ``T(v)`` the shortest time to reach
    ``v`` from rest (``a/j + v/a``, or ``2·√(v/j)`` when ``a`` is not reached),

    * ``T = |h|/v + T(v)`` if ``|h| ≥ v·T(v)`` (cruise at ``v``);
    * ``T = 2·(a/j + vp/a)`` with ``vp²/a + vp·a/j = |h|`` (acceleration limit reached);
    * ``T = 4·(|h|/(2j))^{1/3}`` if ``|h| < 2a³/j²`` (only the jerk limit is reached);

    and with ``j = inf`` (trapezoid) ``T = |h|/v + v/a`` or ``2·√(|h|/a)``.

    Parameters
    ----------
    h : array_like
        Displacements, rad (any shape).
    v, a : array_like
        Velocity and acceleration limits, rad/s and rad/s², > 0, broadcast with ``h``
        (scalars are fastest: batches call this once per joint on contiguous rows).
    j : array_like
        Jerk limit, rad/s³, > 0 (``inf``: trapezoidal profile).

    Returns
    -------
    ndarray
        Durations of the broadcast shape, s (0 for displacements below 1e-14 rad).
        Inputs are not validated here (callers do).

    Examples
    --------
    >>> float(rest_to_rest_duration(3.0, 1.0, 1.0))  # cruise: 3/1 + 1/1
    4.0
    >>> float(rest_to_rest_duration(1.0, 10.0, 1.0))  # triangle: 2·√(1/1)
    2.0
    """
    if np.ndim(v) == 0 and np.ndim(a) == 0 and np.ndim(j) == 0:
        return _rest_to_rest_scalar(np.asarray(h, dtype=np.float64), float(v), float(a), float(j))
    h, v, a, j = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in (h, v, a, j)))
    d = np.abs(h)
    with np.errstate(divide="ignore", invalid="ignore"):
        aj = np.where(np.isinf(j), 0.0, a / j)
        t_full = np.where(v >= a * aj, aj + v / a, 2.0 * np.sqrt(v / j))  # reach v from rest
        t = d / v + t_full  # cruising: 2·T(v) + (d − v·T(v))/v
        vp = 0.5 * a * (np.sqrt(aj * aj + 4.0 * d / a) - aj)  # vp²/a + vp·a/j = d
        short = np.where(aj == 0.0, 2.0 * np.sqrt(d / a), 2.0 * (aj + vp / a))
        short = np.where(d < 2.0 * a * aj * aj, 4.0 * np.cbrt(0.5 * d / j), short)  # jerk limit only
    t = np.where(d < v * t_full, short, t)
    return np.where(d < _TINY_MOTION, 0.0, t)


def _rest_to_rest_scalar(h: FloatArray, v: float, a: float, j: float) -> FloatArray:
    """:func:`rest_to_rest_duration` for scalar limits: the branches only where they apply."""
    d = np.abs(h)
    aj = 0.0 if math.isinf(j) else a / j
    t_full = aj + v / a if v >= a * aj else 2.0 * math.sqrt(v / j)  # reach v from rest
    t = d * (1.0 / v)
    t += t_full  # cruising: 2·T(v) + (d − v·T(v))/v
    if t.ndim == 0:
        t = t.reshape(1)
        d = d.reshape(1)
    idx = np.flatnonzero(d < v * t_full)
    if idx.size:
        ds = d.ravel()[idx]
        if aj == 0.0:
            ts = 2.0 * np.sqrt(ds / a)
        else:
            vp = 0.5 * a * (np.sqrt(aj * aj + 4.0 * ds / a) - aj)  # vp²/a + vp·a/j = d
            ts = 2.0 * (aj + vp / a)
            tiny = np.flatnonzero(ds < 2.0 * a * aj * aj)  # acceleration limit not reached either
            if tiny.size:
                dt = ds[tiny]
                ts[tiny] = np.where(dt < _TINY_MOTION, 0.0, 4.0 * np.cbrt(0.5 * dt / j))
        ts[ds < _TINY_MOTION] = 0.0
        t.ravel()[idx] = ts
    return t.reshape(h.shape)


