"""Axis–angle, rotation vectors and unit quaternions (a thin layer over scipy's Rotation).

Conventions: an axis is a unit 3-vector, an angle is in radians; a rotation vector is
``angle · axis``; quaternions are **scalar-first** ``(w, x, y, z)`` with ``w ≥ 0``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike
from scipy.spatial.transform import Rotation

from ..errors import InvalidInput
from ..validation import FloatArray, as_float_array
from ._checks import ORTHONORMAL_ATOL, check_trailing, first_index
from .rotation import as_rotation, skew

__all__ = [
    "axis_angle_to_matrix",
    "matrix_to_axis_angle",
    "matrix_to_quaternion",
    "matrix_to_rotvec",
    "quaternion_to_matrix",
    "relative_axis_angle",
    "rotvec_to_matrix",
]

_MIN_AXIS_NORM = 1e-12


def _flat(R: FloatArray) -> Rotation:
    return Rotation.from_matrix(R.reshape(-1, 3, 3))


def axis_angle_to_matrix(axis: ArrayLike, angle: ArrayLike) -> FloatArray:
    """Rotation matrices from axis–angle (Rodrigues' formula).

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        Rotation axes; normalised here, must not be zero.
    angle : array_like, shape (...)
        Angles, rad; broadcast against ``axis.shape[:-1]``.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        ``R = I + sin ϑ [r]× + (1 − cos ϑ) [r]×²`` ([Rocco, pp. 92–93]).
    """
    r = check_trailing("axis", axis, (3,), "axis vectors")
    th = as_float_array("angle", angle)
    n = np.linalg.norm(r, axis=-1)
    bad = n < _MIN_AXIS_NORM
    if np.any(bad):
        raise InvalidInput(
            f"`axis{first_index(bad)}` must be a non-zero vector, got norm {float(np.min(n)):.3g}"
        )
    r = r / n[..., None]
    K = skew(r)
    th = np.asarray(th)[..., None, None]
    return np.eye(3) + np.sin(th) * K + (1.0 - np.cos(th)) * (K @ K)


def matrix_to_axis_angle(R: ArrayLike, *, atol: float = ORTHONORMAL_ATOL) -> tuple[FloatArray, FloatArray]:
    """Axis and angle of rotation matrices.

    Returns
    -------
    axis : ndarray, shape (..., 3)
        Unit axes; ``(0, 0, 1)`` where the angle is 0 (any axis would do).
    angle : ndarray, shape (...)
        Angles in [0, π], rad.

    Notes
    -----
    Computed through scipy's quaternion conversion, which — unlike the textbook
    ``r = vee(R − Rᵀ) / (2 sin ϑ)`` of [Rocco, p. 92] — stays accurate near ϑ = π.
    """
    v = matrix_to_rotvec(R, atol=atol)
    angle = np.linalg.norm(v, axis=-1)
    safe = np.where(angle > 0.0, angle, 1.0)
    axis = np.where((angle > 0.0)[..., None], v / safe[..., None], np.array([0.0, 0.0, 1.0]))
    return axis, angle


def rotvec_to_matrix(rotvec: ArrayLike) -> FloatArray:
    """Rotation matrices from rotation vectors ``ϑ·r`` (rad); shape (..., 3) → (..., 3, 3)."""
    v = check_trailing("rotvec", rotvec, (3,), "rotation vectors")
    return Rotation.from_rotvec(v.reshape(-1, 3)).as_matrix().reshape(v.shape[:-1] + (3, 3))


def matrix_to_rotvec(R: ArrayLike, *, atol: float = ORTHONORMAL_ATOL) -> FloatArray:
    """Rotation vectors ``ϑ·r`` (rad, ϑ in [0, π]) of rotation matrices; (..., 3, 3) → (..., 3)."""
    R = as_rotation("R", R, atol=atol)
    return _flat(R).as_rotvec().reshape(R.shape[:-2] + (3,))


def relative_axis_angle(R_i: ArrayLike, R_f: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Axis (in the frame of ``R_i``) and angle of ``R_iᵀ R_f``: the axis–angle step of §5.

    Orientation interpolation then uses ``R(t) = R_i · R(ϑ(t), r)``, ϑ from 0 to the
    returned angle ([Rocco, pp. 92–93]).
    """
    Ri = as_rotation("R_i", R_i)
    Rf = as_rotation("R_f", R_f)
    return matrix_to_axis_angle(np.swapaxes(Ri, -1, -2) @ Rf)


def quaternion_to_matrix(quat: ArrayLike) -> FloatArray:
    """Rotation matrices from quaternions ``(w, x, y, z)`` (normalised here).

    Raises
    ------
    InvalidInput
        A quaternion has (near) zero norm.
    """
    qt = check_trailing("quat", quat, (4,), "quaternions (w, x, y, z)")
    n = np.linalg.norm(qt, axis=-1)
    bad = n < _MIN_AXIS_NORM
    if np.any(bad):
        raise InvalidInput(f"`quat{first_index(bad)}` must have non-zero norm, got {float(np.min(n)):.3g}")
    flat = qt.reshape(-1, 4)
    R = Rotation.from_quat(flat, scalar_first=True).as_matrix()
    return R.reshape(qt.shape[:-1] + (3, 3))


def matrix_to_quaternion(R: ArrayLike, *, atol: float = ORTHONORMAL_ATOL) -> FloatArray:
    """Unit quaternions ``(w, x, y, z)`` with ``w ≥ 0`` of rotation matrices; (..., 3, 3) → (..., 4)."""
    R = as_rotation("R", R, atol=atol)
    q = _flat(R).as_quat(canonical=True, scalar_first=True)
    return q.reshape(R.shape[:-2] + (4,))
