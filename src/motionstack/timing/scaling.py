"""Kinematic scaling: the shortest duration at which a law meets the limits ([Rocco, pp. 50–56]).

For ``q(t) = qi + h·σ(t/T)`` the peaks are ``|h|σ′max/T``, ``|h|σ″max/T²`` and
``|h|σ‴max/T³``, so the smallest admissible duration is the largest of

    T_v = |h|·σ′max / v_max,   T_a = √(|h|·σ″max / a_max),   T_j = ∛(|h|·σ‴max / j_max),

and the limit that gives it *binds* ([Rocco, p. 56]: for h = 40°, v = 30°/s, a = 80°/s² the
cubic needs 2.000 s, bound by velocity).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from types import MappingProxyType
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from ..errors import LimitWarning
from ..limits import Binding
from ..validation import FloatArray, as_positive_vector, as_vector
from .laws import NormalizedLaw, get_law

__all__ = ["BindingQuantity", "ScalingResult", "minimum_duration"]

#: The limits kinematic scaling weighs: the ``quantity`` of its :class:`~motionstack.limits.Binding`.
BindingQuantity = Literal["velocity", "acceleration", "jerk"]
_BINDINGS: tuple[BindingQuantity, ...] = ("velocity", "acceleration", "jerk")


@dataclass(frozen=True, slots=True, eq=False)
class ScalingResult:
    """Outcome of kinematic scaling for one or more joints.

    Attributes
    ----------
    duration : float
        Smallest duration meeting every limit of every joint, s.
    binding : Binding or None
        The limit that sets ``duration``: its quantity (a :data:`BindingQuantity`), its
        joint numbered from 1 and ``fraction`` 1.0; ``None`` for a zero-length motion.
    by_limit : mapping of str to ndarray
        Per-limit minimum durations (read-only), keyed by :data:`BindingQuantity`, each of
        shape (dof,) (0 where unlimited).
    """

    duration: float
    binding: Binding | None
    by_limit: MappingProxyType[str, FloatArray]


def minimum_duration(
    law: str | NormalizedLaw,
    h: ArrayLike,
    *,
    velocity: ArrayLike | None,
    acceleration: ArrayLike | None,
    jerk: ArrayLike | None = None,
) -> ScalingResult:
    """Smallest duration for which ``law`` over displacement(s) ``h`` respects the limits.

    Parameters
    ----------
    law : str or NormalizedLaw
        ``cubic``, ``quintic``, ``septic``, ``harmonic`` or ``cycloidal``.
    h : array_like, shape (dof,) or scalar
        Displacements, rad.
    velocity, acceleration, jerk : array_like or None
        Limits per joint (rad/s, rad/s², rad/s³), > 0; ``None`` = unlimited.

    Returns
    -------
    ScalingResult

    Warns
    -----
    LimitWarning
        A jerk limit with a law whose acceleration steps at the ends (cubic, harmonic):
        the limit is applied to the interior jerk only.

    Examples
    --------
    >>> r = minimum_duration("cubic", 40.0, velocity=30.0, acceleration=80.0)
    >>> round(r.duration, 3), r.binding
    (2.0, Binding(quantity='velocity', joint=1, fraction=1.0))
    """
    law = law if isinstance(law, NormalizedLaw) else get_law(law)
    h = np.abs(as_vector("h", h))
    dof = h.shape[0]
    peaks = (law.peak_velocity, law.peak_acceleration, law.peak_jerk)
    powers = (1.0, 2.0, 3.0)
    by_limit: dict[str, FloatArray] = {}
    for name, limit, peak, p in zip(_BINDINGS, (velocity, acceleration, jerk), peaks, powers, strict=True):
        if limit is None:
            by_limit[name] = np.zeros(dof)
            by_limit[name].flags.writeable = False
            continue
        lim = as_positive_vector(name, limit, size=dof if np.ndim(limit) else None)
        lim = np.broadcast_to(lim, (dof,))
        by_limit[name] = (h * peak / lim) ** (1.0 / p)
        by_limit[name].flags.writeable = False
    if jerk is not None and not law.jerk_bounded and np.any(h > 0):
        warnings.warn(
            f"law {law.name!r} steps the acceleration at its ends (unbounded jerk); the jerk "
            "limit was applied between the steps only — use 'quintic', 'septic', "
            "'cycloidal' or 'double_s' for bounded jerk",
            LimitWarning,
            stacklevel=2,
        )
    table = np.stack([by_limit[n] for n in _BINDINGS])  # (3, dof)
    limits = MappingProxyType(by_limit)
    if not np.any(table > 0):
        return ScalingResult(0.0, None, limits)
    k, joint = np.unravel_index(int(np.argmax(table)), table.shape)
    return ScalingResult(float(table[k, joint]), Binding(_BINDINGS[k], int(joint) + 1, 1.0), limits)
