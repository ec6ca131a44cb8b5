"""Double-S (seven-segment, jerk-limited) time-optimal profiles.

Piecewise-constant jerk ``±j``, acceleration bounded by ``a``, velocity by ``v``: up to seven
segments (jerk up, constant acceleration, jerk down, cruise, and the mirror image). Handles
rest-to-rest and non-zero boundary velocities (zero boundary accelerations), including the
cases where the velocity or the acceleration limit is not reached (Biagiotti & Melchiorri,
§3.4). The duration equals Ruckig's time-optimal duration (checked in the tests).

A rest-to-rest motion that reaches no limit lasts ``4·(|h|/(2j))^{1/3}``.
"""

from __future__ import annotations

from ..validation import as_positive_scalar
from ._axis import as_jerk, axis_inputs
from .piecewise import PiecewisePolynomial
from .time_optimal_profile import profile_segments, segments_to_coeffs, solve_time_optimal

__all__ = ["double_s"]


def double_s(
    q0: float,
    q1: float,
    *,
    velocity: float,
    acceleration: float,
    jerk: float | None,
    v0: float = 0.0,
    v1: float = 0.0,
) -> PiecewisePolynomial:
    """Time-optimal jerk-limited profile from ``q0`` (velocity ``v0``) to ``q1`` (``v1``).

    Parameters
    ----------
    q0, q1 : float
        Start and end position, rad.
    velocity, acceleration, jerk : float
        Limits in rad/s, rad/s², rad/s³, all > 0 (``jerk=None`` gives the trapezoid).
    v0, v1 : float
        Boundary velocities, rad/s, within the velocity limit; boundary accelerations are 0.

    Returns
    -------
    PiecewisePolynomial
        One joint, seven cubic pieces (some of zero length).

    Examples
    --------
    >>> p = double_s(0.0, 1e-3, velocity=2.0, acceleration=5.0, jerk=50.0)
    >>> round(p.duration, 6) == round(4 * (1e-3 / (2 * 50.0)) ** (1 / 3), 6)
    True
    """
    q0, q1, v0, v1, v = axis_inputs(q0, q1, v0, v1, velocity)
    a = as_positive_scalar("acceleration", acceleration)
    j = as_jerk(jerk)
    shape = solve_time_optimal(q1 - q0, v0, v1, v, a, j)
    segs = profile_segments(q0, v0, v1, shape.vp, shape.tv, a, j)
    breaks, coeffs = segments_to_coeffs(*segs)
    return PiecewisePolynomial(breaks[None, :], coeffs[None, :, :])
