"""The orientation interpolation methods, as a ``Literal`` (importing nothing heavy).

The command line reads its ``--orientation`` choices from here.
"""

from __future__ import annotations

from typing import Literal, get_args

__all__ = ["ORIENTATION_METHODS", "OrientationMethod"]

#: How :func:`motionstack.cartesian.orientation_interpolator` turns one tool orientation into another.
OrientationMethod = Literal["slerp", "axis-angle", "euler"]
ORIENTATION_METHODS: tuple[str, ...] = get_args(OrientationMethod)
