"""Coordination of the two base curves by arc length ([ZhaChen, §5, eqs. 22–24]).

Each base curve is driven by its own arc length, ``l1(t)`` and ``l2(t)``, under a motion
law σ(τ) (τ = t / T): both start together and arrive together, so corresponding points
``P = r1(l1(t))`` and ``Q = r2(l2(t))`` are known at every instant. The laws:

- ``uniform``: σ = τ (constant speed, steps in speed at the ends);
- ``constant_acceleration``: accelerate over the first half, decelerate over the second
  (σ = 2τ², then 1 − 2(1 − τ)²);
- ``trapezoidal``: constant acceleration for a fraction ``ta`` of T, uniform motion,
  constant deceleration for ``ta`` (ta ∈ (0, ½]).

Base curves may be :class:`~motionstack.cartesian.Path` objects (exact arc length) or any
:class:`~motionstack.cartesian.BaseCurve` (arc length tabulated on 2049 points and inverted
by interpolation).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..cartesian import Path, PoseRuledSurface, as_base_curve
from ..errors import InvalidInput
from ..validation import FloatArray, as_positive_scalar, as_times, check_choice

__all__ = ["MOTION_LAWS", "CoordinatedCurve", "MotionLaw", "coordinate", "corresponding_points"]

MOTION_LAWS = ("uniform", "constant_acceleration", "trapezoidal")


@dataclass(frozen=True, slots=True)
class MotionLaw:
    """A normalised law σ(τ) on [0, 1] with σ(0) = 0, σ(1) = 1 and its derivatives."""

    name: str
    ta: float = 0.25

    def __post_init__(self) -> None:
        check_choice("law", self.name, MOTION_LAWS)
        if not 0 < self.ta <= 0.5:
            raise InvalidInput(f"`ta` (acceleration fraction) must be in (0, 0.5], got {self.ta!r}")

    def __call__(self, tau: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """σ, dσ/dτ, d²σ/dτ² at τ (clipped to [0, 1])."""
        x = np.clip(tau, 0.0, 1.0)
        if self.name == "uniform":
            return x, np.ones_like(x), np.zeros_like(x)
        if self.name == "constant_acceleration":
            first = x < 0.5
            s = np.where(first, 2 * x * x, 1 - 2 * (1 - x) ** 2)
            return s, np.where(first, 4 * x, 4 * (1 - x)), np.where(first, 4.0, -4.0)
        ta = self.ta
        v = 1.0 / (1.0 - ta)                      # peak speed so that the area is 1
        a = v / ta
        s = np.where(x < ta, 0.5 * a * x * x,
                     np.where(x <= 1 - ta, 0.5 * a * ta * ta + v * (x - ta), 1 - 0.5 * a * (1 - x) ** 2))
        sd = np.where(x < ta, a * x, np.where(x <= 1 - ta, v, a * (1 - x)))
        sdd = np.where(x < ta, a, np.where(x <= 1 - ta, 0.0, -a))
        return s, sd, sdd


class _ArcLength:
    """Arc-length parametrisation of a base curve: points and derivatives by arc length."""

    def __init__(self, name: str, curve: object) -> None:
        if isinstance(curve, Path):
            self.path, self.length = curve, float(curve.length)
            return
        self.path = None
        bc = as_base_curve(name, curve)
        t0, t1 = bc.domain
        t = np.linspace(t0, t1, 2049)
        speed = np.linalg.norm(bc.evaluate(t)[1], axis=1)
        s = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(t))])
        if np.any(np.diff(s) <= 0):
            raise InvalidInput(f"`{name}` stops somewhere (zero speed): arc length cannot drive it")
        self.curve, self.t, self.s, self.length = bc, t, s, float(s[-1])

    def derivatives(self, s: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """r, dr/ds, d²r/ds² at arc lengths s, each (N, 3)."""
        if self.path is not None:
            out = self.path.derivatives(s)
            return tuple(np.pad(x, ((0, 0), (0, 3 - x.shape[1]))) for x in out)  # type: ignore[return-value]
        t = np.interp(s, self.s, self.t)
        r, rd, rdd = self.curve.evaluate(t)
        sp = np.linalg.norm(rd, axis=1, keepdims=True)
        tan = rd / sp
        # d²r/ds² = (r̈ − (r̈·T)T) / |ṙ|²
        return r, tan, (rdd - np.einsum("ij,ij->i", rdd, tan)[:, None] * tan) / sp**2


class CoordinatedCurve:
    """One base curve driven by its arc length ``l(t) = L σ(t / T)`` — a BaseCurve on [0, T]."""

    def __init__(self, arc: _ArcLength, law: MotionLaw, duration: float) -> None:
        self.arc, self.law, self.duration = arc, law, duration
        self.domain = (0.0, duration)

    def lengths(self, t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """l, l̇, l̈ at t (m, m/s, m/s²)."""
        T, L = self.duration, self.arc.length
        s, sd, sdd = self.law(np.asarray(t, float) / T)
        return L * s, L * sd / T, L * sdd / T**2

    def evaluate(self, t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """(r, ṙ, r̈) at t: ṙ = r′ l̇, r̈ = r″ l̇² + r′ l̈."""
        length, ld, ldd = self.lengths(t)
        r, r1, r2 = self.arc.derivatives(length)
        return r, r1 * ld[:, None], r2 * (ld * ld)[:, None] + r1 * ldd[:, None]


def coordinate(r1: object, r2: object, duration: float, *, law: str = "uniform", law2: str | None = None,
               ta: float = 0.25) -> tuple[PoseRuledSurface, CoordinatedCurve, CoordinatedCurve]:
    """Drive the two base curves by arc length and return the coordinated pose ruled surface.

    Parameters
    ----------
    r1, r2 : Path or BaseCurve
        Tool-point curve P and tool-axis curve Q (e.g. line–line, line–arc, arc–arc).
    duration : float
        T, s: both curves start at 0 and end at T.
    law, law2 : str
        Motion laws of l1 and l2 (``law2`` defaults to ``law``), from :data:`MOTION_LAWS`.
    ta : float
        Acceleration fraction of the trapezoidal law.

    Returns
    -------
    (PoseRuledSurface, CoordinatedCurve, CoordinatedCurve)
        The surface on t ∈ [0, T] and the two driven curves (their ``lengths(t)`` give
        l1(t), l2(t)).

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.cartesian import Line, Arc
    >>> surf, c1, c2 = coordinate(Line([0, 0, 0], [1, 0, 0]), Line([0, 0, 0.2], [1, 0, 0.2]), 2.0,
    ...                           law="constant_acceleration")
    >>> float(c1.lengths(np.array([1.0]))[0][0])     # half way in time, half way in length
    0.5
    """
    T = as_positive_scalar("duration", duration)
    law1 = MotionLaw(law, ta)
    second = MotionLaw(law if law2 is None else law2, ta)
    a1, a2 = _ArcLength("r1", r1), _ArcLength("r2", r2)
    for name, a in (("r1", a1), ("r2", a2)):
        if not a.length > 0:
            raise InvalidInput(f"`{name}` has zero length: nothing to coordinate")
    c1, c2 = CoordinatedCurve(a1, law1, T), CoordinatedCurve(a2, second, T)
    return PoseRuledSurface(c1, c2), c1, c2


def corresponding_points(surface: PoseRuledSurface, t: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """P(t) and Q(t) of a coordinated surface at times ``t`` (s), each (N, 3)."""
    times, _ = as_times("t", t)
    p, _, _, phi, _, _ = surface.base_points(times)
    return p, p + phi
