"""Linear curve families for pose-trajectory optimisation: polynomials and clamped B-splines.

A family has a basis ``B(u)`` on the normalised parameter ``u ∈ [0, 1]``: a coordinate is
``x(u) = B(u) · c`` with ``c`` its coefficients (ascending powers of u for polynomials,
[ZhaChen, eq. 17]; control points for splines). Passing through knot values is a linear
constraint ``B(u_i) c = x_i``; :class:`KnotInterpolation` solves it once as
``c = c_p + N z`` (a particular solution plus an orthonormal null-space basis), so an
optimiser moves only the free parameters ``z`` and the knots hold to rounding error.
The particular solution is the curve of least ``∫ |x''|² du`` through the knots (a
straight line for two knots).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import BSpline

from ..errors import InvalidInput
from ..validation import FloatArray, as_float_array, check_choice

__all__ = ["CURVE_KINDS", "CurveBasis", "KnotInterpolation", "LinearCurve"]

CURVE_KINDS = ("polynomial", "spline")
_GAUSS = np.polynomial.legendre.leggauss(64)


@dataclass(frozen=True, slots=True, eq=False)
class CurveBasis:
    """A polynomial of ``order`` k (k + 1 coefficients) or a clamped B-spline.

    Parameters
    ----------
    kind : {'polynomial', 'spline'}
    order : int
        Polynomial order k ≥ 1; for a spline, the number of control points (≥ 4, cubic).
    """

    kind: str
    order: int

    def __post_init__(self) -> None:
        check_choice("kind", self.kind, CURVE_KINDS)
        if not isinstance(self.order, (int, np.integer)) or isinstance(self.order, bool):
            raise InvalidInput(f"`order` must be an integer, got {self.order!r}")
        low = 1 if self.kind == "polynomial" else 4
        if not low <= int(self.order) <= 40:
            raise InvalidInput(f"`order` must be in [{low}, 40] for a {self.kind} curve, got {self.order}")

    @property
    def size(self) -> int:
        """Number of coefficients per coordinate."""
        return int(self.order) + 1 if self.kind == "polynomial" else int(self.order)

    def matrix(self, u: ArrayLike, *, derivative: int = 0) -> FloatArray:
        """Basis values (or their ``derivative``-th u-derivative) at ``u``, shape (N, size)."""
        uu = np.clip(np.atleast_1d(np.asarray(u, dtype=float)), 0.0, 1.0)
        n = self.size
        if self.kind == "polynomial":
            powers = np.arange(n)
            coef = np.ones(n)
            for m in range(derivative):
                coef = coef * np.maximum(powers - m, 0)
            expo = np.maximum(powers - derivative, 0)
            return coef[None, :] * uu[:, None] ** expo[None, :]
        k = 3
        inner = np.linspace(0.0, 1.0, n - k + 1)
        knots = np.concatenate([[0.0] * k, inner, [1.0] * k])
        spl = BSpline(knots, np.eye(n), k, extrapolate=False)
        out = (spl.derivative(derivative) if derivative else spl)(uu)
        return np.nan_to_num(out)

    def gram(self, derivative: int) -> FloatArray:
        """``∫₀¹ B⁽ᵈ⁾ᵀ B⁽ᵈ⁾ du`` (64-point Gauss–Legendre, exact for polynomials of order ≤ 63)."""
        x, w = _GAUSS
        B = self.matrix((x + 1) / 2, derivative=derivative)
        return B.T @ (B * (w / 2)[:, None])


class KnotInterpolation:
    """Curves of a :class:`CurveBasis` through knot values: ``c = c_p + N z``.

    Parameters
    ----------
    basis : CurveBasis
    knot_u : array_like, shape (m,)
        Knot parameters in [0, 1], increasing.
    knot_values : array_like, shape (m, D)
        Values of the D coordinates at the knots.

    Raises
    ------
    InvalidInput
        Fewer than two knots, parameters not increasing in [0, 1], or more knots than the
        family can pass through (``order`` too low).
    """

    def __init__(self, basis: CurveBasis, knot_u: ArrayLike, knot_values: ArrayLike) -> None:
        self.basis = basis
        u = as_float_array("knot_u", knot_u, ndim=1)
        vals = as_float_array("knot_values", knot_values, ndim=2)
        if u.shape[0] < 2 or vals.shape[0] != u.shape[0]:
            raise InvalidInput(f"need at least two knots with one value row each, got {u.shape[0]} parameters "
                               f"and {vals.shape[0]} rows")
        if u[0] < 0 or u[-1] > 1 or np.any(np.diff(u) <= 0):
            raise InvalidInput(f"`knot_u` must increase within [0, 1], got {u.tolist()}")
        if u.shape[0] >= basis.size:
            raise InvalidInput(f"{u.shape[0]} knots leave no freedom to a {basis.kind} of {basis.size} coefficients "
                               f"— hint: raise `order` above {u.shape[0] - (1 if basis.kind == 'polynomial' else 0)}")
        self.knot_u, self.knot_values = u, vals
        A = basis.matrix(u)
        self.A = A
        H = basis.gram(2) + 1e-12 * np.eye(basis.size)
        n, m = basis.size, u.shape[0]
        kkt = np.block([[H, A.T], [A, np.zeros((m, m))]])
        rhs = np.vstack([np.zeros((n, vals.shape[1])), vals])
        self.particular = np.linalg.solve(kkt, rhs)[:n].T           # (D, n)
        _, _, vt = np.linalg.svd(A)
        self.null = vt[m:].T                                          # (n, n − m)

    @property
    def free(self) -> int:
        """Free parameters per coordinate."""
        return int(self.null.shape[1])

    @property
    def dim(self) -> int:
        """Number of coordinates D."""
        return int(self.knot_values.shape[1])

    def coefficients(self, z: ArrayLike) -> FloatArray:
        """Coefficients (D, size) from free parameters ``z`` of shape (D·free,) or (D, free)."""
        zz = np.asarray(z, dtype=float).reshape(self.dim, self.free)
        return self.particular + zz @ self.null.T

    def free_parameters(self, coefficients: ArrayLike) -> FloatArray:
        """The ``z`` (D·free,) of coefficients (D, size) that satisfy the knots (least squares otherwise)."""
        c = np.asarray(coefficients, dtype=float).reshape(self.dim, self.basis.size)
        return ((c - self.particular) @ self.null).ravel()

    def residual(self, coefficients: ArrayLike) -> float:
        """Largest |B(u_i) c − x_i| over knots and coordinates."""
        c = np.asarray(coefficients, dtype=float).reshape(self.dim, self.basis.size)
        return float(np.max(np.abs(c @ self.A.T - self.knot_values.T)))


class LinearCurve:
    """A 3-D curve ``r(t) = B(t / T) · c`` on ``t ∈ [0, T]`` — a :class:`~motionstack.cartesian.BaseCurve`.

    Parameters
    ----------
    basis : CurveBasis
    coefficients : array_like, shape (D, size), D ≤ 3
        Coefficients of each coordinate (missing coordinates are zero).
    duration : float
        T, s (1 for the normalised parameter).
    """

    def __init__(self, basis: CurveBasis, coefficients: ArrayLike, duration: float = 1.0) -> None:
        c = as_float_array("coefficients", coefficients, ndim=2)
        if c.shape[1] != basis.size or c.shape[0] > 3:
            raise InvalidInput(f"`coefficients` must have shape (≤3, {basis.size}), got {c.shape}")
        self.basis, self.coefficients, self.duration = basis, c, float(duration)
        self.domain = (0.0, self.duration)

    def evaluate(self, t: FloatArray, *, orders: int = 2) -> tuple[FloatArray, ...]:
        """``(r, ṙ, r̈)`` (and r⃛ with ``orders=3``) at times ``t``, each (N, 3)."""
        u = np.asarray(t, dtype=float) / self.duration
        out = []
        for d in range(orders + 1):
            v = self.basis.matrix(u, derivative=d) @ self.coefficients.T / self.duration**d
            full = np.zeros((v.shape[0], 3))
            full[:, : v.shape[1]] = v
            out.append(full)
        return tuple(out)
