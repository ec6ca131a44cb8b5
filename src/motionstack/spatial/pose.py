"""Poses as homogeneous 4×4 transforms (arrays of shape ``(..., 4, 4)``).

A pose ``T_a_b`` maps coordinates in frame *b* to frame *a*: ``p_a = T_a_b @ [p_b, 1]``.
Compose by matrix product (``T_world_tool = T_world_base @ T_base_tool``). Every function
broadcasts over leading dimensions. Translations are in metres.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import FloatArray
from ._checks import ORTHONORMAL_ATOL, check_rotation_block, check_trailing, first_index
from .axis_angle import matrix_to_rotvec
from .rotation import as_rotation, rotation_angle

__all__ = [
    "as_pose",
    "make_pose",
    "pose_distance",
    "pose_error",
    "pose_inverse",
    "transform_points",
    "translation",
]

_BOTTOM_ATOL = 1e-9
_BOTTOM = np.array([0.0, 0.0, 0.0, 1.0])


def as_pose(name: str, T: ArrayLike, *, atol: float = ORTHONORMAL_ATOL) -> FloatArray:
    """Validate homogeneous transforms.

    Parameters
    ----------
    name : str
        Argument name used in error messages.
    T : array_like, shape (..., 4, 4)
        Candidate poses: a rotation block, a translation column, bottom row ``[0, 0, 0, 1]``.
    atol : float
        Largest allowed entry of ``|RᵀR − I|``.

    Raises
    ------
    InvalidInput
        Wrong shape, non-finite entries, a bad bottom row, or a non-rotation block.
    """
    arr = check_trailing(name, T, (4, 4), "homogeneous transforms")
    bottom = np.abs(arr[..., 3, :] - _BOTTOM).max(axis=-1)
    bad = bottom > _BOTTOM_ATOL
    if np.any(bad):
        where = first_index(bad)
        row = arr[tuple(np.argwhere(bad)[0])] if bad.ndim else arr
        raise InvalidInput(
            f"`{name}{where}` bottom row must be [0, 0, 0, 1], got {row[3].tolist()!r}"
        )
    check_rotation_block(name, arr[..., :3, :3], atol)
    return arr


def make_pose(R: ArrayLike | None = None, p: ArrayLike | None = None) -> FloatArray:
    """Build poses from rotations and translations (broadcast together).

    Parameters
    ----------
    R : array_like, shape (..., 3, 3), optional
        Rotation matrices (identity if omitted).
    p : array_like, shape (..., 3), optional
        Translations, m (zero if omitted).

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Examples
    --------
    >>> make_pose(p=[1.0, 2.0, 3.0])[:3, 3]
    array([1., 2., 3.])
    """
    Rm = np.eye(3) if R is None else as_rotation("R", R)
    pv = np.zeros(3) if p is None else check_trailing("p", p, (3,), "translation vectors")
    lead = np.broadcast_shapes(Rm.shape[:-2], pv.shape[:-1])
    T = np.zeros(lead + (4, 4))
    T[..., :3, :3] = Rm
    T[..., :3, 3] = pv
    T[..., 3, 3] = 1.0
    return T


def translation(p: ArrayLike) -> FloatArray:
    """Pure translations by ``p`` (m); shape (..., 3) → (..., 4, 4)."""
    return make_pose(p=p)


def pose_inverse(T: ArrayLike) -> FloatArray:
    """Inverse transforms ``[Rᵀ, −Rᵀp]`` (no general matrix inverse); shape (..., 4, 4)."""
    arr = check_trailing("T", T, (4, 4), "homogeneous transforms")
    Rt = np.swapaxes(arr[..., :3, :3], -1, -2)
    out = np.zeros_like(arr)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", Rt, arr[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


def transform_points(T: ArrayLike, points: ArrayLike) -> FloatArray:
    """Apply poses to points: ``R @ p + t``; shapes broadcast, (..., 4, 4) & (..., 3) → (..., 3)."""
    arr = check_trailing("T", T, (4, 4), "homogeneous transforms")
    pts = check_trailing("points", points, (3,), "points")
    return np.einsum("...ij,...j->...i", arr[..., :3, :3], pts) + arr[..., :3, 3]


def pose_error(T: ArrayLike, T_target: ArrayLike) -> FloatArray:
    """The 6-vector taking ``T`` to ``T_target``, expressed in the common (world) frame.

    Returns
    -------
    ndarray, shape (..., 6)
        ``[p_target − p, rotvec(R_target Rᵀ)]``: position error (m) then orientation
        error as a rotation vector (rad). This is the error ``e`` of the closed-loop
        inverse kinematics ``q̇ = J#(ṙ_d + K e)`` ([Rocco, p. 96]) with a world-frame
        Jacobian whose rows are ``[v; ω]``.
    """
    a = check_trailing("T", T, (4, 4), "homogeneous transforms")
    b = check_trailing("T_target", T_target, (4, 4), "homogeneous transforms")
    dp = b[..., :3, 3] - a[..., :3, 3]
    dR = b[..., :3, :3] @ np.swapaxes(a[..., :3, :3], -1, -2)
    dR = np.broadcast_to(dR, np.broadcast_shapes(a.shape, b.shape)[:-2] + (3, 3))
    return np.concatenate([np.broadcast_to(dp, dR.shape[:-1]), matrix_to_rotvec(dR)], axis=-1)


def pose_distance(T_a: ArrayLike, T_b: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Translation distance (m) and rotation angle (rad, in [0, π]) between poses."""
    a = check_trailing("T_a", T_a, (4, 4), "homogeneous transforms")
    b = check_trailing("T_b", T_b, (4, 4), "homogeneous transforms")
    d = np.linalg.norm(b[..., :3, 3] - a[..., :3, 3], axis=-1)
    return d, rotation_angle(a[..., :3, :3], b[..., :3, :3])
