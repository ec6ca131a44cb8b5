"""Spatial maths on plain arrays: rotations, poses, Euler angles, axis–angle, quaternions.

Rotations are ``(..., 3, 3)`` and poses ``(..., 4, 4)`` float arrays; every function is
vectorised over the leading dimensions. Units: metres and radians. PDL2 ``POSITION`` values
``(x, y, z, A, B, C)`` use ZYZ Euler angles ``R = Rz(A)·Ry(B)·Rz(C)``; convert from mm and
degrees only at the boundary (:func:`position_from_mm_deg`).

Examples
--------
>>> import numpy as np
>>> from motionstack import spatial
>>> T = spatial.position_to_pose([0.4, 0.1, 0.5, 0.3, 1.2, -0.7])
>>> np.allclose(spatial.pose_to_position(T), [0.4, 0.1, 0.5, 0.3, 1.2, -0.7])
True
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

_EXPORTS = {
    "BRANCH_CUT_TOL": "angles",
    "Configuration": "configuration",
    "GIMBAL_TOL": "euler",
    "POSITION_FIELDS": "position",
    "angle_difference": "angles",
    "as_pose": "pose",
    "as_rotation": "rotation",
    "axis_angle_to_matrix": "axis_angle",
    "euler_to_matrix": "euler",
    "euler_zyz_to_matrix": "euler",
    "make_pose": "pose",
    "matrix_to_axis_angle": "axis_angle",
    "matrix_to_euler": "euler",
    "matrix_to_euler_zyz": "euler",
    "matrix_to_quaternion": "axis_angle",
    "matrix_to_rotvec": "axis_angle",
    "orthonormalize": "rotation",
    "pose_distance": "pose",
    "pose_error": "pose",
    "pose_inverse": "pose",
    "pose_to_position": "position",
    "position_from_mm_deg": "position",
    "position_to_mm_deg": "position",
    "position_to_pose": "position",
    "quaternion_to_matrix": "axis_angle",
    "relative_axis_angle": "axis_angle",
    "rotation_angle": "rotation",
    "rotations_between": "rotation",
    "rotvec_to_matrix": "axis_angle",
    "rotx": "rotation",
    "roty": "rotation",
    "rotz": "rotation",
    "skew": "rotation",
    "transform_points": "pose",
    "translation": "pose",
    "wrap_angle": "angles",
    "zyz_angles": "euler",
}

__all__ = [
    "BRANCH_CUT_TOL",
    "Configuration",
    "GIMBAL_TOL",
    "POSITION_FIELDS",
    "angle_difference",
    "as_pose",
    "as_rotation",
    "axis_angle_to_matrix",
    "euler_to_matrix",
    "euler_zyz_to_matrix",
    "make_pose",
    "matrix_to_axis_angle",
    "matrix_to_euler",
    "matrix_to_euler_zyz",
    "matrix_to_quaternion",
    "matrix_to_rotvec",
    "orthonormalize",
    "pose_distance",
    "pose_error",
    "pose_inverse",
    "pose_to_position",
    "position_from_mm_deg",
    "position_to_mm_deg",
    "position_to_pose",
    "quaternion_to_matrix",
    "relative_axis_angle",
    "rotation_angle",
    "rotations_between",
    "rotvec_to_matrix",
    "rotx",
    "roty",
    "rotz",
    "skew",
    "transform_points",
    "translation",
    "wrap_angle",
    "zyz_angles",
]

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

if TYPE_CHECKING:  # the names as static analysers and the API docs see them
    from .angles import BRANCH_CUT_TOL, angle_difference, wrap_angle
    from .axis_angle import (
        axis_angle_to_matrix,
        matrix_to_axis_angle,
        matrix_to_quaternion,
        matrix_to_rotvec,
        quaternion_to_matrix,
        relative_axis_angle,
        rotvec_to_matrix,
    )
    from .configuration import Configuration
    from .euler import (
        GIMBAL_TOL,
        euler_to_matrix,
        euler_zyz_to_matrix,
        matrix_to_euler,
        matrix_to_euler_zyz,
        zyz_angles,
    )
    from .pose import (
        as_pose,
        make_pose,
        pose_distance,
        pose_error,
        pose_inverse,
        transform_points,
        translation,
    )
    from .position import (
        POSITION_FIELDS,
        pose_to_position,
        position_from_mm_deg,
        position_to_mm_deg,
        position_to_pose,
    )
    from .rotation import (
        as_rotation,
        orthonormalize,
        rotation_angle,
        rotations_between,
        rotx,
        roty,
        rotz,
        skew,
    )
