"""Cubic splines through the knots: continuous position, velocity and acceleration.

[Rocco, pp. 71–79]. Unknown knot velocities solve the tridiagonal, diagonally
dominant system obtained from continuity of acceleration at the inner knots,

``T_{k+1} v_k + 2(T_k + T_{k+1}) v_{k+1} + T_k v_{k+2}
= 3/(T_k T_{k+1}) · (T_k² (q_{k+2} − q_{k+1}) + T_{k+1}² (q_{k+1} − q_k))``,

then every segment is the cubic of :func:`~motionstack.joint.cubic.cubic_coefficients`.
End conditions:

* ``clamped`` — assigned end velocities ``v0``, ``v1`` (default 0; [Rocco, p. 76]);
* ``natural`` — zero end accelerations: ``2v_1 + v_2 = 3R_1``, ``v_{n−1} + 2v_n = 3R_{n−1}``;
* ``periodic`` — first point equal to the last, velocity and acceleration continuous
  across the wrap: a cyclic tridiagonal system, solved with two banded solves and the
  Sherman–Morrison formula.

The banded systems are solved with :func:`scipy.linalg.solve_banded` for all joints at
once (one right-hand side column per joint). The results agree with
:class:`scipy.interpolate.CubicSpline` for the same end conditions.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import solve_banded

from ..errors import InvalidInput
from ..timing import PiecewisePolynomial
from ..validation import FloatArray
from .cubic import cubic_coefficients
from .interpolation_methods import SPLINE_ENDS, SplineEnds
from .knots import Knots

__all__ = ["spline_velocities", "cubic_spline", "check_periodic"]

_PERIODIC_RTOL = 1e-12  # first and last point must agree to this (relative to max(1, |q|))


def _inner_rhs(big_t: FloatArray, q: FloatArray) -> FloatArray:
    """Right-hand sides of the inner-knot equations, shape (n − 2, dof)."""
    t0, t1 = big_t[:-1, None], big_t[1:, None]
    dq = np.diff(q, axis=0)
    return 3.0 / (t0 * t1) * (t0 * t0 * dq[1:] + t1 * t1 * dq[:-1])


def check_periodic(q: FloatArray) -> FloatArray:
    """``q`` with its last row set exactly to the first, after checking they agree.

    Raises
    ------
    InvalidInput
        The first and last points differ (naming the joint and both values).
    """
    scale = max(1.0, float(np.max(np.abs(q))))
    diff = np.abs(q[-1] - q[0])
    bad = np.flatnonzero(diff > _PERIODIC_RTOL * scale)
    if bad.size:
        j = int(bad[0])
        n = q.shape[0]
        raise InvalidInput(
            f"periodic ends need the last point equal to the first, but joint {j + 1} has "
            f"points[0, {j}] = {float(q[0, j])!r} and points[{n - 1}, {j}] = {float(q[-1, j])!r} "
            "— hint: append the first point as the last knot, or use bc='clamped'"
        )
    q = q.copy()
    q[-1] = q[0]
    return q


def spline_velocities(
    t: FloatArray,
    q: FloatArray,
    *,
    bc: SplineEnds = "clamped",
    v0: FloatArray | None = None,
    v1: FloatArray | None = None,
) -> FloatArray:
    """Knot velocities of the cubic spline, shape (n, dof), rad/s.

    Parameters
    ----------
    t : ndarray, shape (n,)
        Knot times, s, strictly increasing.
    q : ndarray, shape (n, dof)
        Knot positions, rad (for ``periodic`` the last row equals the first).
    bc : {"clamped", "natural", "periodic"}
        End conditions (see the module notes).
    v0, v1 : ndarray, shape (dof,), optional
        Assigned end velocities for ``clamped`` (default 0), rad/s.

    Examples
    --------
    The worked example of [Rocco, p. 79], degrees, zero end velocities:

    >>> t = np.array([0., 2, 4, 8, 10]); q = np.array([[10.], [20], [0], [30], [40]])
    >>> np.round(spline_velocities(t, q).ravel(), 4)
    array([ 0.    , -1.9336, -7.2656,  9.9609,  0.    ])
    """
    n, dof = q.shape
    big_t = np.diff(t)
    if bc == "clamped":
        vs = np.zeros(dof) if v0 is None else v0
        ve = np.zeros(dof) if v1 is None else v1
        v = np.empty((n, dof))
        v[0], v[-1] = vs, ve
        if n == 2:
            return v
        m = n - 2
        rhs = _inner_rhs(big_t, q)
        rhs[0] -= big_t[1] * vs
        rhs[-1] -= big_t[-2] * ve
        ab = np.zeros((3, m))
        ab[0, 1:] = big_t[: m - 1]
        ab[1] = 2.0 * (big_t[:-1] + big_t[1:])
        ab[2, :-1] = big_t[2:]
        v[1:-1] = solve_banded((1, 1), ab, rhs, overwrite_ab=True, overwrite_b=True, check_finite=False)
        return v
    if bc == "natural":
        dq = np.diff(q, axis=0)
        rhs = np.empty((n, dof))
        rhs[0] = 3.0 * dq[0]
        rhs[1:-1] = _inner_rhs(big_t, q)
        rhs[-1] = 3.0 * dq[-1]
        ab = np.zeros((3, n))
        # Row 0 scaled by T_1: 2T_1 v_1 + T_1 v_2 = 3(q_2 − q_1); last row likewise.
        ab[1, 0], ab[0, 1] = 2.0 * big_t[0], big_t[0]
        ab[1, -1], ab[2, -2] = 2.0 * big_t[-1], big_t[-1]
        if n > 2:
            ab[0, 2:] = big_t[:-1]
            ab[1, 1:-1] = 2.0 * (big_t[:-1] + big_t[1:])
            ab[2, :-2] = big_t[1:]
        return solve_banded((1, 1), ab, rhs, overwrite_ab=True, overwrite_b=True, check_finite=False)
    if bc == "periodic":
        return _periodic_velocities(big_t, q)
    raise InvalidInput(f"unknown `bc` {bc!r}; choose one of: {', '.join(SPLINE_ENDS)}")


def _periodic_velocities(big_t: FloatArray, q: FloatArray) -> FloatArray:
    """Cyclic system for v_1..v_{n−1} (v_n = v_1); rows are the knots 1..n−1."""
    n, dof = q.shape
    m = n - 1
    t_prev = np.roll(big_t, 1)  # segment ending at knot k (wrapping to the last one)
    t_next = big_t  # segment starting at knot k
    dq = np.diff(q, axis=0)
    dq_prev = np.roll(dq, 1, axis=0)
    rhs = 3.0 / (t_prev * t_next)[:, None] * ((t_prev * t_prev)[:, None] * dq + (t_next * t_next)[:, None] * dq_prev)
    diag = 2.0 * (t_prev + t_next)
    lower = t_next  # coefficient of v_{k−1} in row k
    upper = t_prev  # coefficient of v_{k+1} in row k
    v = np.empty((n, dof))
    if m <= 3:
        a = np.zeros((m, m))
        for k in range(m):  # at most three rows: the cycle folds onto itself
            a[k, k] += diag[k]
            a[k, (k - 1) % m] += lower[k]
            a[k, (k + 1) % m] += upper[k]
        v[:-1] = np.linalg.solve(a, rhs)
    else:
        alpha = lower[0]  # A[0, m−1]
        beta = upper[m - 1]  # A[m−1, 0]
        gamma = -diag[0]
        ab = np.zeros((3, m))
        ab[0, 1:] = upper[:-1]
        ab[1] = diag
        ab[2, :-1] = lower[1:]
        ab[1, 0] -= gamma
        ab[1, -1] -= alpha * beta / gamma
        u = np.zeros((m, 1))
        u[0, 0], u[-1, 0] = gamma, beta
        both = solve_banded((1, 1), ab, np.hstack([rhs, u]), overwrite_ab=True, check_finite=False)
        y, z = both[:, :dof], both[:, dof:]
        # A = B + u wᵀ with w = (1, 0, …, 0, alpha/gamma)
        wy = y[0] + (alpha / gamma) * y[-1]
        wz = z[0, 0] + (alpha / gamma) * z[-1, 0]
        v[:-1] = y - z * (wy / (1.0 + wz))
    v[-1] = v[0]
    return v


def cubic_spline(
    knots: Knots,
    *,
    bc: SplineEnds = "clamped",
    v0: FloatArray | None = None,
    v1: FloatArray | None = None,
) -> tuple[PiecewisePolynomial, FloatArray]:
    """The cubic spline through ``knots`` and its knot velocities (rad/s).

    See :func:`spline_velocities` for the parameters; ``knots.q`` must already satisfy
    :func:`check_periodic` for ``bc="periodic"``.
    """
    v = spline_velocities(knots.t, knots.q, bc=bc, v0=v0, v1=v1)
    return PiecewisePolynomial(knots.t, cubic_coefficients(knots.t, knots.q, v)), v
