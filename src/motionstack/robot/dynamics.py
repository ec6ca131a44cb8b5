"""Rigid-body dynamics on plain arrays (pinocchio): RNEA, ABA, CRBA, gravity, Coriolis.

Each function takes a pinocchio ``Model``/``Data`` pair and configurations as (N, dof)
arrays and loops over the N rows in pinocchio's C++ (one call per row). Units: rad (m),
rad/s, rad/s², N·m (N), kg·m². :class:`~motionstack.robot.Robot` validates and calls them.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import FloatArray
from .arguments import JointArguments

__all__ = [
    "DynamicsMethods",
    "coriolis_matrix",
    "forward_dynamics",
    "gravity_torques",
    "inverse_dynamics",
    "mass_matrix",
]


def inverse_dynamics(model: pin.Model, data: pin.Data, Q: FloatArray, V: FloatArray, A: FloatArray) -> FloatArray:
    """Torques ``τ = M(q)q̈ + C(q, q̇)q̇ + g(q)`` for (N, dof) arrays, N·m; returns (N, dof)."""
    return np.array([pin.rnea(model, data, Q[k], V[k], A[k]) for k in range(Q.shape[0])]).reshape(Q.shape)


def forward_dynamics(model: pin.Model, data: pin.Data, Q: FloatArray, V: FloatArray, U: FloatArray) -> FloatArray:
    """Accelerations ``q̈ = M⁻¹(τ − C q̇ − g)`` for (N, dof) arrays, rad/s²; returns (N, dof)."""
    return np.array([pin.aba(model, data, Q[k], V[k], U[k]) for k in range(Q.shape[0])]).reshape(Q.shape)


def mass_matrix(model: pin.Model, data: pin.Data, Q: FloatArray) -> FloatArray:
    """Joint-space inertia matrices M(q) (symmetric, armature included), kg·m²; (N, dof, dof)."""
    n = Q.shape[1]
    out = np.empty((Q.shape[0], n, n))
    for k in range(Q.shape[0]):
        M = pin.crba(model, data, Q[k])
        out[k] = np.triu(M) + np.triu(M, 1).T
    return out


def gravity_torques(model: pin.Model, data: pin.Data, Q: FloatArray) -> FloatArray:
    """Gravity torques g(q), N·m; (N, dof)."""
    return np.array([pin.computeGeneralizedGravity(model, data, Q[k]) for k in range(Q.shape[0])]).reshape(Q.shape)


def coriolis_matrix(model: pin.Model, data: pin.Data, Q: FloatArray, V: FloatArray) -> FloatArray:
    """Coriolis matrices C(q, q̇) (Christoffel form, ``Ṁ − 2C`` skew), N·m·s; (N, dof, dof)."""
    C = np.array([pin.computeCoriolisMatrix(model, data, Q[k], V[k]) for k in range(Q.shape[0])])
    return C.reshape(Q.shape[0], Q.shape[1], Q.shape[1])


class DynamicsMethods(JointArguments):
    """The dynamics methods of :class:`~motionstack.robot.Robot` (pinocchio underneath)."""

    __slots__ = ()
    _inertias: tuple | None
    _model: pin.Model
    _data: pin.Data

    def _require_dynamics(self) -> None:
        if self._inertias is None:
            raise InvalidInput(
                f"{self._name} has no inertial parameters — pass `inertias=` (LinkInertia per "
                "link) when building it to use dynamics"
            )

    def inverse_dynamics(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> FloatArray:
        """Joint torques ``τ = M(q)q̈ + C(q, q̇)q̇ + g(q)`` (recursive Newton–Euler, pinocchio).

        Parameters
        ----------
        q : array_like, shape (dof,) or (N, dof)
            Positions, rad (m for prismatic joints).
        qd : array_like, shape like ``q``
            Velocities, rad/s (m/s).
        qdd : array_like, shape like ``q``
            Accelerations, rad/s² (m/s²).

        Returns
        -------
        ndarray, shape like ``q``
            Torques, N·m (N for prismatic joints). Rigid-body model plus armature; no
            friction.

        Raises
        ------
        InvalidInput
            The robot has no inertial parameters, or the shapes disagree.

        Examples
        --------
        >>> import numpy as np
        >>> from motionstack.robot import load_robot
        >>> tau = load_robot("planar2r").inverse_dynamics([0.0, 0.0], [0.0, 0.0], [1.0, 0.0])
        >>> bool(np.isclose(tau[0], 1 / 3 * 0.4**2 + 0.4**2 / 12 + 0.6**2))   # rods, about joint 1
        True
        """
        self._require_dynamics()
        (Q, V, A), single = self._pair(("q", "qd", "qdd"), (q, qd, qdd))
        tau = inverse_dynamics(self._model, self._data, Q, V, A)
        return tau[0] if single else tau

    def forward_dynamics(self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike) -> FloatArray:
        """Joint accelerations ``q̈ = M⁻¹(τ − C q̇ − g)`` (articulated-body algorithm).

        Shapes as :meth:`inverse_dynamics`; ``tau`` in N·m, result in rad/s².
        """
        self._require_dynamics()
        (Q, V, U), single = self._pair(("q", "qd", "tau"), (q, qd, tau))
        qdd = forward_dynamics(self._model, self._data, Q, V, U)
        return qdd[0] if single else qdd

    def mass_matrix(self, q: ArrayLike) -> FloatArray:
        """Joint-space inertia matrix M(q), kg·m²; shape (dof, dof) or (N, dof, dof)."""
        self._require_dynamics()
        Q, single = self._q("q", q)
        M = mass_matrix(self._model, self._data, Q)
        return M[0] if single else M

    def gravity(self, q: ArrayLike) -> FloatArray:
        """Gravity torques g(q), N·m; shape like ``q``."""
        self._require_dynamics()
        Q, single = self._q("q", q)
        g = gravity_torques(self._model, self._data, Q)
        return g[0] if single else g

    def coriolis(self, q: ArrayLike, qd: ArrayLike) -> FloatArray:
        """Coriolis/centrifugal matrix C(q, q̇) with ``C q̇`` the velocity torques, N·m·s.

        Shape (dof, dof) or (N, dof, dof). C is the Christoffel-symbol form, so
        ``Ṁ − 2C`` is skew-symmetric.
        """
        self._require_dynamics()
        (Q, V), single = self._pair(("q", "qd"), (q, qd))
        C = coriolis_matrix(self._model, self._data, Q, V)
        return C[0] if single else C
