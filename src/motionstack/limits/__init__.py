"""Limits and the constraint layer.

:class:`JointLimits` and :class:`CartesianLimits` are the specifications; the constraint
objects (:mod:`.constraint` the base, :mod:`.joint_constraint`, :mod:`.tool_constraints`)
evaluate them (and torque and user-defined bounds) as ratios to their limit on samples or
exact peaks, name the first violation and give the uniform time scale that satisfies them;
:mod:`.constraint_report` evaluates a list of them at once. Every verifier and stretcher in
motionstack uses this layer, and ``motionstack.dynamics`` uses their path form.

The names load on first use (:mod:`motionstack.lazy_exports`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

_EXPORTS = {
    "Binding": "binding",
    "CartesianLimits": "cartesian_limits",
    "Constraint": "constraint",
    "ConstraintReport": "constraint_report",
    "DynamicModel": "constraint",
    "Evaluation": "constraint",
    "JointDerivativeConstraint": "joint_constraint",
    "JointLimits": "joint_limits",
    "JointPositionConstraint": "joint_constraint",
    "JointTorqueConstraint": "joint_constraint",
    "LIMIT_RTOL": "constraint",
    "PathForm": "constraint",
    "TcpConstraint": "tool_constraints",
    "UserConstraint": "tool_constraints",
    "Violation": "constraint",
    "check_samples": "check",
    "evaluate": "constraint_report",
    "find_violations": "check",
    "joint_constraints": "joint_constraint",
    "tcp_constraints": "tool_constraints",
    "uniform_torque_scale": "joint_constraint",
    "verify": "constraint_report",
}

__all__ = [
    "Binding",
    "CartesianLimits",
    "Constraint",
    "ConstraintReport",
    "DynamicModel",
    "Evaluation",
    "JointDerivativeConstraint",
    "JointLimits",
    "JointPositionConstraint",
    "JointTorqueConstraint",
    "LIMIT_RTOL",
    "PathForm",
    "TcpConstraint",
    "UserConstraint",
    "Violation",
    "check_samples",
    "evaluate",
    "find_violations",
    "joint_constraints",
    "tcp_constraints",
    "uniform_torque_scale",
    "verify",
]

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

if TYPE_CHECKING:  # the names as static analysers and the API docs see them
    from .binding import Binding
    from .cartesian_limits import CartesianLimits
    from .check import check_samples, find_violations
    from .constraint import LIMIT_RTOL, Constraint, DynamicModel, Evaluation, PathForm, Violation
    from .constraint_report import ConstraintReport, evaluate, verify
    from .joint_constraint import (
        JointDerivativeConstraint,
        JointPositionConstraint,
        JointTorqueConstraint,
        joint_constraints,
        uniform_torque_scale,
    )
    from .joint_limits import JointLimits
    from .tool_constraints import TcpConstraint, UserConstraint, tcp_constraints
