"""Path dynamics: the torques along a geometric path as ``τ = a(s)·s̈ + b(s)·ṡ² + c(s)``.

Derivation. With ``q = q(s)``: ``q̇ = q'ṡ`` and ``q̈ = q's̈ + q''ṡ²``. The rigid-body model
``M(q)q̈ + C(q, q̇)q̇ + g(q) = τ`` has a velocity term quadratic in ``q̇``
(``C(q, λv)λv = λ²·C(q, v)v``), so

    τ = M q'·s̈ + (M q'' + C(q, q')q')·ṡ² + g
      =   a   ·s̈ +           b        ·ṡ² + c

(Bobrow, Dubowsky & Gibson 1985; Pham & Pham 2018, eq. 4). Recursive Newton–Euler
``ID(q, v, w) = M w + C(q, v)v + g`` gives each coefficient exactly from three calls per
grid point — ``a = ID(q, 0, q') − g``, ``b = ID(q, q', q'') − g``, ``c = g(q)`` — through
the robot's public ``inverse_dynamics`` and ``gravity`` (pinocchio's ``rnea`` and
``computeGeneralizedGravity``); no finite differences. This is the torque constraint's
path form (:meth:`motionstack.limits.JointTorqueConstraint.path_form`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import FloatArray, as_float_array
from .path import as_path

__all__ = ["PathDynamics", "path_dynamics"]


@dataclass(frozen=True, slots=True, eq=False)
class PathDynamics:
    """``τ = a·s̈ + b·ṡ² + c`` on a grid ``s``: arrays (N, dof) in N·m per unit of ``s̈``/``ṡ²``."""

    s: FloatArray
    a: FloatArray
    b: FloatArray
    c: FloatArray

    def torque(self, sdd: ArrayLike, sd: ArrayLike) -> FloatArray:
        """Torques (N, dof) for path accelerations ``s̈`` and speeds ``ṡ`` at the grid points."""
        sdd = np.asarray(sdd, dtype=float).reshape(-1, 1)
        sd = np.asarray(sd, dtype=float).reshape(-1, 1)
        return self.a * sdd + self.b * sd * sd + self.c


def path_dynamics(robot: Any, path: Any, s: ArrayLike) -> PathDynamics:
    """The coefficients ``a(s), b(s), c(s)`` of the torques along ``path`` at ``s``.

    Parameters
    ----------
    robot : Robot
        With dynamics (``inverse_dynamics``, ``gravity``).
    path : Trajectory, scipy PPoly/CubicSpline or JointPath
        The geometric path ``q(s)``.
    s : array_like, shape (N,)
        Grid of the path parameter (within the path's range).

    Returns
    -------
    PathDynamics

    Raises
    ------
    InvalidInput
        A malformed grid, a robot without dynamics or of another size.

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.interpolate import CubicSpline
    >>> from motionstack.robot import load_robot
    >>> robot = load_robot("planar2r")
    >>> path = CubicSpline([0.0, 1.0], [[0.0, 0.0], [1.0, 0.5]])
    >>> pd = path_dynamics(robot, path, np.linspace(0.0, 1.0, 5))
    >>> q, dq, ddq, _ = as_path(path).derivatives(pd.s)
    >>> tau = robot.inverse_dynamics(q, dq * 0.7, dq * 0.2 + ddq * 0.49)   # ṡ = 0.7, s̈ = 0.2
    >>> bool(np.allclose(pd.torque(np.full(5, 0.2), np.full(5, 0.7)), tau))
    True
    """
    p = as_path(path)
    grid = np.atleast_1d(as_float_array("s", s)).ravel()
    if grid.size == 0:
        raise InvalidInput("`s` must hold at least one grid point")
    if grid.min() < p.s_start - 1e-12 or grid.max() > p.s_end + 1e-12:
        raise InvalidInput(f"`s` must lie in the path's range [{p.s_start:g}, {p.s_end:g}], "
                           f"got [{grid.min():g}, {grid.max():g}]")
    if getattr(robot, "dof", p.dof) != p.dof:
        raise InvalidInput(f"wrong argument size: the robot has {robot.dof} joints, the path {p.dof}")
    q, dq, ddq, _ = p.derivatives(grid)
    g = np.asarray(robot.gravity(q), dtype=float).reshape(q.shape)
    a = np.asarray(robot.inverse_dynamics(q, np.zeros_like(q), dq), dtype=float).reshape(q.shape) - g
    b = np.asarray(robot.inverse_dynamics(q, dq, ddq), dtype=float).reshape(q.shape) - g
    return PathDynamics(grid, a, b, g)
