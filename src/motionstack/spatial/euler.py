"""Euler angles: the ZYZ "A, B, C" convention of PDL2 positions, and any other sequence.

ZYZ is the convention of COMAU PDL2 ``POSITION`` values and of the polishing paths in
[ZhaChen, §7, eq. 33]: ``R = Rz(A) · Ry(B) · Rz(C)`` (intrinsic rotations about z, the new y, the new
z). Angles from matrices use one exact closed-form routine for every sequence
(:func:`matrix_to_euler`; ZYZ and ZYX cores), vectorised and deterministic at the gimbal
lock; matrices from angles of other sequences come from :class:`scipy.spatial.transform.Rotation`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike
from scipy.spatial.transform import Rotation

from ..errors import InvalidInput
from ..validation import FloatArray
from ._checks import ORTHONORMAL_ATOL, check_trailing
from .angles import wrap_angle
from .rotation import as_rotation

__all__ = [
    "GIMBAL_TOL",
    "euler_to_matrix",
    "euler_zyz_to_matrix",
    "matrix_to_euler",
    "matrix_to_euler_zyz",
    "zyx_angles",
    "zyz_angles",
]

#: Below this value of sin B (dimensionless; cos β for Tait–Bryan sequences) a triple is
#: at the gimbal lock: only A + C (B = 0) or A − C (B = π) is defined, and the Euler
#: routines set C = 0 — which moves the reproduced matrix by at most about 2·GIMBAL_TOL.
#: Outside this band they reproduce the matrix to rounding.
GIMBAL_TOL = 1e-12


def euler_zyz_to_matrix(abc: ArrayLike) -> FloatArray:
    """Rotation matrices from ZYZ Euler angles, ``R = Rz(A)·Ry(B)·Rz(C)``.

    Parameters
    ----------
    abc : array_like, shape (..., 3)
        Angles (A, B, C), rad.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Notes
    -----
    [ZhaChen, §7, eq. 33]; the PDL2 ``POSITION`` convention.

    Examples
    --------
    >>> import numpy as np
    >>> R = euler_zyz_to_matrix([0.3, 0.0, 0.2])     # B = 0: a rotation about z by A + C
    >>> bool(np.isclose(np.arctan2(R[1, 0], R[0, 0]), 0.5))
    True
    """
    a = check_trailing("abc", abc, (3,), "Euler angle triples (A, B, C)")
    cA, sA = np.cos(a[..., 0]), np.sin(a[..., 0])
    cB, sB = np.cos(a[..., 1]), np.sin(a[..., 1])
    cC, sC = np.cos(a[..., 2]), np.sin(a[..., 2])
    R = np.empty(a.shape[:-1] + (3, 3))
    R[..., 0, 0] = cA * cB * cC - sA * sC
    R[..., 0, 1] = -cA * cB * sC - sA * cC
    R[..., 0, 2] = cA * sB
    R[..., 1, 0] = sA * cB * cC + cA * sC
    R[..., 1, 1] = -sA * cB * sC + cA * cC
    R[..., 1, 2] = sA * sB
    R[..., 2, 0] = -sB * cC
    R[..., 2, 1] = sB * sC
    R[..., 2, 2] = cB
    return R


def matrix_to_euler_zyz(R: ArrayLike, *, atol: float = ORTHONORMAL_ATOL) -> FloatArray:
    """ZYZ Euler angles (A, B, C) of rotation matrices, with B in [0, π].

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (validated to ``atol``).

    Returns
    -------
    ndarray, shape (..., 3)
        (A, B, C) in rad; A, C in [−π, π), B in [0, π]. At the gimbal lock
        (sin B < :data:`GIMBAL_TOL`) C is set to 0 and A carries the whole rotation about z.

    Raises
    ------
    InvalidInput
        ``R`` is not a batch of rotation matrices.

    Notes
    -----
    The other branch (−B) is ``(A + π, −B, C + π)``; it describes the same rotation.
    """
    return zyz_angles(as_rotation("R", R, atol=atol))


def zyz_angles(R: FloatArray) -> FloatArray:
    """ZYZ angles of (..., 3, 3) rotations, unvalidated (internal fast path).

    B comes from ``atan2(√(r13² + r23²), r33)``; A from the third column. C is not taken
    from the third row but from the exact identities
    ``(1 + cos B)·(cos, sin)(A + C) = (r11 + r22, r21 − r12)`` (B < π/2) and
    ``(1 − cos B)·(cos, sin)(A − C) = (r22 − r11, −(r12 + r21))`` (B ≥ π/2), so that near the
    gimbal lock, where A and C are ill-determined one by one, their sum (or difference)
    — all that matters there — stays exact and the angles reproduce ``R`` to rounding.
    """
    r13, r23, r33 = R[..., 0, 2], R[..., 1, 2], R[..., 2, 2]
    sB = np.hypot(r13, r23)
    B = np.arctan2(sB, r33)
    regular = sB > GIMBAL_TOL
    up = r33 >= 0.0
    sum_ac = np.arctan2(R[..., 1, 0] - R[..., 0, 1], R[..., 0, 0] + R[..., 1, 1])
    diff_ac = np.arctan2(-(R[..., 0, 1] + R[..., 1, 0]), R[..., 1, 1] - R[..., 0, 0])
    A = np.where(regular, np.arctan2(r23, r13), np.where(up, sum_ac, diff_ac))
    C = np.where(up, sum_ac - A, A - diff_ac)
    C = np.where(regular, C, 0.0)
    C = wrap_angle(C)
    return np.stack([A, B, C], axis=-1)


_VALID_SEQ = "'ZYZ', 'ZYX', 'XYZ', ... (3 letters of x/y/z; upper case intrinsic, lower case extrinsic)"


def _check_seq(seq: str) -> str:
    ok = (
        isinstance(seq, str)
        and len(seq) == 3
        and (set(seq) <= set("XYZ") or set(seq) <= set("xyz"))
        and seq[0] != seq[1]
        and seq[1] != seq[2]
    )
    if not ok:
        raise InvalidInput(f"unknown Euler sequence `seq` {seq!r}; choose one of: {_VALID_SEQ}")
    return seq


def euler_to_matrix(angles: ArrayLike, seq: str) -> FloatArray:
    """Rotation matrices from Euler angles in any sequence (via scipy).

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Angles, rad, in the order of ``seq``.
    seq : str
        Axis sequence as in :meth:`scipy.spatial.transform.Rotation.from_euler`: upper case
        for intrinsic ('ZYZ' is ``Rz·Ry·Rz``), lower case for extrinsic rotations.
    """
    _check_seq(seq)
    a = check_trailing("angles", angles, (3,), "Euler angle triples")
    flat = a.reshape(-1, 3)
    R = Rotation.from_euler(seq, flat).as_matrix()
    return R.reshape(a.shape[:-1] + (3, 3))


def zyx_angles(R: FloatArray) -> FloatArray:
    """Tait–Bryan ZYX angles of (..., 3, 3) rotations, ``R = Rz(α)·Ry(β)·Rx(γ)``, unvalidated.

    β = ``atan2(−r31, √(r11² + r21²))`` in [−π/2, π/2]; α from the first column. γ comes
    from the exact identities ``(1 + sin β)·(sin, cos)(γ − α) = (r12 − r23, r22 + r13)``
    (β ≥ 0) and ``(1 − sin β)·(sin, cos)(α + γ) = (−(r12 + r23), r22 − r13)`` (β < 0), the
    Tait–Bryan counterpart of :func:`zyz_angles`: near the gimbal lock (β → ±π/2) the
    combination that still matters stays exact. At the lock (cos β < :data:`GIMBAL_TOL`)
    γ = 0.
    """
    r11, r21, r31 = R[..., 0, 0], R[..., 1, 0], R[..., 2, 0]
    cb = np.hypot(r11, r21)
    beta = np.arctan2(-r31, cb)
    regular = cb > GIMBAL_TOL
    up = -r31 >= 0.0
    diff = np.arctan2(R[..., 0, 1] - R[..., 1, 2], R[..., 1, 1] + R[..., 0, 2])     # γ − α
    summ = np.arctan2(-(R[..., 0, 1] + R[..., 1, 2]), R[..., 1, 1] - R[..., 0, 2])  # α + γ
    alpha = np.where(regular, np.arctan2(r21, r11), np.where(up, -diff, summ))
    gamma = np.where(up, diff + alpha, summ - alpha)
    gamma = np.where(regular, gamma, 0.0)
    gamma = wrap_angle(gamma)
    return np.stack([alpha, beta, gamma], axis=-1)


_AXIS = {"X": 0, "Y": 1, "Z": 2}


def _canonical(seq: str) -> tuple[np.ndarray, bool, float]:
    """For an intrinsic sequence 'abc': a signed permutation P (a rotation) with P·e_a = e_z,
    P·e_b = e_y; whether the sequence is proper Euler (a = c); and the sign s with
    P·e_c = s·e_x for Tait–Bryan sequences. Then ``P R Pᵀ`` is ZYZ or ZY(±X) with the
    same angles, exactly (P has entries 0 and ±1).
    """
    a, b = _AXIS[seq[0]], _AXIS[seq[1]]
    w = 3 - a - b
    P = np.zeros((3, 3))
    P[2, a] = 1.0
    P[1, b] = 1.0
    P[0, w] = 1.0
    if np.linalg.det(P) < 0:
        P[0, w] = -1.0
    proper = seq[0] == seq[2]
    return P, proper, float(P[0, w])


def matrix_to_euler(R: ArrayLike, seq: str, *, atol: float = ORTHONORMAL_ATOL) -> FloatArray:
    """Euler angles (rad) of rotation matrices in any sequence, exact up to the gimbal lock.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (validated to ``atol``).
    seq : str
        As in :func:`euler_to_matrix` (upper case intrinsic, lower case extrinsic).

    Returns
    -------
    ndarray, shape (..., 3)
        Angles in the order of ``seq``, rad: the middle one in [0, π] for proper Euler
        sequences (ZYZ, XYX, …) and in [−π/2, π/2] for Tait–Bryan ones (ZYX, XYZ, …), the
        others in [−π, π] — scipy's ranges. At the gimbal lock the last intrinsic angle
        (the first extrinsic one) is 0.

    Raises
    ------
    InvalidInput
        ``R`` is not a batch of rotation matrices, or ``seq`` is unknown.

    Notes
    -----
    One routine for every sequence: ``R`` is conjugated by an exact signed permutation
    ``P`` (entries 0, ±1) that maps the first axis to z and the second to y, which turns any
    sequence into ZYZ or ZYX with the same angles; those two are solved in closed form with
    the exact sum/difference identities of :func:`zyz_angles` and :func:`zyx_angles`, so the
    angles reproduce ``R`` to rounding right up to the gimbal lock (scipy's own
    ``as_euler`` loses up to ~1e-7 rad within 1e-7 of it).

    Examples
    --------
    >>> import numpy as np
    >>> R = euler_to_matrix([0.4, np.pi - 1e-7, -1.1], "ZYZ")
    >>> bool(np.abs(euler_to_matrix(matrix_to_euler(R, "ZYZ"), "ZYZ") - R).max() < 1e-15)
    True
    """
    _check_seq(seq)
    R = as_rotation("R", R, atol=atol)
    extrinsic = seq.islower()
    intrinsic = seq[::-1].upper() if extrinsic else seq
    P, proper, sign = _canonical(intrinsic)
    M = P @ R @ P.T
    e = zyz_angles(M) if proper else zyx_angles(M)
    if not proper and sign < 0:
        e = np.stack([e[..., 0], e[..., 1], -e[..., 2]], axis=-1)
    return e[..., ::-1].copy() if extrinsic else e
