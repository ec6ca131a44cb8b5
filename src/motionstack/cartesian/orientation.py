"""Orientation interpolation between rotations ([Rocco, pp. 91–94]).

Interpolating the columns of rotation matrices breaks orthonormality, so every method
here interpolates a parameterisation instead. Each interpolator maps a path parameter
``u ∈ [0, 1]`` (with its time derivatives) to rotations, angular velocity and angular
acceleration, all in the world frame:

* :class:`AxisAngleInterpolation` — ``R(u) = R_i·Rot(r, u·ϑf)`` with ``R_iᵀR_f = Rot(r, ϑf)``;
  a geodesic: constant axis, angle proportional to ``u``;
* :class:`SlerpInterpolation` — unit-quaternion SLERP (scipy's ``Slerp``); the same
  geodesic as axis–angle, free of the representation singularity of Euler angles;
* :class:`EulerInterpolation` — each Euler angle linear in ``u`` (any sequence); works,
  but the motion is hard to predict: the rotation axis wanders and the angular speed
  is not constant even when ``u̇`` is;
* :class:`OrientationSpline` — a smooth (C², continuous angular acceleration) spline
  through several orientations (scipy's ``RotationSpline``).

``rate_bound`` is the largest angular speed per unit ``u̇`` (rad): the rotation "length"
the Cartesian timing synchronises with the path length.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike
from scipy.spatial.transform import Rotation, RotationSpline, Slerp

from ..errors import InvalidInput
from ..spatial import as_rotation, matrix_to_euler
from ..validation import FloatArray, as_float_array, check_choice
from .orientation_methods import ORIENTATION_METHODS

__all__ = [
    "OrientationInterpolator",
    "AxisAngleInterpolation",
    "SlerpInterpolation",
    "EulerInterpolation",
    "OrientationSpline",
    "ConstantOrientation",
    "orientation_interpolator",
]

_METHODS = ORIENTATION_METHODS
_RATE_GRID = 513  # samples of u used to bound the angular rate of non-geodesic methods


class OrientationInterpolator(Protocol):
    """Rotations along ``u ∈ [0, 1]``."""

    @property
    def rate_bound(self) -> float:
        """Largest angular speed per unit u̇, rad."""
        ...

    def evaluate(self, u: FloatArray, ud: FloatArray, udd: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(R, ω, α)``: rotations (N, 3, 3), angular velocity and acceleration (N, 3), world frame."""
        ...


def _as_u(u: ArrayLike) -> FloatArray:
    return np.clip(np.atleast_1d(np.asarray(u, dtype=np.float64)), 0.0, 1.0)


class ConstantOrientation:
    """A fixed orientation (translation only)."""

    rate_bound = 0.0

    def __init__(self, R: ArrayLike) -> None:
        self.R = as_rotation("R", R)

    def evaluate(self, u: ArrayLike, ud: ArrayLike, udd: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(R, ω, α)`` at path parameters ``u`` with rates ``u̇``, ``ü``: (N, 3, 3), (N, 3) rad/s, (N, 3) rad/s²."""
        n = _as_u(u).shape[0]
        return np.broadcast_to(self.R, (n, 3, 3)).copy(), np.zeros((n, 3)), np.zeros((n, 3))


class AxisAngleInterpolation:
    """``R(u) = R_i·Rot(r, u·ϑf)``: rotation about the fixed axis ``r`` of ``R_iᵀR_f``."""

    def __init__(self, R_i: ArrayLike, R_f: ArrayLike) -> None:
        self.R_i = as_rotation("R_i", R_i)
        self.R_f = as_rotation("R_f", R_f)
        rel = Rotation.from_matrix(self.R_i.T @ self.R_f).as_rotvec()
        self.angle = float(np.linalg.norm(rel))  # ϑf ∈ [0, π]
        self.axis = rel / self.angle if self.angle > 0 else np.array([0.0, 0.0, 1.0])  # r, frame of R_i
        self.axis_world = self.R_i @ self.axis

    @property
    def rate_bound(self) -> float:
        """Largest angular speed per unit u̇, rad (the rotation "length" timed with the path)."""
        return self.angle

    def evaluate(self, u: ArrayLike, ud: ArrayLike, udd: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(R, ω, α)`` at path parameters ``u`` with rates ``u̇``, ``ü``: (N, 3, 3), (N, 3) rad/s, (N, 3) rad/s²."""
        u = _as_u(u)
        step = Rotation.from_rotvec(np.outer(u * self.angle, self.axis)).as_matrix()
        R = self.R_i @ step
        w = np.outer(np.asarray(ud) * self.angle, self.axis_world)
        a = np.outer(np.asarray(udd) * self.angle, self.axis_world)
        return R, w, a


class SlerpInterpolation(AxisAngleInterpolation):
    """Unit-quaternion SLERP between two rotations (scipy ``Slerp``); a geodesic."""

    def __init__(self, R_i: ArrayLike, R_f: ArrayLike) -> None:
        super().__init__(R_i, R_f)
        self._slerp = Slerp([0.0, 1.0], Rotation.from_matrix(np.stack([self.R_i, self.R_f])))

    def evaluate(self, u: ArrayLike, ud: ArrayLike, udd: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(R, ω, α)`` at path parameters ``u`` with rates ``u̇``, ``ü``: (N, 3, 3), (N, 3) rad/s, (N, 3) rad/s²."""
        u = _as_u(u)
        R = self._slerp(u).as_matrix()
        w = np.outer(np.asarray(ud) * self.angle, self.axis_world)
        a = np.outer(np.asarray(udd) * self.angle, self.axis_world)
        return R, w, a


class EulerInterpolation:
    """Each Euler angle linear in ``u``: ``φ(u) = φi + u·(φf − φi)`` (sequence ``seq``).

    Predictability is poor: the axis of rotation changes along the way and the angular
    speed varies even at constant ``u̇``; near a gimbal lock small orientation changes can
    need large angle changes. Prefer SLERP unless a controller demands Euler motion.
    ``seq`` follows scipy: upper case intrinsic (PDL2's ``'ZYZ'``), lower case extrinsic.
    """

    def __init__(self, R_i: ArrayLike, R_f: ArrayLike, seq: str = "ZYZ") -> None:
        self.R_i = as_rotation("R_i", R_i)
        self.R_f = as_rotation("R_f", R_f)
        self.seq = seq
        self.phi_i = matrix_to_euler(self.R_i, seq)
        self.phi_f = matrix_to_euler(self.R_f, seq)
        self.delta = self.phi_f - self.phi_i
        u = np.linspace(0.0, 1.0, _RATE_GRID)
        _, w, _ = self.evaluate(u, np.ones_like(u), np.zeros_like(u))
        self._rate = float(np.max(np.linalg.norm(w, axis=1)))

    @property
    def rate_bound(self) -> float:
        """Largest angular speed per unit u̇, rad (the rotation "length" timed with the path)."""
        return self._rate

    def _intrinsic(self) -> tuple[str, FloatArray, FloatArray]:
        """Intrinsic sequence and angle bounds (an extrinsic ``xyz`` is intrinsic ``ZYX`` reversed)."""
        if self.seq.isupper():
            return self.seq, self.phi_i, self.delta
        return self.seq[::-1].upper(), self.phi_i[::-1], self.delta[::-1]

    def evaluate(self, u: ArrayLike, ud: ArrayLike, udd: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(R, ω, α)`` at path parameters ``u`` with rates ``u̇``, ``ü``: (N, 3, 3), (N, 3) rad/s, (N, 3) rad/s²."""
        u = _as_u(u)
        ud = np.asarray(ud, dtype=float) * np.ones_like(u)
        udd = np.asarray(udd, dtype=float) * np.ones_like(u)
        seq, phi0, delta = self._intrinsic()
        phi = phi0 + u[:, None] * delta
        phid = ud[:, None] * delta
        phidd = udd[:, None] * delta
        R = Rotation.from_euler(seq, phi).as_matrix()
        # ω = Σ e_k φ̇_k with e_k the k-th rotation axis expressed in the world frame
        unit = {"X": np.array([1.0, 0.0, 0.0]), "Y": np.array([0.0, 1.0, 0.0]), "Z": np.array([0.0, 0.0, 1.0])}
        axes = []
        partial = np.broadcast_to(np.eye(3), (u.shape[0], 3, 3))
        for k, letter in enumerate(seq):
            axes.append(partial @ unit[letter])
            partial = partial @ Rotation.from_euler(letter, phi[:, k : k + 1]).as_matrix()
        w = np.zeros((u.shape[0], 3))
        a = np.zeros((u.shape[0], 3))
        w_frame = np.zeros((u.shape[0], 3))  # angular velocity of the frame carrying e_k
        for k in range(3):
            e = axes[k]
            a += e * phidd[:, k : k + 1] + np.cross(w_frame, e) * phid[:, k : k + 1]
            w_frame = w_frame + e * phid[:, k : k + 1]
        w = w_frame
        return R, w, a


class OrientationSpline:
    """A C² spline through several orientations at parameters ``u_k`` (scipy ``RotationSpline``).

    Parameters
    ----------
    rotations : array_like, shape (n, 3, 3)
        Orientations to pass through, n ≥ 2.
    knots : array_like, shape (n,), optional
        Increasing parameters in [0, 1] with ``knots[0] = 0`` and ``knots[-1] = 1``;
        default: proportional to the rotation angle between consecutive orientations.
    """

    def __init__(self, rotations: ArrayLike, knots: Sequence[float] | None = None) -> None:
        R = as_rotation("rotations", rotations)
        if R.ndim != 3 or R.shape[0] < 2:
            raise InvalidInput(f"`rotations` must be (n, 3, 3) with n ≥ 2, got shape {R.shape}")
        rot = Rotation.from_matrix(R)
        if knots is None:
            steps = (rot[:-1].inv() * rot[1:]).magnitude()
            total = float(np.sum(steps))
            knots_arr = np.linspace(0.0, 1.0, R.shape[0]) if total == 0 else np.concatenate([[0.0], np.cumsum(steps) / total])
        else:
            knots_arr = as_float_array("knots", knots, ndim=1)
        if knots_arr.shape[0] != R.shape[0] or np.any(np.diff(knots_arr) <= 0) or knots_arr[0] != 0 or knots_arr[-1] != 1:
            raise InvalidInput("`knots` must increase strictly from 0 to 1, one per rotation")
        self.knots = knots_arr
        self._spline = RotationSpline(knots_arr, rot)
        u = np.linspace(0.0, 1.0, _RATE_GRID)
        self._rate = float(np.max(np.linalg.norm(self._spline(u, 1), axis=1)))

    @property
    def rate_bound(self) -> float:
        """Largest angular speed per unit u̇, rad (the rotation "length" timed with the path)."""
        return self._rate

    def evaluate(self, u: ArrayLike, ud: ArrayLike, udd: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(R, ω, α)`` at path parameters ``u`` with rates ``u̇``, ``ü``: (N, 3, 3), (N, 3) rad/s, (N, 3) rad/s²."""
        u = _as_u(u)
        ud = np.asarray(ud, dtype=float) * np.ones_like(u)
        udd = np.asarray(udd, dtype=float) * np.ones_like(u)
        R = self._spline(u).as_matrix()
        wb = self._spline(u, 1)  # body-frame rate per unit u
        ab = self._spline(u, 2)
        w = np.einsum("nij,nj->ni", R, wb * ud[:, None])
        a = np.einsum("nij,nj->ni", R, ab * (ud * ud)[:, None] + wb * udd[:, None])
        return R, w, a


def orientation_interpolator(R_i: ArrayLike, R_f: ArrayLike, *, method: str = "slerp",
                             seq: str = "ZYZ") -> OrientationInterpolator:
    """The interpolator from ``R_i`` to ``R_f`` for ``method``.

    Parameters
    ----------
    R_i, R_f : array_like, shape (3, 3)
        Start and end rotations.
    method : {'slerp', 'axis-angle', 'euler'}
    seq : str
        Euler sequence for ``'euler'`` (scipy convention; PDL2 uses ``'ZYZ'``).

    Returns
    -------
    OrientationInterpolator

    Raises
    ------
    InvalidInput
        An unknown method or an invalid rotation matrix.

    Examples
    --------
    >>> import numpy as np
    >>> interp = orientation_interpolator(np.eye(3), [[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    >>> round(interp.rate_bound, 12) == round(np.pi / 2, 12)
    True
    """
    check_choice("orientation", method, _METHODS)
    if method == "slerp":
        return SlerpInterpolation(R_i, R_f)
    if method == "axis-angle":
        return AxisAngleInterpolation(R_i, R_f)
    return EulerInterpolation(R_i, R_f, seq)
