"""A serial kinematic chain in normal form, with vectorised forward kinematics and Jacobian.

Every serial robot — from a DH table or a URDF — is reduced to one normal form: joint
``i`` moves by ``Rz(q_i)`` (revolute) or ``Tz(q_i)`` (prismatic) about the z axis of its
own frame, and constant transforms sit between the joints::

    T_base_flange(q) = C[0] · M_1(q_1) · C[1] · M_2(q_2) · … · M_n(q_n) · C[n]

With this form forward kinematics over N configurations is ``n`` column rotations and
``n + 1`` (3N × 4) @ (4 × 4) matrix products — no Python loop over the samples.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from ..errors import InvalidInput
from ..validation import FloatArray

__all__ = ["JointType", "KinematicChain"]

JointType = Literal["revolute", "prismatic"]
JOINT_TYPES: tuple[str, ...] = ("revolute", "prismatic")


@dataclass(frozen=True, slots=True, eq=False)
class KinematicChain:
    """Serial chain in normal form (see module docstring).

    Attributes
    ----------
    between : ndarray, shape (n + 1, 4, 4)
        ``C[0]`` (base to joint 1), ``C[i]`` (joint i, after its motion, to joint i+1),
        ``C[n]`` (last joint to flange). Metres.
    link_frames : ndarray, shape (n, 4, 4)
        Transform from joint frame i (after its motion) to the *link frame* i in which the
        link's inertia is given (the DH frame i, or the URDF child link frame).
    joint_types : tuple of {'revolute', 'prismatic'}
    joint_names : tuple of str
    """

    between: FloatArray
    link_frames: FloatArray
    joint_types: tuple[str, ...]
    joint_names: tuple[str, ...]
    revolute: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        n = len(self.joint_types)
        if self.between.shape != (n + 1, 4, 4) or self.link_frames.shape != (n, 4, 4):
            raise InvalidInput(
                f"KinematicChain: expected {n + 1} transforms between joints and {n} link "
                f"frames for {n} joints, got {self.between.shape} and {self.link_frames.shape}"
            )
        for k, t in enumerate(self.joint_types):
            if t not in JOINT_TYPES:
                label = f" ({self.joint_names[k]})" if k < len(self.joint_names) else ""
                raise InvalidInput(f"unknown joint type {t!r} of joint {k + 1}{label}; "
                                   f"choose one of: {', '.join(JOINT_TYPES)}")
        for arr in (self.between, self.link_frames):
            arr.setflags(write=False)
        rev = np.array([t == "revolute" for t in self.joint_types], dtype=bool)
        rev.setflags(write=False)
        object.__setattr__(self, "revolute", rev)

    @property
    def dof(self) -> int:
        """Number of joints."""
        return len(self.joint_types)

    def with_ends(self, T_base: FloatArray, T_tool: FloatArray) -> KinematicChain:
        """The same chain with ``T_base`` before the first joint and ``T_tool`` after the flange."""
        between = self.between.copy()
        between[0] = T_base @ between[0]
        between[-1] = between[-1] @ T_tool
        return KinematicChain(between, self.link_frames.copy(), self.joint_types, self.joint_names)

    # --- kinematics ---------------------------------------------------------------------

    def _walk(self, q: FloatArray, keep_axes: bool) -> tuple[FloatArray, FloatArray]:
        """Top three rows of the flange pose, shape (N, 3, 4); and joint frames (N, n, 3, 4)."""
        N = q.shape[0]
        T = np.broadcast_to(self.between[0, :3], (N, 3, 4)).copy()
        frames = np.empty((N, self.dof if keep_axes else 0, 3, 4))
        for i in range(self.dof):
            qi = q[:, i, None]
            if self.revolute[i]:
                c, s = np.cos(qi), np.sin(qi)
                x = T[:, :, 0].copy()
                T[:, :, 0] = c * x + s * T[:, :, 1]
                T[:, :, 1] = c * T[:, :, 1] - s * x
            else:
                T[:, :, 3] += qi * T[:, :, 2]
            if keep_axes:
                frames[:, i] = T
            T = (T.reshape(3 * N, 4) @ self.between[i + 1]).reshape(N, 3, 4)
        return T, frames

    def fk(self, q: FloatArray) -> FloatArray:
        """Flange poses for configurations ``q`` of shape (N, n); returns (N, 4, 4)."""
        top, _ = self._walk(q, keep_axes=False)
        out = np.zeros((q.shape[0], 4, 4))
        out[:, :3] = top
        out[:, 3, 3] = 1.0
        return out

    def joint_origins(self, q: FloatArray) -> FloatArray:
        """Origins of the joints and then of the flange for configurations ``q`` (N, n): (N, n + 1, 3), m.

        Joint ``i``'s origin is the origin of its frame (a point on its axis), the stick
        model of an arm drawing.
        """
        top, frames = self._walk(q, keep_axes=True)
        return np.concatenate([frames[:, :, :, 3], top[:, None, :, 3]], axis=1)

    def fk_and_jacobian(self, q: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Flange poses (N, 4, 4) and world-frame geometric Jacobians (N, 6, n).

        Rows of the Jacobian are ``[v; ω]``: linear velocity of the flange origin, then
        angular velocity, both in the chain's base frame.
        """
        top, frames = self._walk(q, keep_axes=True)
        z = frames[:, :, :, 2]                 # (N, n, 3) joint axes
        o = frames[:, :, :, 3]                 # (N, n, 3) joint origins
        p = top[:, None, :, 3]                 # (N, 1, 3) flange origin
        rev = self.revolute[None, :, None]
        Jv = np.where(rev, np.cross(z, p - o), z)
        Jw = np.where(rev, z, 0.0)
        J = np.concatenate([Jv, Jw], axis=2).transpose(0, 2, 1)
        T = np.zeros((q.shape[0], 4, 4))
        T[:, :3] = top
        T[:, 3, 3] = 1.0
        return T, J
