"""One polynomial of degree n − 1 through all n knots (Vandermonde system).

[Rocco, pp. 64–67]. ``q(t) = a_0 + a_1 t + … + a_{n−1} t^{n−1}`` solves
``T a = Q`` with ``T`` the Vandermonde matrix of the knot times. All derivatives are
continuous, but the system becomes ill-conditioned as ``n`` grows ([Rocco, p. 66] tabulates
the condition number for equally spaced times on [0, 1]: 15.1 for n = 3, 98.87 for 4,
686.4 for 5, 4924 for 6, 1.519·10⁷ for 10), changing one point changes the whole curve,
and the curve oscillates between the knots.

The system is solved in the normalised time ``u = t / t_n ∈ [0, 1]`` (the table's
setting, and the best-scaled form); its 2-norm condition number is reported, and above
:data:`COND_WARN` an :class:`IllConditioned` warning is issued.
"""

from __future__ import annotations

import warnings

import numpy as np

from ..errors import InvalidInput
from ..timing import PiecewisePolynomial
from .knots import Knots

__all__ = ["COND_WARN", "IllConditioned", "vandermonde_polynomial", "warn_if_ill_conditioned"]

#: Condition number above which the fit is called unreliable: cond · ε ≈ 2·10⁻⁸, the
#: relative error that may then appear in the passage through the points (our position
#: tolerance is 10⁻⁸).
COND_WARN = 1e8


class IllConditioned(UserWarning):
    """A linear system was solved, but its condition number makes the result unreliable."""


def warn_if_ill_conditioned(cond: float, n: int, *, stacklevel: int = 2) -> bool:
    """Issue :class:`IllConditioned` when ``cond`` exceeds :data:`COND_WARN`; whether it did."""
    if cond <= COND_WARN:
        return False
    warnings.warn(
        f"polynomial: the Vandermonde system of {n} knots has condition number {cond:.3g} "
        f"(> {COND_WARN:.0e}), so the coefficients and the passage through the points are "
        "unreliable — hint: use method 'spline' ([Rocco, p. 66])",
        IllConditioned,
        stacklevel=stacklevel + 1,
    )
    return True


def vandermonde_polynomial(knots: Knots) -> tuple[PiecewisePolynomial, float]:
    """The interpolating polynomial of degree n − 1, as a single piece, and its condition number.

    Parameters
    ----------
    knots : Knots
        ``n`` knots; times from 0 (s), points (rad).

    Returns
    -------
    (PiecewisePolynomial, float)
        One piece of ``n`` ascending coefficients per joint, and the 2-norm condition
        number of the normalised Vandermonde matrix (pass it to
        :func:`warn_if_ill_conditioned`).

    Raises
    ------
    InvalidInput
        The system is numerically singular, or the coefficients overflow.

    Examples
    --------
    Equally spaced knots on [0, 1] reproduce the table of [Rocco, p. 66]:

    >>> from motionstack.joint.knots import Knots
    >>> _, cond = vandermonde_polynomial(Knots(np.linspace(0, 1, 5), np.zeros((5, 1))))
    >>> round(cond, 1)
    686.4
    """
    t, q = knots.t, knots.q
    n = t.shape[0]
    span = float(t[-1])
    u = t / span
    vander = np.vander(u, n, increasing=True)
    cond = float(np.linalg.cond(vander))
    if not np.isfinite(cond):
        raise InvalidInput(
            f"polynomial: the Vandermonde system of {n} knots is numerically singular — hint: "
            "use method 'spline' for many knots"
        )
    b = np.linalg.solve(vander, q)  # (n, dof), coefficients in u
    with np.errstate(over="ignore", invalid="ignore"):
        a = b / span ** np.arange(n)[:, None]
    if not np.all(np.isfinite(a)):
        raise InvalidInput(
            f"polynomial: a degree-{n - 1} polynomial over {span:.6g} s overflows float64 — "
            "hint: use method 'spline'"
        )
    coeffs = a.T[:, None, :]
    return PiecewisePolynomial(np.array([0.0, span]), coeffs), cond
