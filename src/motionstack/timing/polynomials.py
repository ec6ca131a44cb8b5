"""Point-to-point polynomials with boundary velocities (and accelerations), [Niku, §5.5.1–5.5.2].

General cubic (``qi, qf, q̇i, q̇f``) and general quintic (adds ``q̈i, q̈f``) over a given
duration ``T``, per joint, as single-piece :class:`PiecewisePolynomial` trajectories.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..validation import FloatArray

__all__ = ["cubic_coefficients", "quintic_coefficients"]


def cubic_coefficients(qi: ArrayLike, qf: ArrayLike, vi: ArrayLike, vf: ArrayLike, T: ArrayLike) -> FloatArray:
    """Ascending coefficients (..., 4) of the cubic with given end positions and velocities.

    a0 = qi, a1 = q̇i, a2 = (−3(qi−qf) − (2q̇i+q̇f)T)/T², a3 = (2(qi−qf) + (q̇i+q̇f)T)/T³.
    """
    qi, qf, vi, vf, T = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in (qi, qf, vi, vf, T)))
    a2 = (-3.0 * (qi - qf) - (2.0 * vi + vf) * T) / T**2
    a3 = (2.0 * (qi - qf) + (vi + vf) * T) / T**3
    return np.stack([qi, vi, a2, a3], axis=-1)


def quintic_coefficients(qi: ArrayLike, qf: ArrayLike, vi: ArrayLike, vf: ArrayLike, ai: ArrayLike, af: ArrayLike,
                         T: ArrayLike) -> FloatArray:
    """Ascending coefficients (..., 6) of the quintic with end positions, velocities, accelerations."""
    qi, qf, vi, vf, ai, af, T = np.broadcast_arrays(
        *(np.asarray(x, dtype=np.float64) for x in (qi, qf, vi, vf, ai, af, T))
    )
    a3 = (20.0 * (qf - qi) - (8.0 * vf + 12.0 * vi) * T - (3.0 * ai - af) * T**2) / (2.0 * T**3)
    a4 = (30.0 * (qi - qf) + (14.0 * vf + 16.0 * vi) * T + (3.0 * ai - 2.0 * af) * T**2) / (2.0 * T**4)
    a5 = (12.0 * (qf - qi) - 6.0 * (vf + vi) * T - (ai - af) * T**2) / (2.0 * T**5)
    return np.stack([qi, vi, 0.5 * ai, a3, a4, a5], axis=-1)
