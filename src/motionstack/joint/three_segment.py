"""Three-segment trajectories: 3-5-3 and 4-3-4 (lift-off, travel, set-down).

[Niku, §5.5.5] (after Fu, Gonzalez and Lee, *Robotics: Control, Sensing, Vision and
Intelligence*, §4.4). Four knots — start, lift-off, set-down, goal — are joined by three
polynomials of the named degrees: 3-5-3 uses cubics at the ends and a quintic in the
middle; 4-3-4 uses quartics at the ends and a cubic in the middle. Both have 14
coefficients per joint, fixed by 14 conditions:

* start: position, velocity ``v0``, acceleration ``a0`` (default 0);
* lift-off and set-down: position reached from both sides, velocity and acceleration
  continuous (4 conditions each);
* goal: position, velocity ``v1``, acceleration ``a1`` (default 0).

The system is solved for all joints at once, in each segment's normalised time
``u = τ/T_i ∈ [0, 1]`` (rows scaled so velocities carry ``T`` and accelerations ``T²``).
"""

from __future__ import annotations

from math import factorial

import numpy as np

from ..errors import InvalidInput
from ..timing import PiecewisePolynomial
from ..validation import FloatArray
from .knots import Knots

__all__ = ["THREE_SEGMENT_DEGREES", "three_segment"]

THREE_SEGMENT_DEGREES = {"353": (3, 5, 3), "434": (4, 3, 4)}


def _basis(degree: int, u: float, order: int) -> FloatArray:
    """Row of ``d^order/du^order u^i`` at ``u`` for ``i = 0..degree``."""
    row = np.zeros(degree + 1)
    for i in range(order, degree + 1):
        row[i] = factorial(i) / factorial(i - order) * u ** (i - order)
    return row


def three_segment(
    knots: Knots,
    degrees: tuple[int, int, int],
    *,
    v0: FloatArray,
    v1: FloatArray,
    a0: FloatArray,
    a1: FloatArray,
) -> PiecewisePolynomial:
    """The three-segment trajectory of the given degrees through four knots.

    Parameters
    ----------
    knots : Knots
        Exactly 4 knots (start, lift-off, set-down, goal); times s, points rad.
    degrees : (int, int, int)
        Polynomial degree of each segment, with ``Σ (d + 1) = 14``.
    v0, v1 : ndarray, shape (dof,)
        Boundary velocities, rad/s.
    a0, a1 : ndarray, shape (dof,)
        Boundary accelerations, rad/s².

    Returns
    -------
    PiecewisePolynomial
        Three pieces per joint, ascending local coefficients padded to the highest degree.

    Raises
    ------
    InvalidInput
        Not 4 knots, or degrees that do not give 14 coefficients.
    """
    name = "".join(map(str, degrees))
    if knots.n != 4:
        raise InvalidInput(
            f"method {name!r} needs exactly 4 knots (start, lift-off, set-down, goal), got "
            f"{knots.n} — hint: use method 'spline' for any number of knots"
        )
    if sum(d + 1 for d in degrees) != 14:
        raise InvalidInput(f"three-segment degrees {degrees} must give 14 coefficients, got {sum(d + 1 for d in degrees)}")
    big_t = knots.durations
    q = knots.q
    dof = q.shape[1]
    offs = np.concatenate([[0], np.cumsum([d + 1 for d in degrees])])
    a = np.zeros((14, 14))
    b = np.zeros((14, dof))
    row = 0

    def put(seg: int, u: float, order: int, scale: float) -> None:
        a[row, offs[seg] : offs[seg + 1]] += scale * _basis(degrees[seg], u, order)

    # start: q, T·q̇, T²·q̈ of segment 0 at u = 0
    for order, value in ((0, q[0]), (1, v0 * big_t[0]), (2, a0 * big_t[0] ** 2)):
        put(0, 0.0, order, 1.0)
        b[row] = value
        row += 1
    for k in (1, 2):  # lift-off (k = 1) and set-down (k = 2)
        left, right = k - 1, k
        put(left, 1.0, 0, 1.0)
        b[row] = q[k]
        row += 1
        put(right, 0.0, 0, 1.0)
        b[row] = q[k]
        row += 1
        ratio = big_t[left] / big_t[right]
        put(left, 1.0, 1, 1.0)
        put(right, 0.0, 1, -ratio)
        row += 1
        put(left, 1.0, 2, 1.0)
        put(right, 0.0, 2, -ratio * ratio)
        row += 1
    for order, value in ((0, q[3]), (1, v1 * big_t[2]), (2, a1 * big_t[2] ** 2)):
        put(2, 1.0, order, 1.0)
        b[row] = value
        row += 1
    cond = np.linalg.cond(a)
    if not np.isfinite(cond) or cond > 1e14:
        raise InvalidInput(
            f"method {name!r}: the 14×14 boundary-condition system is singular for these knot "
            f"times (condition number {cond:.3g}) — hint: make the segments less disparate"
        )
    coef_u = np.linalg.solve(a, b)  # (14, dof), in normalised time per segment
    width = max(degrees) + 1
    coeffs = np.zeros((dof, 3, width))
    for seg, d in enumerate(degrees):
        c = coef_u[offs[seg] : offs[seg + 1]]  # (d + 1, dof)
        coeffs[:, seg, : d + 1] = (c / big_t[seg] ** np.arange(d + 1)[:, None]).T
    return PiecewisePolynomial(knots.t, coeffs)
