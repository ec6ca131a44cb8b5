"""What a retiming is asked to respect: limits turned into constraint objects, checked."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from ..errors import InvalidInput
from ..limits import (
    Constraint,
    JointDerivativeConstraint,
    JointLimits,
    JointPositionConstraint,
    JointTorqueConstraint,
    TcpConstraint,
    joint_constraints,
)

__all__ = ["gather_constraints", "is_jerk", "needs_tcp"]


def gather_constraints(limits: Any, dof: int, *, robot: Any | None = None) -> tuple[Constraint, ...]:
    """The constraint objects of ``limits`` (a :class:`JointLimits` or a list of constraints).

    Position limits are left out: a retiming never changes the path's shape.

    Raises
    ------
    InvalidInput
        Torque limits without a robot, a constraint without a path form, a size mismatch.
    """
    if isinstance(limits, JointLimits):
        lim = limits.broadcast(dof)
        if lim.torque is not None and robot is None:
            raise InvalidInput("`limits` gives torque limits but `robot` is None — hint: pass the robot "
                               "whose dynamics produce the torques")
        cons = joint_constraints(lim, quantities=("velocity", "acceleration", "jerk", "torque"), robot=robot)
    elif isinstance(limits, Constraint) or (isinstance(limits, Sequence) and not isinstance(limits, str)):
        cons = (limits,) if isinstance(limits, Constraint) else tuple(limits)
        for i, c in enumerate(cons):
            if not isinstance(c, Constraint):
                raise InvalidInput(f"`limits[{i}]` must be a Constraint, got {type(c).__name__}")
        cons = tuple(c for c in cons if not isinstance(c, JointPositionConstraint))
    else:
        raise InvalidInput(f"`limits` must be a JointLimits or a list of constraints, got {type(limits).__name__}")
    if not cons:
        raise InvalidInput("`limits` bounds nothing that depends on the timing — hint: give velocity "
                           "and acceleration (or torque) limits")
    for c in cons:
        if not callable(getattr(c, "path_form", None)):
            raise InvalidInput(f"constraint {c!r} has no path form, so it cannot be used to time a path — "
                               "hint: use joint velocity/acceleration/jerk/torque or TCP speed constraints")
        if isinstance(c, TcpConstraint) and c.order != 1:
            raise InvalidInput(f"{c.quantity!r} cannot time a path (not linear in s̈, ṡ²) — hint: keep "
                               "'TCP speed' and bound the joint accelerations")
        size = getattr(c, "limit", None)
        if isinstance(c, JointDerivativeConstraint | JointTorqueConstraint) and size is not None and len(size) != dof:
            raise InvalidInput(f"wrong argument size: the {c.quantity} constraint has {len(size)} limits, "
                               f"the path has {dof} joints")
    if not any(not is_jerk(c) for c in cons):
        raise InvalidInput("a jerk limit alone does not bound the timing — hint: add velocity and "
                           "acceleration limits")
    return cons


def is_jerk(c: Constraint) -> bool:
    """Whether ``c`` bounds a joint jerk (handled by the jerk pass, not the reachability analysis)."""
    return isinstance(c, JointDerivativeConstraint) and c.order == 3


def needs_tcp(cons: Sequence[Constraint]) -> bool:
    """Whether any constraint bounds the tool (the path's TCP geometry is then needed)."""
    return any(isinstance(c, TcpConstraint) for c in cons)
