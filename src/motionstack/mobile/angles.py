"""Angles on the circle and configurations on SE(2): wrapping, differences, integration.

A heading is a point of the circle, not of the real line: the difference of two headings
is the shortest signed rotation between them, and integrating a heading rate moves along
the circle. Headings and their differences follow the library's one angle rule
(:mod:`motionstack.spatial.angles`): canonical in ``(−π, π]``, so that ``θ = 179°`` and
``θ = -179°`` are 2° apart, not 358°, and a heading of −π is reported as +π.

Examples
--------
>>> import numpy as np
>>> from motionstack.mobile.angles import angle_difference, wrap_angle
>>> round(float(np.degrees(angle_difference(np.radians(-179.0), np.radians(179.0)))), 9)
2.0
>>> float(wrap_angle(3 * np.pi))
3.141592653589793
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..spatial import angle_difference, wrap_angle
from ..validation import FloatArray, as_float_array

__all__ = ["wrap_angle", "angle_difference", "unwrap_from", "se2_integrate", "se2_difference"]


def unwrap_from(start: float, angles: ArrayLike) -> FloatArray:
    """A continuous copy of ``angles`` (1-D, rad) whose first entry is ``start`` modulo 2π.

    Successive samples never jump by more than π; the result is what an integrator of
    the heading rate would produce from ``start``.
    """
    a = as_float_array("angles", angles, ndim=1)
    if a.size == 0:
        return a
    steps = angle_difference(a[1:], a[:-1])
    first = float(start) + float(angle_difference(a[0], start))
    return first + np.concatenate(([0.0], np.cumsum(steps)))


def se2_integrate(pose: ArrayLike, twist: ArrayLike, period: ArrayLike) -> FloatArray:
    """Move pose(s) ``(x, y, θ)`` by a constant body twist ``(v, ω)`` for ``period`` s — exactly.

    The motion is the arc of radius ``v/ω`` (a straight line when ``ω = 0``); the heading
    of the result is wrapped to ``(−π, π]``. Shapes broadcast: ``pose (..., 3)``,
    ``twist (..., 2)`` (m/s, rad/s), ``period (...)`` (s).
    """
    p = as_float_array("pose", pose)
    w = as_float_array("twist", twist)
    h = as_float_array("period", period)
    x, y, th = p[..., 0], p[..., 1], p[..., 2]
    v, om = w[..., 0], w[..., 1]
    dth = om * h
    # sin(dth)/dth and (1 - cos dth)/dth, stable at dth -> 0 (series below 1e-4)
    small = np.abs(dth) < 1e-4
    safe = np.where(small, 1.0, dth)
    sinc = np.where(small, 1.0 - dth**2 / 6.0, np.sin(safe) / safe)
    cosc = np.where(small, dth / 2.0 - dth**3 / 24.0, (1.0 - np.cos(safe)) / safe)
    d = v * h
    dx = d * (np.cos(th) * sinc - np.sin(th) * cosc)
    dy = d * (np.sin(th) * sinc + np.cos(th) * cosc)
    return np.stack([x + dx, y + dy, wrap_angle(th + dth)], axis=-1)


def se2_difference(a: ArrayLike, b: ArrayLike) -> FloatArray:
    """``a ⊖ b`` for poses ``(x, y, θ[, …])``: position difference, heading on the circle."""
    pa = as_float_array("a", a)
    pb = as_float_array("b", b)
    d = pa - pb
    d[..., 2] = angle_difference(pa[..., 2], pb[..., 2])
    return d
