"""The motionstack exception family.

Every error a caller can cause derives from :class:`MotionError`. Each subclass also
inherits the standard exception a Python caller would expect (``ValueError`` for bad
input, ``SyntaxError`` for malformed programs), so ``except ValueError`` keeps working.
Messages name the parameter, the index, the value and the rule, and say how to fix it.
"""

from __future__ import annotations

__all__ = [
    "MotionError",
    "InvalidInput",
    "LimitViolation",
    "Unreachable",
    "Singularity",
    "PlanningFailed",
    "ProgramError",
    "LimitWarning",
    "AssumedLimitsWarning",
]


class MotionError(Exception):
    """Root of every error raised by motionstack on purpose."""


class InvalidInput(MotionError, ValueError):
    """An argument has the wrong shape, type, or value (NaN, non-positive limit, ...)."""


class LimitViolation(MotionError, ValueError):
    """A requested motion cannot respect the limits it was given."""


class Unreachable(MotionError, ValueError):
    """A pose lies outside the robot's workspace."""


class Singularity(MotionError, ArithmeticError):
    """A configuration is (too close to) a kinematic singularity."""


class PlanningFailed(MotionError, RuntimeError):
    """A planner found no acceptable path; ``result`` holds what it did find."""

    def __init__(self, message: str, result: object | None = None) -> None:
        super().__init__(message)
        self.result = result


class ProgramError(MotionError, SyntaxError):
    """A robot program is malformed or fails while being interpreted.

    Carries the 1-based ``line`` and ``column`` of the offending text and, when known,
    a ``context`` snippet with a caret under the column.
    """

    def __init__(
        self,
        message: str,
        *,
        line: int | None = None,
        column: int | None = None,
        context: str | None = None,
        filename: str | None = None,
    ) -> None:
        where = ""
        if line is not None:
            where = f" (line {line}" + (f", column {column}" if column is not None else "") + ")"
        super().__init__(message + where)
        self.msg = message
        self.lineno = line
        self.offset = column
        self.filename = filename
        self.line = line
        self.column = column
        self.context = context

    def __str__(self) -> str:  # SyntaxError's __str__ would drop our location text
        where = ""
        if self.line is not None:
            where = f" (line {self.line}" + (
                f", column {self.column}" if self.column is not None else ""
            ) + ")"
        return f"{self.msg}{where}"


class LimitWarning(UserWarning):
    """A limit could only be honoured in part (e.g. jerk of a law with acceleration steps)."""


class AssumedLimitsWarning(LimitWarning):
    """A robot model gives no value for some limits: assumed ones are used (the values are in the message)."""
