"""Normalised point-to-point laws σ(τ), τ ∈ [0, 1], σ(0) = 0, σ(1) = 1.

A joint moving from ``qi`` to ``qf`` (``h = qf − qi``) in time ``T`` follows
``q(t) = qi + h·σ(t/T)``, so ``q⁽ⁿ⁾(t) = h·σ⁽ⁿ⁾(τ)/Tⁿ`` ([Rocco, pp. 42–56]).
Each law knows its derivatives up to jerk analytically and the peaks of ``|σ′|``,
``|σ″|`` and ``|σ‴|`` on [0, 1], which is all kinematic scaling needs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal, NamedTuple, get_args

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import FloatArray

__all__ = ["NormalizedLaw", "LAWS", "LAW_NAMES", "LawExtrema", "LawName", "LawValues", "get_law"]

LawName = Literal["cubic", "quintic", "septic", "harmonic", "cycloidal"]
LAW_NAMES: tuple[str, ...] = get_args(LawName)

_PI = math.pi


class LawValues(NamedTuple):
    """σ and its derivatives at some normalised times (arrays of one shape, dimensionless)."""

    s: FloatArray
    sd: FloatArray
    sdd: FloatArray
    sddd: FloatArray


class LawExtrema(NamedTuple):
    """Signed minimum and maximum of one derivative of σ on [0, 1] and where (τ) they are attained."""

    low: float
    high: float
    tau_low: float
    tau_high: float


@dataclass(frozen=True, slots=True)
class NormalizedLaw:
    """A normalised motion law σ(τ) with analytic derivatives.

    Attributes
    ----------
    name : str
        Law name.
    peak_velocity, peak_acceleration, peak_jerk : float
        Maxima over τ ∈ [0, 1] of ``|σ′|``, ``|σ″|``, ``|σ‴|`` (the jerk peak is the
        interior value; see ``jerk_bounded``).
    jerk_bounded : bool
        False when the acceleration steps at the ends from rest (cubic, harmonic): the
        jerk is then unbounded (a Dirac) at τ = 0 and τ = 1.
    critical_points : tuple of float
        Every τ ∈ [0, 1] where σ′, σ″ or σ‴ has an extremum (the ends and the interior
        roots of σ″, σ‴ and σ⁗), so :meth:`extrema` is exact.

    Examples
    --------
    A quintic over h = 1 rad in T = 2 s peaks at ``h·σ′max/T`` = 15/16 rad/s at t = 1 s:

    >>> law = LAWS["quintic"]
    >>> law.peak_velocity / 2.0, float(law.evaluate(0.5).sd) / 2.0
    (0.9375, 0.9375)
    """

    name: str
    peak_velocity: float
    peak_acceleration: float
    peak_jerk: float
    jerk_bounded: bool
    critical_points: tuple[float, ...] = (0.0, 1.0)

    def extrema(self, order: int) -> LawExtrema:
        """Signed minimum and maximum of σ⁽ⁿ⁾ on [0, 1] and where they are attained.

        Parameters
        ----------
        order : int
            0 (σ), 1 (σ′), 2 (σ″) or 3 (σ‴).

        Returns
        -------
        LawExtrema
            ``(low, high, tau_low, tau_high)`` (dimensionless).

        Raises
        ------
        InvalidInput
            ``order`` not in 0–3.

        Examples
        --------
        >>> LAWS["cubic"].extrema(2)
        LawExtrema(low=-6.0, high=6.0, tau_low=1.0, tau_high=0.0)
        """
        if isinstance(order, bool) or order not in (0, 1, 2, 3):
            raise InvalidInput(f"`order` must be 0, 1, 2 or 3, got {order!r}")
        tau = np.asarray(self.critical_points)
        values = self.evaluate(tau)[order]
        lo, hi = int(np.argmin(values)), int(np.argmax(values))
        return LawExtrema(float(values[lo]), float(values[hi]), float(tau[lo]), float(tau[hi]))

    def evaluate(self, tau: ArrayLike) -> LawValues:
        """``(σ, σ′, σ″, σ‴)`` at ``tau`` (clamped to [0, 1]); arrays of ``tau``'s shape.

        Parameters
        ----------
        tau : array_like
            Normalised time ``t/T`` (dimensionless).

        Returns
        -------
        LawValues
            σ, σ′, σ″, σ‴ (derivatives with respect to τ).

        Examples
        --------
        >>> float(LAWS["cubic"].evaluate(0.5).sd)
        1.5
        """
        x = np.clip(np.asarray(tau, dtype=np.float64), 0.0, 1.0)
        # Every law here is point-symmetric, σ(1 − τ) = 1 − σ(τ); evaluating the second
        # half from the mirrored first half keeps σ monotonic and exact near τ = 1.
        upper = x > 0.5
        s, sd, sdd, sddd = _EVALUATORS[self.name](np.where(upper, 1.0 - x, x))
        return LawValues(np.where(upper, 1.0 - s, s), sd, np.where(upper, -sdd, sdd), sddd)


def _cubic(x: FloatArray) -> tuple[FloatArray, ...]:
    return (x * x * (3.0 - 2.0 * x), 6.0 * x * (1.0 - x), 6.0 - 12.0 * x, np.full_like(x, -12.0))


def _quintic(x: FloatArray) -> tuple[FloatArray, ...]:
    x2 = x * x
    return (
        x2 * x * (10.0 + x * (-15.0 + 6.0 * x)),
        30.0 * x2 * (1.0 - x) ** 2,
        60.0 * x * (1.0 + x * (-3.0 + 2.0 * x)),
        60.0 + x * (-360.0 + 360.0 * x),
    )


def _septic(x: FloatArray) -> tuple[FloatArray, ...]:
    # σ = 35τ⁴ − 84τ⁵ + 70τ⁶ − 20τ⁷: zero velocity, acceleration and jerk at both ends.
    x2 = x * x
    u = 1.0 - x
    return (
        x2 * x2 * (35.0 + x * (-84.0 + x * (70.0 - 20.0 * x))),
        140.0 * x2 * x * u**3,
        420.0 * x2 * u * u * (1.0 - 2.0 * x),
        840.0 * x * u * (1.0 + x * (-5.0 + 5.0 * x)),
    )


def _harmonic(x: FloatArray) -> tuple[FloatArray, ...]:
    a = _PI * x
    return (
        0.5 * (1.0 - np.cos(a)),
        0.5 * _PI * np.sin(a),
        0.5 * _PI**2 * np.cos(a),
        -0.5 * _PI**3 * np.sin(a),
    )


def _cycloidal(x: FloatArray) -> tuple[FloatArray, ...]:
    a = 2.0 * _PI * x
    return (
        x - np.sin(a) / (2.0 * _PI),
        1.0 - np.cos(a),
        2.0 * _PI * np.sin(a),
        4.0 * _PI**2 * np.cos(a),
    )


_EVALUATORS = {
    "cubic": _cubic,
    "quintic": _quintic,
    "septic": _septic,
    "harmonic": _harmonic,
    "cycloidal": _cycloidal,
}

_R3, _R5, _R15 = math.sqrt(3.0), math.sqrt(5.0), math.sqrt(15.0)

LAWS: dict[str, NormalizedLaw] = {
    # cubic 3τ² − 2τ³: σ′max = 3/2 (τ = ½), σ″max = 6 (τ = 0), σ‴ = −12.
    "cubic": NormalizedLaw("cubic", 1.5, 6.0, 12.0, jerk_bounded=False, critical_points=(0.0, 0.5, 1.0)),
    # quintic: σ′max = 15/8 (τ = ½), σ″max = 10√3/3 (τ = ½ − √3/6), σ‴max = 60 (τ = 0, 1).
    "quintic": NormalizedLaw("quintic", 15.0 / 8.0, 10.0 * _R3 / 3.0, 60.0, jerk_bounded=True,
                             critical_points=(0.0, 0.5 - _R3 / 6.0, 0.5, 0.5 + _R3 / 6.0, 1.0)),
    # septic: σ′max = 35/16 (τ = ½), σ″max = 84√5/25 (τ = (5 ∓ √5)/10), σ‴max = 105/2 (τ = ½);
    # σ⁗ vanishes at ½ and (5 ∓ √15)/10.
    "septic": NormalizedLaw("septic", 35.0 / 16.0, 84.0 * _R5 / 25.0, 52.5, jerk_bounded=True,
                            critical_points=(0.0, (5.0 - _R15) / 10.0, (5.0 - _R5) / 10.0, 0.5,
                                             (5.0 + _R5) / 10.0, (5.0 + _R15) / 10.0, 1.0)),
    # harmonic (1 − cos πτ)/2: σ′max = π/2, σ″max = π²/2 (ends, steps from rest), σ‴max = π³/2.
    "harmonic": NormalizedLaw("harmonic", _PI / 2.0, _PI**2 / 2.0, _PI**3 / 2.0, jerk_bounded=False,
                              critical_points=(0.0, 0.5, 1.0)),
    # cycloidal τ − sin(2πτ)/2π: σ′max = 2 (τ = ½), σ″max = 2π (τ = ¼), σ‴max = 4π² (ends).
    "cycloidal": NormalizedLaw("cycloidal", 2.0, 2.0 * _PI, 4.0 * _PI**2, jerk_bounded=True,
                               critical_points=(0.0, 0.25, 0.5, 0.75, 1.0)),
}


def get_law(name: str) -> NormalizedLaw:
    """The normalised law called ``name``.

    Parameters
    ----------
    name : str
        One of ``cubic``, ``quintic``, ``septic``, ``harmonic``, ``cycloidal``.

    Returns
    -------
    NormalizedLaw

    Raises
    ------
    InvalidInput
        An unknown name (the message lists the valid ones).

    Examples
    --------
    >>> get_law("quintic").peak_velocity
    1.875
    """
    try:
        return LAWS[name]
    except (KeyError, TypeError):
        raise InvalidInput(f"unknown law {name!r}; choose one of: {', '.join(LAWS)}") from None
