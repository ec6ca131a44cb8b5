"""The choices of multi-point interpolation, as ``Literal`` types (importing nothing heavy).

The command line reads its ``--method`` and ``--bc`` choices from here, so they are the
library's own words.
"""

from __future__ import annotations

from typing import Literal, get_args

__all__ = ["METHODS", "SPLINE_ENDS", "Method", "SplineEnds"]

#: A multi-point interpolation method of :func:`motionstack.joint.interpolate`.
Method = Literal["polynomial", "cubic", "spline", "lspb", "tvp", "353", "434"]
METHODS: tuple[str, ...] = get_args(Method)

#: The end conditions of a cubic spline.
SplineEnds = Literal["clamped", "natural", "periodic"]
SPLINE_ENDS: tuple[str, ...] = get_args(SplineEnds)
