"""Piecewise cubics through the knots with given (or heuristic) knot velocities.

[Rocco, pp. 67–70]. On segment ``k`` (local time ``τ ∈ [0, T_k]``) the cubic
meets position and velocity at both knots:

``a0 = q_k``, ``a1 = v_k``, ``a2 = (3(q_{k+1} − q_k)/T_k − 2v_k − v_{k+1})/T_k``,
``a3 = (2(q_k − q_{k+1})/T_k + v_k + v_{k+1})/T_k²``.

Position and velocity are continuous; acceleration jumps at the knots. When only the
positions are given, the knot velocities follow the sign rule of [Rocco, p. 69]:
``v_1 = v_n = 0`` and, inside, ``v_k = 0`` where the slope changes sign, else the mean of
the two adjacent slopes ``R_k = (q_k − q_{k−1})/(t_k − t_{k−1})``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..timing import PiecewisePolynomial
from ..validation import FloatArray, as_float_array
from .knots import Knots

__all__ = ["cubic_coefficients", "heuristic_velocities", "as_knot_velocities", "piecewise_cubic"]


def cubic_coefficients(t: FloatArray, q: FloatArray, v: FloatArray) -> FloatArray:
    """Ascending local coefficients of the cubic on each segment, shape (dof, n − 1, 4).

    Parameters
    ----------
    t : ndarray, shape (n,)
        Knot times, s, strictly increasing.
    q, v : ndarray, shape (n, dof)
        Knot positions (rad) and velocities (rad/s).
    """
    big_t = np.diff(t)[:, None]
    r = np.diff(q, axis=0) / big_t
    v0, v1 = v[:-1], v[1:]
    # Allocated as (4, dof, K) and viewed as (dof, K, 4): each coefficient is one
    # contiguous block, and the (dof·K, 4) view PiecewisePolynomial uses is already
    # Fortran-ordered, so building it copies nothing.
    coeffs = np.empty((4, q.shape[1], q.shape[0] - 1)).transpose(1, 2, 0)
    coeffs[:, :, 0] = q[:-1].T
    coeffs[:, :, 1] = v0.T
    coeffs[:, :, 2] = ((3.0 * r - 2.0 * v0 - v1) / big_t).T
    coeffs[:, :, 3] = ((v0 + v1 - 2.0 * r) / (big_t * big_t)).T
    return coeffs


def heuristic_velocities(t: FloatArray, q: FloatArray) -> FloatArray:
    """Knot velocities by the sign rule of [Rocco, p. 69], shape (n, dof), rad/s.

    ``v_1 = v_n = 0``; inside, ``v_k = 0`` if ``sign(R_k) ≠ sign(R_{k+1})`` else
    ``(R_k + R_{k+1})/2``, with ``R_k`` the slope of the segment ending at knot ``k``.

    Examples
    --------
    The worked example of [Rocco, p. 70] (degrees): slopes 5, −10, 7.5, 5 °/s.

    >>> heuristic_velocities(np.array([0., 2, 4, 8, 10]), np.array([[10.], [20], [0], [30], [40]])).ravel()
    array([0.  , 0.  , 0.  , 6.25, 0.  ])
    """
    r = np.diff(q, axis=0) / np.diff(t)[:, None]
    v = np.zeros_like(q)
    same = np.sign(r[:-1]) == np.sign(r[1:])
    v[1:-1] = np.where(same, 0.5 * (r[:-1] + r[1:]), 0.0)
    return v


def as_knot_velocities(value: ArrayLike, n: int, dof: int) -> FloatArray:
    """Given knot velocities as shape (n, dof); a 1-D input of length n is one joint.

    Raises
    ------
    InvalidInput
        NaN/inf (naming the knot) or a shape other than (n, dof) / (n,) for one joint.
    """
    v = as_float_array("velocities", value)
    if v.ndim == 1 and dof == 1:
        v = v[:, None]
    if v.shape != (n, dof):
        raise InvalidInput(
            f"wrong argument size: `velocities` expected shape ({n}, {dof}) — one row per "
            f"knot, one column per joint — got {v.shape}"
        )
    return np.array(v, dtype=np.float64)


def piecewise_cubic(knots: Knots, *, velocities: FloatArray | None = None) -> tuple[PiecewisePolynomial, FloatArray]:
    """The piecewise cubic through ``knots`` and its knot velocities (rad/s).

    ``velocities`` (n, dof) are used as given; ``None`` applies :func:`heuristic_velocities`.
    """
    v = heuristic_velocities(knots.t, knots.q) if velocities is None else velocities
    return PiecewisePolynomial(knots.t, cubic_coefficients(knots.t, knots.q, v)), v
