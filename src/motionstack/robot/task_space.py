"""The task space of an arm with fewer than six joints: the Cartesian axes its joints move.

A URDF arm with ``n < 6`` joints cannot place the tool in all six pose coordinates; its
inverse kinematics and Cartesian motions then work on ``n`` task axes. Which ones: the
rows of the base-frame Jacobian ``[v; ω]`` that are not identically zero over the joint
range (sampled at :data:`SAMPLES` seeded configurations) are the axes the arm can move;
the first ``n`` of them in the order ``x, y, z, rx, ry, rz`` are its task axes. This is
the choice of the built-in models: a planar 2R arm gets ``(x, y)``, a planar 3R arm
``(x, y, rz)``, a SCARA ``(x, y, z, rz)``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .kinematics import TASK_AXES

__all__ = ["SAMPLES", "infer_task_axes"]

#: Seeded configurations over the joint range at which the Jacobian is sampled.
SAMPLES = 16
_ZERO = 1e-9  # a row whose largest entry is below this fraction of the Jacobian's largest is zero


def infer_task_axes(robot: Any) -> tuple[str, ...] | None:
    """The task axes of ``robot`` (module docstring), or ``None`` when it moves fewer than ``dof`` axes.

    Examples
    --------
    >>> from motionstack.robot import load_robot
    >>> infer_task_axes(load_robot("planar3r")), infer_task_axes(load_robot("scara"))
    (('x', 'y', 'rz'), ('x', 'y', 'z', 'rz'))
    """
    n = int(robot.dof)
    lim = robot.limits
    lo = np.full(n, -np.pi) if lim.position_min is None else np.maximum(np.asarray(lim.position_min, dtype=float), -np.pi)
    hi = np.full(n, np.pi) if lim.position_max is None else np.minimum(np.asarray(lim.position_max, dtype=float), np.pi)
    Q = lo + np.random.default_rng(0).random((SAMPLES, n)) * (hi - lo)
    J = np.abs(np.asarray(robot.jacobian(Q, frame="base"), dtype=float)).reshape(SAMPLES, 6, n)
    row = J.max(axis=(0, 2))
    moved = [TASK_AXES[i] for i in range(6) if row[i] > _ZERO * max(float(row.max()), 1e-300)]
    return tuple(moved[:n]) if len(moved) >= n else None
