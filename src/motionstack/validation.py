"""Input validation at the library boundary.

Small functions that turn user input into well-formed float arrays or raise
:class:`~motionstack.errors.InvalidInput` with a message naming the argument, the
index and the offending value. Every public function calls these before computing.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .errors import InvalidInput
from .quoting import short_repr

__all__ = [
    "FloatArray",
    "as_float_array",
    "as_vector",
    "as_positive_vector",
    "as_scalar",
    "as_positive_scalar",
    "as_times",
    "check_choice",
    "check_finite_result",
]

FloatArray = NDArray[np.float64]


_NOT_NUMBERS = (bool, np.bool_, str, bytes)


def _non_number(value: Any) -> Any:
    """The first boolean or string inside ``value`` (nested lists/tuples), else ``None``."""
    if isinstance(value, _NOT_NUMBERS):
        return value
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "bUS":
            return value.flat[0] if value.size else None
        return _non_number(value.ravel().tolist()) if value.dtype.kind == "O" else None
    if isinstance(value, (list, tuple)):
        for x in value:
            bad = _non_number(x)
            if bad is not None:
                return bad
    return None


def as_float_array(name: str, value: ArrayLike, *, ndim: int | None = None) -> FloatArray:
    """Convert ``value`` to a finite float64 array, optionally of a given ``ndim``.

    Booleans and strings are not numbers here (``True`` or ``'1'`` is refused, not read
    as 1.0).

    Raises
    ------
    InvalidInput
        Not numeric, a boolean or string among the values, the wrong ``ndim``, or NaN/inf.
    """
    bad_item = _non_number(value)
    if bad_item is not None:
        kind = "a boolean" if isinstance(bad_item, (bool, np.bool_)) else "a string"
        raise InvalidInput(f"`{name}` must be numeric, got {kind} {short_repr(bad_item)} — hint: pass numbers")
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError, OverflowError) as exc:
        raise InvalidInput(f"`{name}` must be numeric, got {short_repr(value)}") from exc
    if ndim is not None and arr.ndim != ndim:
        raise InvalidInput(
            f"`{name}` must be {ndim}-dimensional, got shape {arr.shape} — hint: "
            + ("pass one value per joint" if ndim == 1 else f"reshape to {ndim} dimensions")
        )
    bad = ~np.isfinite(arr)
    if bad.any():
        idx = tuple(int(i) for i in np.argwhere(bad)[0])
        where = f"[{', '.join(map(str, idx))}]" if idx else ""
        raise InvalidInput(f"`{name}{where}` must be finite, got {arr[idx]!r}")
    return arr


def as_vector(name: str, value: ArrayLike, *, size: int | None = None) -> FloatArray:
    """A finite 1-D float vector; a scalar is broadcast to ``size`` when given."""
    arr = as_float_array(name, value)
    if arr.ndim == 0:
        arr = np.full(1 if size is None else size, float(arr))
    if arr.ndim != 1:
        raise InvalidInput(f"`{name}` must be a scalar or 1-D, got shape {arr.shape}")
    if size is not None and arr.shape[0] != size:
        raise InvalidInput(
            f"wrong argument size: `{name}` expected {size} values (one per joint), "
            f"got {arr.shape[0]}"
        )
    return arr


def as_positive_vector(name: str, value: ArrayLike, *, size: int | None = None) -> FloatArray:
    """A finite, non-empty vector whose entries are all > 0 (a limit per joint)."""
    arr = as_vector(name, value, size=size)
    if arr.shape[0] == 0:
        raise InvalidInput(f"`{name}` must give at least one value (one per joint), got none")
    bad = np.flatnonzero(arr <= 0.0)
    if bad.size:
        i = int(bad[0])
        raise InvalidInput(f"`{name}[{i}]` must be finite and > 0, got {float(arr[i])!r}")
    return arr


def as_scalar(name: str, value: Any) -> float:
    """A finite float."""
    arr = as_float_array(name, value)
    if arr.ndim != 0 and arr.size != 1:
        raise InvalidInput(f"`{name}` must be a scalar, got shape {arr.shape}")
    return float(arr.reshape(()))


def as_positive_scalar(name: str, value: Any) -> float:
    """A finite float > 0."""
    x = as_scalar(name, value)
    if x <= 0.0:
        raise InvalidInput(f"`{name}` must be finite and > 0, got {x!r}")
    return x


def as_times(name: str, value: ArrayLike) -> tuple[FloatArray, bool]:
    """A finite time argument as a 1-D array, and whether the input was a scalar."""
    arr = as_float_array(name, value)
    if arr.ndim == 0:
        return arr.reshape(1), True
    if arr.ndim != 1:
        raise InvalidInput(f"`{name}` must be a scalar or a 1-D array of times, got shape {arr.shape}")
    return arr, False


def check_choice(name: str, value: str, choices: tuple[str, ...]) -> str:
    """Check that ``value`` is one of ``choices``; the error lists the valid ones."""
    if not isinstance(value, str) or value not in choices:
        raise InvalidInput(f"unknown `{name}` {short_repr(value)}; choose one of: {', '.join(choices)}")
    return value


def check_finite_result(what: str, value: ArrayLike, *, cause: str) -> None:
    """Raise :class:`InvalidInput` if an intermediate result ``value`` overflowed.

    Parameters
    ----------
    what : str
        What was computed (for the message).
    value : array_like
        The intermediate result.
    cause : str
        The input that caused it and how to fix it, e.g.
        "`q1 − q0` is too large for `duration`".

    Raises
    ------
    InvalidInput
        Some entry is NaN or infinite.
    """
    arr = np.asarray(value, dtype=np.float64)
    if not np.all(np.isfinite(arr)):
        raise InvalidInput(f"{cause}: {what} is not finite in floating point — hint: use smaller values or a longer time")
