"""Robotic polishing paths ([ZhaChen, §7.2]): robot coordinates (X, Y, Z, A, B, C) of path points.

Four frames: A the world (global) frame, B the robot end-effector, C the tool (the
polishing wheel, fixed in the world: ``T_world_tool``) and D a part frame built at each
polishing point on the part, known in the end-effector frame (``T_ee_part``, the robot
holds the part). The part is in polishing position when D coincides with C, so

    T_world_ee · T_ee_part = T_world_tool   ⇒   T_world_ee = T_world_tool · (T_ee_part)⁻¹

(transform inversion), and (X, Y, Z, A, B, C) are its translation and ZYZ Euler angles
``R = Rz(A)·Ry(B)·Rz(C)`` ([ZhaChen, eq. 33]). Between path points the robot moves on a cubic
spline through the poses (positions by a clamped cubic spline, rotations by a rotation
spline), timed by chord length at a constant feed; :func:`polishing_trajectory` returns
it as a :class:`~motionstack.cartesian.PoseTrajectory` for execution.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import CubicSpline
from scipy.spatial.transform import Rotation, RotationSpline

from ..cartesian import POSE_DOF, PoseSamples
from ..errors import InvalidInput
from ..spatial import as_pose, pose_inverse, pose_to_position, position_to_pose
from ..validation import FloatArray, as_float_array, as_positive_scalar, as_times

__all__ = ["PolishingTrajectory", "part_frames", "polishing_points", "polishing_trajectory"]


def part_frames(points: ArrayLike, normals: ArrayLike, tangents: ArrayLike) -> FloatArray:
    """Part frames D at contact points ([ZhaChen, §7.2], step 2): z along the surface normal, x along the feed.

    Parameters
    ----------
    points, normals, tangents : array_like, shape (N, 3)
        Contact points (m), outward normals and feed directions, in the end-effector frame.
        Tangents are made orthogonal to the normals.

    Returns
    -------
    ndarray, shape (N, 4, 4)
        ``T_ee_part`` per point.
    """
    p = as_float_array("points", points, ndim=2)
    n = as_float_array("normals", normals, ndim=2)
    t = as_float_array("tangents", tangents, ndim=2)
    if not (p.shape == n.shape == t.shape) or p.shape[1] != 3:
        raise InvalidInput(f"`points`, `normals`, `tangents` must share shape (N, 3), got {p.shape}, {n.shape}, {t.shape}")
    nn = np.linalg.norm(n, axis=1)
    if np.any(nn < 1e-12):
        raise InvalidInput(f"`normals[{int(np.argmin(nn))}]` is zero")
    z = n / nn[:, None]
    x = t - np.einsum("ij,ij->i", t, z)[:, None] * z
    xn = np.linalg.norm(x, axis=1)
    if np.any(xn < 1e-9):
        raise InvalidInput(f"`tangents[{int(np.argmin(xn))}]` is parallel to its normal")
    x /= xn[:, None]
    T = np.tile(np.eye(4), (p.shape[0], 1, 1))
    T[:, :3, 0], T[:, :3, 1], T[:, :3, 2], T[:, :3, 3] = x, np.cross(z, x), z, p
    return T


def polishing_points(T_world_tool: ArrayLike, T_ee_part: ArrayLike) -> FloatArray:
    """Robot coordinates (X, Y, Z, A, B, C) of each path point, shape (N, 6) (m, rad, ZYZ).

    Parameters
    ----------
    T_world_tool : array_like, shape (4, 4)
        The tool (wheel contact) frame C in the world.
    T_ee_part : array_like, shape (N, 4, 4) or (4, 4)
        Part frames D in the end-effector frame B.

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.spatial import position_to_pose
    >>> tool = position_to_pose([0.6, 0.0, 0.4, 0.0, np.pi, 0.0])
    >>> xyzabc = polishing_points(tool, np.eye(4)[None])      # part frame at the flange
    >>> np.allclose(position_to_pose(xyzabc[0]), tool)
    True
    """
    C = as_pose("T_world_tool", T_world_tool)
    if C.ndim != 2:
        raise InvalidInput(f"`T_world_tool` must be one pose (4, 4), got shape {C.shape}")
    D = as_pose("T_ee_part", T_ee_part)
    if D.ndim == 2:
        D = D[None]
    T_world_ee = C[None] @ pose_inverse(D)
    return pose_to_position(T_world_ee)


class PolishingTrajectory:
    """Cubic-spline motion through path poses at a constant feed — a PoseTrajectory.

    Positions: a cubic spline with zero end velocities ('clamped'); rotations: a
    :class:`scipy.spatial.transform.RotationSpline`; knot times by chord length (position
    distance + ``radius`` × rotation angle) divided by ``feed``.
    """

    def __init__(self, xyzabc: ArrayLike, feed: float, *, radius: float = 0.1) -> None:
        X = as_float_array("points", xyzabc, ndim=2)
        if X.shape[1] != 6 or X.shape[0] < 2:
            raise InvalidInput(f"`points` must be (N ≥ 2, 6) rows X, Y, Z, A, B, C, got {X.shape}")
        v = as_positive_scalar("feed", feed)
        rad = as_positive_scalar("radius", radius)
        T = position_to_pose(X)
        rots = Rotation.from_matrix(T[:, :3, :3])
        dp = np.linalg.norm(np.diff(T[:, :3, 3], axis=0), axis=1)
        dr = (rots[1:] * rots[:-1].inv()).magnitude()
        chord = dp + rad * dr
        if np.any(chord <= 1e-12):
            raise InvalidInput(f"path points {int(np.argmin(chord)) + 1} and {int(np.argmin(chord)) + 2} coincide")
        self.knot_times = np.concatenate([[0.0], np.cumsum(chord / v)])
        self.points = X
        self._pos = CubicSpline(self.knot_times, T[:, :3, 3], bc_type="clamped")
        self._rot = RotationSpline(self.knot_times, rots)

    #: A pose has 6 coordinates (3 of position, 3 of rotation): the `dof` of the trajectory protocol.
    dof = POSE_DOF

    @property
    def duration(self) -> float:
        """Total time, s."""
        return float(self.knot_times[-1])

    def sample(self, t: ArrayLike) -> PoseSamples:
        """Poses at times ``t`` (s), clamped to [0, duration]."""
        times, _ = as_times("t", t)
        tc = np.clip(times, 0.0, self.duration)
        p = self._pos(tc)
        v, a, j = self._pos(tc, 1), self._pos(tc, 2), self._pos(tc, 3)
        R = self._rot(tc).as_matrix()
        w, al = self._rot(tc, 1), self._rot(tc, 2)
        speed = np.linalg.norm(v, axis=1)
        s = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(tc))]) if tc.size > 1 else np.zeros(1)
        return PoseSamples(times, p, R, v, a, j, w, al, s, speed)

    def __repr__(self) -> str:
        return f"PolishingTrajectory({self.points.shape[0]} points, duration={self.duration:.6g} s)"


def polishing_trajectory(T_world_tool: ArrayLike, T_ee_part: ArrayLike, *, feed: float = 0.05,
                         radius: float = 0.1) -> PolishingTrajectory:
    """Path points by :func:`polishing_points`, joined by cubic-spline motion at ``feed`` m/s."""
    return PolishingTrajectory(polishing_points(T_world_tool, T_ee_part), feed, radius=radius)
