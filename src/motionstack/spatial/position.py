"""PDL2-style ``POSITION`` values ``(x, y, z, A, B, C)`` and their unit conversions.

Inside motionstack a position is ``(x, y, z)`` in metres and ZYZ Euler angles ``(A, B, C)``
in radians, ``R = Rz(A)·Ry(B)·Rz(C)`` ([ZhaChen, §7, eq. 33], PDL2). Programs, position files and
CLI flags use millimetres and degrees: convert exactly once, at that boundary, with
:func:`position_from_mm_deg` / :func:`position_to_mm_deg`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..validation import FloatArray
from ._checks import ORTHONORMAL_ATOL, check_trailing
from .euler import euler_zyz_to_matrix, matrix_to_euler_zyz
from .pose import as_pose

__all__ = [
    "POSITION_FIELDS",
    "pose_to_position",
    "position_from_mm_deg",
    "position_to_mm_deg",
    "position_to_pose",
]

#: Names of the six components of a position, in order.
POSITION_FIELDS = ("x", "y", "z", "A", "B", "C")

_SCALE_MM_DEG = np.array([1e3, 1e3, 1e3, *([180.0 / np.pi] * 3)])


def position_to_pose(position: ArrayLike) -> FloatArray:
    """Poses from positions ``(x, y, z, A, B, C)`` in m and rad.

    Parameters
    ----------
    position : array_like, shape (..., 6)

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Examples
    --------
    >>> import numpy as np
    >>> T = position_to_pose([0.5, 0.0, 0.3, 0.0, np.pi, 0.0])   # tool pointing down
    >>> T[:3, 2].round(12).tolist()
    [0.0, 0.0, -1.0]
    """
    x = check_trailing("position", position, (6,), "positions (x, y, z, A, B, C)")
    T = np.zeros(x.shape[:-1] + (4, 4))
    T[..., :3, :3] = euler_zyz_to_matrix(x[..., 3:])
    T[..., :3, 3] = x[..., :3]
    T[..., 3, 3] = 1.0
    return T


def pose_to_position(T: ArrayLike, *, atol: float = ORTHONORMAL_ATOL) -> FloatArray:
    """Positions ``(x, y, z, A, B, C)`` (m, rad; B in [0, π]) of poses; (..., 4, 4) → (..., 6).

    At the ZYZ gimbal lock (tool axis parallel to the base z axis) C is 0; see
    :func:`~motionstack.spatial.matrix_to_euler_zyz`.
    """
    arr = as_pose("T", T, atol=atol)
    return np.concatenate([arr[..., :3, 3], matrix_to_euler_zyz(arr[..., :3, :3], atol=atol)], axis=-1)


def position_from_mm_deg(position: ArrayLike) -> FloatArray:
    """Convert ``(x, y, z, A, B, C)`` from mm and degrees to m and rad."""
    x = check_trailing("position", position, (6,), "positions (x, y, z, A, B, C)")
    return x / _SCALE_MM_DEG


def position_to_mm_deg(position: ArrayLike) -> FloatArray:
    """Convert ``(x, y, z, A, B, C)`` from m and rad to mm and degrees."""
    x = check_trailing("position", position, (6,), "positions (x, y, z, A, B, C)")
    return x * _SCALE_MM_DEG
