"""Rotation matrices: elementary rotations, validation, orthonormalisation, distances.

Rotations are plain float arrays of shape ``(..., 3, 3)``; every function broadcasts over
the leading dimensions, so a batch of N rotations is one ``(N, 3, 3)`` array and no
function loops in Python over it. Angles are in radians.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..validation import FloatArray, as_float_array
from ._checks import ORTHONORMAL_ATOL, check_rotation_block, check_trailing

__all__ = [
    "as_rotation",
    "orthonormalize",
    "rotation_angle",
    "rotations_between",
    "rotx",
    "roty",
    "rotz",
    "skew",
]


def as_rotation(name: str, R: ArrayLike, *, atol: float = ORTHONORMAL_ATOL) -> FloatArray:
    """Validate rotation matrices.

    Parameters
    ----------
    name : str
        Argument name used in error messages.
    R : array_like, shape (..., 3, 3)
        Candidate rotation matrices.
    atol : float
        Largest allowed entry of ``|RᵀR − I|`` (dimensionless).

    Returns
    -------
    ndarray, shape (..., 3, 3)
        ``R`` as a float64 array.

    Raises
    ------
    InvalidInput
        Wrong shape, non-finite entries, not orthonormal, or a reflection (det −1).
    """
    arr = check_trailing(name, R, (3, 3), "rotation matrices")
    check_rotation_block(name, arr, atol)
    return arr


def _elementary(angle: ArrayLike, axis: int) -> FloatArray:
    a = as_float_array("angle", angle)
    c, s = np.cos(a), np.sin(a)
    R = np.zeros(a.shape + (3, 3))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    R[..., axis, axis] = 1.0
    R[..., i, i] = c
    R[..., j, j] = c
    R[..., i, j] = -s
    R[..., j, i] = s
    return R


def rotx(angle: ArrayLike) -> FloatArray:
    """Rotation about x by ``angle`` (rad); shape ``angle.shape + (3, 3)``.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(rotx(np.pi / 2) @ [0.0, 1.0, 0.0], 12)
    array([0., 0., 1.])
    """
    return _elementary(angle, 0)


def roty(angle: ArrayLike) -> FloatArray:
    """Rotation about y by ``angle`` (rad); shape ``angle.shape + (3, 3)``."""
    return _elementary(angle, 1)


def rotz(angle: ArrayLike) -> FloatArray:
    """Rotation about z by ``angle`` (rad); shape ``angle.shape + (3, 3)``."""
    return _elementary(angle, 2)


def skew(v: ArrayLike) -> FloatArray:
    """The cross-product matrix ``[v]×`` with ``[v]× @ w == v × w``; shape (..., 3, 3)."""
    v = check_trailing("v", v, (3,), "vectors")
    S = np.zeros(v.shape[:-1] + (3, 3))
    S[..., 0, 1], S[..., 0, 2] = -v[..., 2], v[..., 1]
    S[..., 1, 0], S[..., 1, 2] = v[..., 2], -v[..., 0]
    S[..., 2, 0], S[..., 2, 1] = -v[..., 1], v[..., 0]
    return S


def orthonormalize(R: ArrayLike) -> FloatArray:
    """The rotation nearest (Frobenius norm) to each ``(3, 3)`` block of ``R``.

    Uses the polar decomposition via SVD, ``U diag(1, 1, det(UVᵀ)) Vᵀ``, so the result is a
    proper rotation even when ``R`` is a noisy or slightly reflected matrix.
    """
    arr = check_trailing("R", R, (3, 3), "3×3 matrices")
    U, _, Vt = np.linalg.svd(arr)
    d = np.sign(np.linalg.det(U @ Vt))
    d = np.where(d == 0.0, 1.0, d)
    D = np.ones(arr.shape[:-2] + (3,))
    D[..., 2] = d
    return (U * D[..., None, :]) @ Vt


def rotation_angle(R_a: ArrayLike, R_b: ArrayLike | None = None) -> FloatArray:
    """Geodesic angle (rad, in [0, π]) of ``R_a`` — or between ``R_a`` and ``R_b``.

    Computed as ``atan2(‖vee(R − Rᵀ)‖/2, (tr R − 1)/2)`` of ``R = R_aᵀ R_b``, which stays
    accurate near 0 and π (unlike ``acos`` of the trace alone).
    """
    Ra = check_trailing("R_a", R_a, (3, 3), "rotation matrices")
    if R_b is None:
        R = Ra
    else:
        Rb = check_trailing("R_b", R_b, (3, 3), "rotation matrices")
        R = np.swapaxes(Ra, -1, -2) @ Rb
    cos = (R[..., 0, 0] + R[..., 1, 1] + R[..., 2, 2] - 1.0) / 2.0
    w = np.stack(
        [R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]],
        axis=-1,
    )
    sin = np.linalg.norm(w, axis=-1) / 2.0
    return np.arctan2(sin, cos)


def rotations_between(u: FloatArray, v: FloatArray) -> FloatArray:
    """Smallest rotations taking unit vectors ``u`` onto unit vectors ``v``, shape (N, 3, 3).

    ``u`` and ``v`` have shape (N, 3) and unit rows (not checked: a kernel for callers that
    normalised them). Rodrigues' formula about ``u × v``; opposite vectors get half a turn
    about a perpendicular axis.

    Examples
    --------
    >>> import numpy as np
    >>> R = rotations_between(np.array([[0.0, 0.0, 1.0]]), np.array([[1.0, 0.0, 0.0]]))
    >>> (R[0] @ [0.0, 0.0, 1.0]).round(12).tolist()
    [1.0, 0.0, 0.0]
    """
    w = np.cross(u, v)
    c = np.einsum("ij,ij->i", u, v)
    K = np.zeros((u.shape[0], 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -w[:, 2], w[:, 1], -w[:, 0]
    K[:, 1, 0], K[:, 2, 0], K[:, 2, 1] = w[:, 2], -w[:, 1], w[:, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.where(c > -1 + 1e-12, 1.0 / (1.0 + c), 0.0)
    R = np.eye(3)[None] + K + (K @ K) * f[:, None, None]
    flip = c <= -1 + 1e-12           # opposite vectors: half a turn about any perpendicular
    if np.any(flip):
        ref = np.where(np.abs(u[flip, :1]) < 0.9, np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0]))
        ax = np.cross(u[flip], ref)
        ax /= np.linalg.norm(ax, axis=1, keepdims=True)
        R[flip] = 2 * ax[:, :, None] * ax[:, None, :] - np.eye(3)[None]
    return R
