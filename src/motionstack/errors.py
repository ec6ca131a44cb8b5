"""The motionstack exception family.

Every error a caller can cause derives from :class:`MotionError`. Each subclass also
inherits the standard exception a Python caller would expect (``ValueError`` for bad
input, ``SyntaxError`` for malformed programs), so ``except ValueError`` keeps working.
Messages name the parameter, the index, the value and the rule, and say how to fix it.

Every error can carry the ``result`` that was reached (``None`` when there is none). An
error raised while a program line runs keeps its class and is also a
:class:`ProgramError` carrying the :class:`ProgramLocation` (:func:`located`), so both
``except Unreachable`` and ``except ProgramError`` catch it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

__all__ = [
    "MotionError",
    "InvalidInput",
    "LimitViolation",
    "Unreachable",
    "Singularity",
    "PlanningFailed",
    "ProgramError",
    "ProgramLocation",
    "located",
    "LimitWarning",
    "AssumedLimitsWarning",
]


class MotionError(Exception):
    """Root of every error raised by motionstack on purpose.

    Parameters
    ----------
    message : str
        What was wrong and how to fix it (one line).
    result : object, optional
        What was computed before the error (a plan result, an IK solution, …); ``None``
        when there is nothing.
    """

    def __init__(self, message: str = "", *, result: object | None = None) -> None:
        super().__init__(message)
        self.result = result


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


@dataclass(frozen=True, slots=True)
class ProgramLocation:
    """Where in a robot program something happened.

    Attributes
    ----------
    line : int
        1-based line.
    column : int or None
        1-based column (``None``: the whole line).
    context : str or None
        The source line and, under it, a caret at ``column`` (``None`` when the text is
        not known).
    filename : str or None
        The program file (``None`` for program text).

    Examples
    --------
    >>> str(ProgramLocation(3, 5))
    'line 3, column 5'
    """

    line: int
    column: int | None = None
    context: str | None = None
    filename: str | None = None

    def __str__(self) -> str:
        return f"line {self.line}" + (f", column {self.column}" if self.column is not None else "")


class ProgramError(MotionError, SyntaxError):
    """A robot program is malformed, or a motion failed while a program line ran.

    Parameters
    ----------
    message : str
        What is wrong (without the location: ``str()`` appends it).
    location : ProgramLocation, optional
        Line, column, caret context and file of the offending text.
    result : object, optional
        What was computed before the error.

    Notes
    -----
    ``str(error)`` reads ``"<message> (line L, column C)"``; the message alone is
    ``error.msg``. The standard ``SyntaxError`` attributes (``lineno``, ``offset``,
    ``filename``, ``text``) mirror ``location``. An error of another category raised
    while a program line runs is a subclass of both its own class and this one
    (:func:`located`).
    """

    def __init__(self, message: str = "", *, location: ProgramLocation | None = None,
                 result: object | None = None) -> None:
        super().__init__(message, result=result)
        self.msg = message
        self.location = location
        self.lineno = location.line if location is not None else None
        self.offset = location.column if location is not None else None
        self.filename = location.filename if location is not None else None
        self.text = location.context.splitlines()[0] if location is not None and location.context else None

    def __str__(self) -> str:  # SyntaxError's __str__ would drop our location text
        return self.msg if self.location is None else f"{self.msg} ({self.location})"

    def __reduce__(self) -> tuple[Any, ...]:  # located classes are made at run time: rebuild them from their base
        return _rebuild, (_LOCATED_BASE.get(type(self), type(self)), self.msg, self.location, self.result), \
            dict(self.__dict__)


_LOCATED: dict[type[MotionError], type[ProgramError]] = {}
_LOCATED_BASE: dict[type[ProgramError], type[MotionError]] = {}


def _located_init(self: ProgramError, message: str = "", *, location: ProgramLocation | None = None,
                  result: object | None = None) -> None:
    ProgramError.__init__(self, message, location=location, result=result)


def _located_class(category: type[MotionError]) -> type[ProgramError]:
    """The class deriving from both ``category`` and :class:`ProgramError` (made once, named as ``category``)."""
    cls = _LOCATED.get(category)
    if cls is None:
        cls = type(category.__name__, (category, ProgramError), {
            "__module__": category.__module__,
            "__qualname__": category.__qualname__,
            "__doc__": f"{category.__name__}, raised while a program line ran: also a ProgramError with its location.",
            "__init__": _located_init,  # the category's own constructor may take more (ControllerDiverged's time)
        })
        _LOCATED[category] = cls
        _LOCATED_BASE[cls] = category
    return cls


def _rebuild(category: type[MotionError], message: str, location: ProgramLocation | None,
             result: object | None) -> MotionError:
    """Unpickle a program error (its located class rebuilt from the category)."""
    cls = category if issubclass(category, ProgramError) or location is None else _located_class(category)
    error = cls.__new__(cls, message)
    if issubclass(cls, ProgramError):
        ProgramError.__init__(error, message, location=location, result=result)
    else:
        MotionError.__init__(error, message, result=result)
    return error


def located(error: MotionError, location: ProgramLocation) -> ProgramError:
    """``error`` at ``location``: the same category, also a :class:`ProgramError`.

    Parameters
    ----------
    error : MotionError
        The error raised while a program line ran.
    location : ProgramLocation
        The line, column, caret context and file of that line.

    Returns
    -------
    ProgramError
        ``error`` itself when it already carries a location. Otherwise a new error of a
        class deriving from both ``type(error)`` and :class:`ProgramError` (made once per
        category, with the category's name; a plain :class:`ProgramError` stays one),
        with ``error``'s message, ``result`` and attributes, the ``location``, and
        ``error`` as its ``__cause__``.

    Raises
    ------
    TypeError
        ``error`` is not a :class:`MotionError`.

    Examples
    --------
    >>> err = located(Unreachable("the pose is 1.6 m out of reach"), ProgramLocation(4, 3))
    >>> isinstance(err, Unreachable), isinstance(err, ProgramError), str(err)
    (True, True, 'the pose is 1.6 m out of reach (line 4, column 3)')
    """
    if not isinstance(error, MotionError):
        raise TypeError(f"`error` must be a MotionError, got {type(error).__name__}")
    if isinstance(error, ProgramError):
        if error.location is not None:
            return error
        category: type[MotionError] = _LOCATED_BASE.get(type(error), type(error))
        message = error.msg
    else:
        category, message = type(error), str(error)
    cls = category if issubclass(category, ProgramError) else _located_class(category)
    out = cls.__new__(cls, message)
    ProgramError.__init__(out, message, location=location, result=error.result)
    for name, value in vars(error).items():  # the category's own attributes (ControllerDiverged's time, joint)
        if name not in vars(out):
            setattr(out, name, value)
    out.__cause__ = error
    out.__suppress_context__ = True
    return out


class LimitWarning(UserWarning):
    """A limit could only be honoured in part (e.g. jerk of a law with acceleration steps)."""


class AssumedLimitsWarning(LimitWarning):
    """A robot model gives no value for some limits: assumed ones are used (the values are in the message)."""
