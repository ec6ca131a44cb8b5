"""Exact extrema of piecewise polynomials, and the limit check built on them.

Every multi-point trajectory is a :class:`~motionstack.timing.PiecewisePolynomial`. The
largest value of a derivative on a piece is attained at an end of the piece or at a real
root of the next derivative inside it, so peaks are computed exactly — no sampling grid
that could step over a narrow peak. Roots of all pieces are found at once, as the
eigenvalues of stacked companion matrices (grouped by effective degree), in the
normalised local time ``u = dt / T_piece ∈ [0, 1]``.

:func:`verify_limits` is the gate every method passes its result through: it raises
:class:`~motionstack.LimitViolation` naming the joint, the quantity, the time, the segment
and the value, so no trajectory that breaks the limits it was given leaves the library.
"""

from __future__ import annotations

import warnings
from typing import NamedTuple

import numpy as np

from ..errors import LimitViolation, LimitWarning
from ..limits import LIMIT_RTOL, JointLimits, JointPositionConstraint, joint_constraints
from ..validation import FloatArray
from .piecewise import PiecewisePolynomial
from .polynomial_extrema import Extrema, derivative_coeffs, horner

__all__ = [
    "LIMIT_RTOL",
    "Extrema",
    "extrema",
    "limit_ratios",
    "AccelerationJump",
    "acceleration_jumps",
    "warn_acceleration_steps",
    "verify_limits",
]


def extrema(pp: PiecewisePolynomial, order: int) -> Extrema:
    """Exact minimum and maximum of the ``order``-th derivative of ``pp`` per joint.

    Same as :meth:`PiecewisePolynomial.extrema`.

    Parameters
    ----------
    pp : PiecewisePolynomial
        The trajectory.
    order : int
        0 position, 1 velocity, 2 acceleration, 3 jerk.

    Returns
    -------
    Extrema
        Per joint, the smallest and largest value and where they are attained.
    """
    return pp.extrema(order)


def limit_ratios(pp: PiecewisePolynomial, limits: JointLimits) -> dict[str, float]:
    """Worst ratio ``peak / limit`` over joints for each given derivative limit.

    Keys among ``velocity``, ``acceleration`` and ``jerk``; quantities without a limit are
    omitted. Against signed (asymmetric) bounds a positive value is measured against the
    maximum, a negative one against the minimum. A uniform time scaling by ``k`` divides them by ``k``, ``k²`` and ``k³``.
    """
    out: dict[str, float] = {}
    for c in joint_constraints(limits, quantities=("velocity", "acceleration", "jerk")):
        e = extrema(pp, c.order)
        out[c.quantity] = float(np.max(c.ratio_of_extrema(e.low, e.high)))  # signed bounds: each side its own
    return out


class AccelerationJump(NamedTuple):
    """The largest acceleration step of a trajectory: its size (rad/s²) and time (s)."""

    size: float
    time: float


def acceleration_jumps(pp: PiecewisePolynomial) -> AccelerationJump:
    """Largest step of acceleration between consecutive pieces, and its time (s).

    A step means unbounded jerk there (the piecewise jerk ignores it).

    Returns
    -------
    AccelerationJump
        ``(size, time)``; ``(0, 0)`` for a single piece.
    """
    breaks, coeffs = pp.breaks, pp.coeffs
    dof, k, w = coeffs.shape
    if k < 2 or w < 3:
        return AccelerationJump(0.0, 0.0)
    c2 = derivative_coeffs(coeffs.reshape(dof * k, w), 2)
    length = np.diff(breaks, axis=1).reshape(dof * k, 1)
    end = horner(c2, length).reshape(dof, k)[:, :-1]
    start = c2[:, 0].reshape(dof, k)[:, 1:]
    jump = np.abs(end - start)
    j, i = np.unravel_index(int(np.argmax(jump)), jump.shape)
    return AccelerationJump(float(jump[j, i]), float(breaks[j, i + 1]))


def _segment_of(t: float, knot_times: FloatArray | None) -> str:
    if knot_times is None or knot_times.shape[0] < 2:
        return ""
    k = int(np.clip(np.searchsorted(knot_times, t, side="right") - 1, 0, knot_times.shape[0] - 2))
    return f" (segment {k}, between knots {k} and {k + 1})"


def verify_limits(
    pp: PiecewisePolynomial,
    limits: JointLimits | None,
    *,
    what: str,
    knot_times: FloatArray | None = None,
    hint: str = "give longer knot times, or omit `times` to let the limits set them",
    rtol: float = LIMIT_RTOL,
    smooth_alternative: str = "method 'spline', '353' or '434'",
) -> None:
    """Raise :class:`LimitViolation` unless ``pp`` respects ``limits`` at every instant.

    Velocity, acceleration and jerk peaks and the position range are computed exactly
    per polynomial piece. When a jerk limit is given and the acceleration steps between
    pieces (cubic, LSPB, TVP), a :class:`LimitWarning` says the jerk limit holds inside
    the pieces only.

    Parameters
    ----------
    pp : PiecewisePolynomial
        The trajectory to check.
    limits : JointLimits or None
        Limits for ``pp.dof`` joints; ``None`` checks nothing.
    what : str
        Name used in the message (the method).
    knot_times : ndarray, optional
        Knot times (s), to name the segment where a limit is exceeded.
    hint : str
        How to fix it, appended to the message.
    rtol : float
        Relative slack on each limit.
    smooth_alternative : str
        What to use instead for continuous acceleration (named in the jerk warning).

    Raises
    ------
    LimitViolation
        Some quantity exceeds its limit; the message names joint, value, limit and time.
    """
    if limits is None:
        return
    problems = []
    for c in joint_constraints(limits):
        if isinstance(c, JointPositionConstraint):
            ext = extrema(pp, 0)
            v = c.violation_of_extrema(ext.low, ext.high, t_low=ext.t_low, t_high=ext.t_high, rtol=rtol)
        else:
            ext = extrema(pp, c.order)
            v = c.violation_of_extrema(ext.low, ext.high, t_low=ext.t_low, t_high=ext.t_high, rtol=rtol)
        if v is not None:
            problems.append(v.describe() + _segment_of(v.time, knot_times))
    if problems:
        raise LimitViolation(f"{what}: " + "; ".join(problems) + f" — hint: {hint}")
    if limits.jerk is not None:
        warn_acceleration_steps(acceleration_jumps(pp), limits, duration=pp.duration, what=what,
                                smooth_alternative=smooth_alternative, stacklevel=4)


def warn_acceleration_steps(jump: AccelerationJump, limits: JointLimits, *, duration: float, what: str,
                            smooth_alternative: str, stacklevel: int = 3) -> None:
    """Emit a :class:`LimitWarning` if the acceleration steps although a jerk limit is given.

    Parameters
    ----------
    jump : AccelerationJump
        The largest step (rad/s²) and its time (s), from :func:`acceleration_jumps`.
    limits : JointLimits
        The limits. A step counts when it exceeds 1e-9 of the largest acceleration limit
        plus what the jerk limit builds up over the time resolution of ``duration`` (a
        breakpoint placed to within a few ulps: not a step).
    duration : float
        The trajectory's duration, s.
    what : str
        The motion's name, for the message.
    smooth_alternative : str
        What to use instead for continuous acceleration.
    stacklevel : int
        Passed to :func:`warnings.warn`.

    Warns
    -----
    LimitWarning
        The jerk limit holds inside the polynomial pieces only.
    """
    scale = 1.0 if limits.acceleration is None else float(np.max(limits.acceleration))
    resolution = 0.0 if limits.jerk is None else float(np.max(limits.jerk)) * 16.0 * np.finfo(float).eps * duration
    if jump.size > 1e-9 * max(scale, 1.0) + resolution:
        warnings.warn(
            f"{what}: acceleration steps by {jump.size:.6g} at t = {jump.time:.6g} s; the jerk limit holds "
            f"inside the polynomial pieces only — use {smooth_alternative} for continuous acceleration",
            LimitWarning,
            stacklevel=stacklevel,
        )
