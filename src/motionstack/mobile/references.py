"""Reference motions for tracking: a point zd(t) in the plane with żd(t) and z̈d(t).

The four references of [Chowdhury, Q. 5.5] — line, ellipse, circle, sinusoid — in closed
form, and any planned :class:`MobileTrajectory` or sampled motion (a cubic spline through
the samples). Units: m, s. ``evaluate(t)`` is vectorised and clamps nothing: the analytic
references are defined for every t; sampled ones hold their end point beyond their span.

Examples
--------
>>> import numpy as np
>>> from motionstack.mobile.references import circle
>>> p, pd, pdd = circle(radius=5.0, period=10.0).evaluate(np.array([0.0]))
>>> p.round(6).tolist(), round(float(np.hypot(*pd[0])), 6)
([[5.0, 0.0]], 3.141593)
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import FloatArray, as_float_array, as_positive_scalar, as_vector

__all__ = ["Reference", "line", "circle", "ellipse", "sinusoid", "from_samples", "from_trajectory", "REFERENCE_NAMES"]

REFERENCE_NAMES = ("line", "ellipse", "circle", "sinusoid")
Triple = tuple[FloatArray, FloatArray, FloatArray]


@dataclass(frozen=True, slots=True, eq=False)
class Reference:
    """A planar reference: ``evaluate(t) -> (p, ṗ, p̈)``, each (N, 2), in m, m/s, m/s²."""

    name: str
    function: Callable[[FloatArray], Triple]
    duration: float | None = None

    def evaluate(self, t: ArrayLike) -> Triple:
        tt = np.atleast_1d(as_float_array("t", t)).reshape(-1)
        return self.function(tt)

    def heading(self, t: ArrayLike) -> FloatArray:
        """Direction of motion atan2(ẏd, ẋd), rad."""
        _, pd, _ = self.evaluate(t)
        return np.arctan2(pd[:, 1], pd[:, 0])

    def curvature(self, t: ArrayLike) -> FloatArray:
        """Signed curvature of the reference, 1/m (0 where it stands still)."""
        _, pd, pdd = self.evaluate(t)
        sp = np.hypot(pd[:, 0], pd[:, 1])
        c = pd[:, 0] * pdd[:, 1] - pd[:, 1] * pdd[:, 0]
        return np.where(sp > 1e-12, c / np.maximum(sp, 1e-12) ** 3, 0.0)

    def __repr__(self) -> str:
        span = "" if self.duration is None else f", {self.duration:.4g} s"
        return f"Reference({self.name}{span})"


def _stack(x: FloatArray, y: FloatArray) -> FloatArray:
    return np.stack([x, y], -1)


def line(*, start: ArrayLike = (0.0, 0.0), velocity: ArrayLike = (1.0, 1.0)) -> Reference:
    """p(t) = start + velocity·t (m, m/s); velocity ≠ 0."""
    p0 = as_vector("start", start, size=2)
    v = as_vector("velocity", velocity, size=2)
    if not np.any(v):
        raise InvalidInput("`velocity` of a line reference must be non-zero, got (0, 0)")

    def f(t: FloatArray) -> Triple:
        n = t.size
        return p0 + np.outer(t, v), np.tile(v, (n, 1)), np.zeros((n, 2))

    return Reference("line", f)


def ellipse(*, center: ArrayLike = (0.0, 0.0), a: float = 5.0, b: float = 8.0, period: float = 20.0) -> Reference:
    """p(t) = center + (a cos ωt, b sin ωt), ω = 2π/period (semi-axes m, period s), counter-clockwise."""
    c = as_vector("center", center, size=2)
    aa, bb = as_positive_scalar("a", a), as_positive_scalar("b", b)
    w = 2 * np.pi / as_positive_scalar("period", period)

    def f(t: FloatArray) -> Triple:
        ct, st = np.cos(w * t), np.sin(w * t)
        return (c + _stack(aa * ct, bb * st), _stack(-aa * w * st, bb * w * ct),
                _stack(-aa * w * w * ct, -bb * w * w * st))

    return Reference("ellipse", f)


def circle(*, center: ArrayLike = (0.0, 0.0), radius: float = 5.0, period: float = 20.0) -> Reference:
    """An ellipse with equal semi-axes ``radius`` (m)."""
    r = as_positive_scalar("radius", radius)
    e = ellipse(center=center, a=r, b=r, period=period)
    return Reference("circle", e.function)


def sinusoid(*, speed: float = 1.0, amplitude: float = 1.0, wavelength: float = 2 * np.pi,
             start: ArrayLike = (0.0, 0.0)) -> Reference:
    """p(t) = start + (speed·t, amplitude·sin(2π·speed·t/wavelength)) (m/s, m, m)."""
    v = as_positive_scalar("speed", speed)
    amp = as_float_array("amplitude", amplitude)
    k = 2 * np.pi / as_positive_scalar("wavelength", wavelength)
    p0 = as_vector("start", start, size=2)

    def f(t: FloatArray) -> Triple:
        x = v * t
        return (p0 + _stack(x, amp * np.sin(k * x)), _stack(np.full_like(t, v), amp * k * v * np.cos(k * x)),
                _stack(np.zeros_like(t), -amp * (k * v) ** 2 * np.sin(k * x)))

    return Reference("sinusoid", f)


def from_samples(t: ArrayLike, x: ArrayLike, y: ArrayLike, *, name: str = "samples") -> Reference:
    """A reference through sampled points (a C² cubic spline of x(t), y(t); held constant beyond the span).

    Raises
    ------
    InvalidInput
        Fewer than 4 samples, mismatched lengths, times not strictly increasing.
    """
    from scipy.interpolate import CubicSpline

    tt = as_float_array("t", t, ndim=1)
    xx, yy = as_float_array("x", x, ndim=1), as_float_array("y", y, ndim=1)
    if not (tt.size == xx.size == yy.size):
        raise InvalidInput(f"`t`, `x`, `y` must have the same length, got {tt.size}, {xx.size}, {yy.size}")
    if tt.size < 4:
        raise InvalidInput(f"a sampled reference needs at least 4 samples, got {tt.size}")
    bad = np.flatnonzero(np.diff(tt) <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        raise InvalidInput(f"`t` must be strictly increasing: t[{i}] = {tt[i]!r} after t[{i - 1}] = {tt[i - 1]!r}")
    spl = CubicSpline(tt - tt[0], np.column_stack([xx, yy]), bc_type="natural")
    span = float(tt[-1] - tt[0])

    def f(t: FloatArray) -> Triple:
        inside = ((t >= 0) & (t <= span))[:, None]
        tc = np.clip(t, 0.0, span)
        return spl(tc), np.where(inside, spl(tc, 1), 0.0), np.where(inside, spl(tc, 2), 0.0)

    return Reference(name, f, duration=span)


def from_trajectory(trajectory: object, *, n: int | None = None) -> Reference:
    """The rear-axle / centre position of a planned :class:`MobileTrajectory` as a reference.

    Position and its derivatives are exact (chain rule on the flat outputs): ṗ = r′ṡ,
    p̈ = r″ṡ² + r′s̈.
    """
    from .trajectory import MobileTrajectory

    if not isinstance(trajectory, MobileTrajectory):
        raise InvalidInput(f"`trajectory` must be a MobileTrajectory, got {type(trajectory).__name__}")
    path, timing = trajectory.path, trajectory.timing

    def f(t: FloatArray) -> Triple:
        s, sd, sdd = timing.evaluate(t)
        d1 = path.flat(s, order=1)
        return path.flat(s), d1 * sd[:, None], path.flat(s, order=2) * (sd**2)[:, None] + d1 * sdd[:, None]

    return Reference("planned", f, duration=trajectory.duration)
