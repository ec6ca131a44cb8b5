"""Knots of a multi-point trajectory: validated knot times and points.

Every multi-point method ([Rocco, pp. 63–82]) starts from the same data, ``n``
points ``q_k`` (one row per knot, one column per joint) reached at times ``t_k``. This
module turns user input into that form once, with errors that name the argument, the knot
index and the value.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..limits import JointLimits
from ..validation import FloatArray, as_float_array

__all__ = ["Knots", "as_points", "as_knot_times", "as_knot_vector", "as_limits"]


@dataclass(frozen=True, slots=True, eq=False)
class Knots:
    """Validated knots: times relative to the first knot and the points.

    Attributes
    ----------
    t : ndarray, shape (n,)
        Knot times, s, strictly increasing, ``t[0] == 0``.
    q : ndarray, shape (n, dof)
        Knot positions, rad (or m).
    start_time : float
        The caller's time of the first knot, s (``t`` is shifted by it).
    """

    t: FloatArray
    q: FloatArray
    start_time: float = 0.0

    @property
    def n(self) -> int:
        """Number of knots."""
        return int(self.q.shape[0])

    @property
    def dof(self) -> int:
        """Number of joints."""
        return int(self.q.shape[1])

    @property
    def durations(self) -> FloatArray:
        """Segment durations ``T_k = t_{k+1} − t_k``, shape (n − 1,), s."""
        return np.diff(self.t)

    def with_durations(self, durations: FloatArray) -> Knots:
        """The same points reached after the given segment durations (s)."""
        t = np.concatenate(([0.0], np.cumsum(durations)))
        return Knots(t, self.q, self.start_time)


def as_points(value: ArrayLike, *, min_points: int = 2) -> FloatArray:
    """Knot positions as a finite array of shape (n, dof); a 1-D input is one joint.

    Raises
    ------
    InvalidInput
        Not numeric, NaN/inf (naming ``points[k, j]``), not 1-D/2-D, or fewer than
        ``min_points`` rows.
    """
    try:
        raw = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InvalidInput(f"`points` must be numeric, got {value!r}") from exc
    if raw.ndim not in (1, 2):
        raise InvalidInput(
            f"`points` must have shape (n, dof) — one row per knot, one column per joint — or "
            f"(n,) for one joint, got shape {raw.shape}"
        )
    finite = np.isfinite(raw)
    if not finite.all():
        idx = tuple(int(i) for i in np.argwhere(~finite)[0])
        where = ", ".join(map(str, idx))
        joint = f", joint {idx[1] + 1}" if raw.ndim == 2 else ""
        raise InvalidInput(
            f"`points[{where}]` (knot {idx[0]}{joint}) must be finite, got {float(raw[idx])!r}"
        )
    q = raw[:, None] if raw.ndim == 1 else raw
    if q.shape[0] < min_points:
        raise InvalidInput(
            f"`points` must hold at least {min_points} knots (one per row), got {q.shape[0]} — "
            "hint: a single point needs no interpolation; give start and goal at least"
        )
    if q.shape[1] < 1:
        raise InvalidInput(f"`points` must have at least one joint (column), got shape {q.shape}")
    return np.array(q, dtype=np.float64)


def as_knot_times(value: ArrayLike, n: int) -> tuple[FloatArray, float]:
    """Knot times shifted to start at 0, and the original first time (s).

    Raises
    ------
    InvalidInput
        Not 1-D, not one time per knot, NaN/inf, or not strictly increasing (naming the
        first offending knot index).
    """
    try:
        t = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InvalidInput(f"`times` must be numeric, got {value!r}") from exc
    if t.ndim != 1:
        raise InvalidInput(f"`times` must be 1-D (one time per knot, s), got shape {t.shape}")
    if t.shape[0] != n:
        raise InvalidInput(
            f"wrong argument size: `times` has {t.shape[0]} entries but `points` has {n} rows — "
            "hint: give one time per knot"
        )
    finite = np.isfinite(t)
    if not finite.all():
        k = int(np.flatnonzero(~finite)[0])
        raise InvalidInput(f"`times[{k}]` (knot {k}) must be finite, got {float(t[k])!r}")
    rising = np.diff(t) > 0.0
    if not rising.all():
        k = int(np.flatnonzero(~rising)[0]) + 1
        raise InvalidInput(
            f"`times` must be strictly increasing, but knot {k} has times[{k}] = {float(t[k])!r} "
            f"<= times[{k - 1}] = {float(t[k - 1])!r} — hint: sort the knots by time and merge "
            "repeated ones"
        )
    return t - t[0], float(t[0])


def as_knot_vector(name: str, value: ArrayLike, dof: int) -> FloatArray:
    """A per-joint quantity (scalar broadcast), shape (dof,), finite."""
    arr = as_float_array(name, value)
    if arr.ndim == 0:
        return np.full(dof, float(arr))
    if arr.ndim != 1 or arr.shape[0] != dof:
        raise InvalidInput(
            f"wrong argument size: `{name}` expected a scalar or {dof} values (one per joint), "
            f"got shape {arr.shape}"
        )
    return np.array(arr, dtype=np.float64)


def as_limits(limits: object, dof: int) -> JointLimits | None:
    """``limits`` broadcast to ``dof`` joints (``None`` stays ``None``).

    Raises
    ------
    InvalidInput
        Not a :class:`~motionstack.JointLimits`, or for another number of joints.
    """
    if limits is None:
        return None
    if not isinstance(limits, JointLimits):
        raise InvalidInput(
            f"`limits` must be a motionstack.JointLimits, got {type(limits).__name__} — hint: "
            "JointLimits(velocity=[...], acceleration=[...])"
        )
    return limits.broadcast(dof)
