"""Robot models: kinematics, inverse kinematics and dynamics of serial arms.

:class:`Robot` is one kinematic and dynamic model (pinocchio underneath, vectorised
numpy forward kinematics on top), built from a DH table (:meth:`Robot.from_dh`), a URDF
file (:meth:`Robot.from_urdf`), or loaded by :func:`load_robot` from a built-in name
(:data:`ROBOT_NAMES`: ``puma560``, ``ur5``, ``planar2r``, ``planar3r``, ``scara``,
``arm7``) or a URDF path. Units: m, rad, kg, N·m.

The names below load on first use (PEP 562): importing the package costs nothing until
a name is read (:class:`Robot` brings pinocchio, the numeric solver numba). This is a
start-up-cost measure, not a way around an import cycle.

Examples
--------
>>> import numpy as np
>>> from motionstack.robot import load_robot
>>> puma = load_robot("puma560")
>>> T = puma.fk([0.1, 0.7, -2.0, 0.3, 0.5, -0.2])
>>> sols = puma.ik(T)                       # every branch within the joint limits
>>> min(float(np.abs(s.q - [0.1, 0.7, -2.0, 0.3, 0.5, -0.2]).max()) for s in sols) < 1e-9
True
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

_EXPORTS = {
    "ClosedFormSolver": "closed_form",
    "Configuration": "configuration",
    "DHRow": "dh",
    "GRAVITY": "pinocchio_model",
    "IKBatch": "ik_results",
    "IKSolution": "ik_results",
    "IKSolutions": "ik_results",
    "IKStatus": "ik_results",
    "KinematicChain": "chain",
    "LinkInertia": "inertia",
    "NumericIKBatch": "ik_results",
    "NumericIKResult": "ik_results",
    "PlanarThreeLink": "closed_form",
    "PlanarTwoLink": "closed_form",
    "Puma": "closed_form",
    "ROBOT_NAMES": "names",
    "Robot": "robot",
    "SINGULARITY_SINE": "closed_form",
    "Scara": "closed_form",
    "TASK_AXES": "kinematics",
    "UniversalRobot": "closed_form",
    "assumed_limits_summary": "assumed_limits",
    "bundled_urdf": "urdf",
    "display_scale": "units",
    "load_robot": "loading",
    "violations_summary": "kinematics",
}

__all__ = [
    "ClosedFormSolver",
    "Configuration",
    "DHRow",
    "GRAVITY",
    "IKBatch",
    "IKSolution",
    "IKSolutions",
    "IKStatus",
    "KinematicChain",
    "LinkInertia",
    "NumericIKBatch",
    "NumericIKResult",
    "PlanarThreeLink",
    "PlanarTwoLink",
    "Puma",
    "ROBOT_NAMES",
    "Robot",
    "SINGULARITY_SINE",
    "Scara",
    "TASK_AXES",
    "UniversalRobot",
    "assumed_limits_summary",
    "bundled_urdf",
    "display_scale",
    "load_robot",
    "violations_summary",
]

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

if TYPE_CHECKING:  # the names as static analysers and the API docs see them
    from .assumed_limits import assumed_limits_summary
    from .chain import KinematicChain
    from .closed_form import (
        SINGULARITY_SINE,
        ClosedFormSolver,
        PlanarThreeLink,
        PlanarTwoLink,
        Puma,
        Scara,
        UniversalRobot,
    )
    from .configuration import Configuration
    from .dh import DHRow
    from .ik_results import (
        IKBatch,
        IKSolution,
        IKSolutions,
        IKStatus,
        NumericIKBatch,
        NumericIKResult,
    )
    from .inertia import LinkInertia
    from .kinematics import TASK_AXES, violations_summary
    from .loading import load_robot
    from .names import ROBOT_NAMES
    from .pinocchio_model import GRAVITY
    from .robot import Robot
    from .units import display_scale
    from .urdf import bundled_urdf
