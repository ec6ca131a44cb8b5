"""Canonical angles: the one wrapping rule of every angle the library reports.

An angle is a point of the circle. Every heading, wrapped joint angle and Euler angle that
motionstack reports lies in ``(−π, π]``: ``−π`` and ``+π`` are the same point and are
reported as ``+π``. An angle within :data:`BRANCH_CUT_TOL` of ``−π`` (where the sign of a
rounding error decides between ``−π + ε`` and ``π − ε``) is reported as ``+π`` too, so that
the reported value does not depend on the last bits of a CPU's arithmetic. Compare angles
with :func:`angle_difference` (modulo 2π), never as plain numbers.

Examples
--------
>>> import numpy as np
>>> from motionstack.spatial import angle_difference, wrap_angle
>>> float(wrap_angle(-np.pi)), float(wrap_angle(3 * np.pi))
(3.141592653589793, 3.141592653589793)
>>> round(float(np.degrees(angle_difference(np.radians(-179.0), np.radians(179.0)))), 9)
2.0
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..validation import FloatArray, as_float_array

__all__ = ["BRANCH_CUT_TOL", "angle_difference", "wrap_angle"]

#: rad: an angle this close above −π is reported as +π (rounding must not flip its sign).
BRANCH_CUT_TOL = 1e-12

_TWO_PI = 2.0 * np.pi


def wrap_angle(angle: ArrayLike) -> FloatArray:
    """Angle(s) in rad mapped to ``(−π, π]`` (element-wise; ``−π`` becomes ``+π``)."""
    r = np.pi - np.mod(np.pi - as_float_array("angle", angle), _TWO_PI)
    return np.where(r <= -np.pi + BRANCH_CUT_TOL, np.pi, r)


def angle_difference(a: ArrayLike, b: ArrayLike) -> FloatArray:
    """Shortest signed rotation ``a ⊖ b`` in rad, in ``(−π, π]`` (element-wise)."""
    return wrap_angle(as_float_array("a", a) - as_float_array("b", b))
