"""Turning command-line text into validated numbers (raises InvalidInput, never exits)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from ..errors import InvalidInput

if TYPE_CHECKING:
    import numpy as np

# numpy is imported inside the functions: start-up cost (a command's --help does not wait for it).

__all__ = ["parse_floats", "per_joint", "DEG"]

DEG = math.pi / 180.0


def parse_floats(option: str, text: str | None) -> np.ndarray | None:
    """Parse ``"1,2.5,-3"`` into a float array; ``None`` passes through."""
    import numpy as np
    if text is None:
        return None
    parts = [p.strip() for p in str(text).split(",")]
    values = []
    for i, p in enumerate(parts):
        try:
            values.append(float(p))
        except ValueError:
            raise InvalidInput(
                f"`{option}` item {i} is not a number: {p!r} — give comma-separated numbers like 10,20.5,-3"
            ) from None
    arr = np.array(values)
    if not np.all(np.isfinite(arr)):
        i = int(np.flatnonzero(~np.isfinite(arr))[0])
        raise InvalidInput(f"`{option}` item {i} must be finite, got {parts[i]!r}")
    return arr


def per_joint(option: str, arr: np.ndarray | None, dof: int, factor: float = 1.0) -> np.ndarray | None:
    """One value for every joint (broadcast) or one per joint, times ``factor``."""
    import numpy as np
    if arr is None:
        return None
    if arr.size == 1:
        return np.full(dof, arr[0] * factor)
    if arr.size != dof:
        raise InvalidInput(f"`{option}` needs 1 or {dof} values (one per joint), got {arr.size}")
    return arr * factor
