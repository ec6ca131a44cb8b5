"""Timing laws s(t) for a vehicle path under the base's Cartesian limits and a car's steering rate.

Along a geometric path the inputs are ``v = ṽ(s)·ṡ`` and ``ω = ω̃(s)·ṡ`` ([Chowdhury, Q. 1]).
The limits are the base's Cartesian ones, a :class:`~motionstack.limits.CartesianLimits`:
``linear_velocity`` bounds |v| (m/s), ``linear_acceleration`` |v̇| (m/s²),
``angular_velocity`` the yaw rate |θ̇| (rad/s) and ``angular_acceleration`` |θ̈| (rad/s²);
the one bound that is not Cartesian, a car's steering rate |φ̇| (rad/s, its second
input), is ``steering_velocity``. ``None`` = unbounded.

* :func:`uniform_timing` — s = t/T with the shortest T that keeps every bounded quantity
  within its bound (with s = t/T, v̇ = ṽ′/T², so T ≥ √(max|ṽ′|/a)).
* :func:`time_optimal_timing` — the fastest non-uniform s(t). With velocity bounds only,
  ṡ(s) = min over the bounds of bound/|input per unit s| (closed form). With acceleration
  bounds, each is linear in (s̈, ṡ²): ``|ṽ s̈ + ṽ′ ṡ²| ≤ a``; the phase-plane profile
  x(s) = ṡ² is the minimum of a forward pass (maximum s̈) from rest and a backward pass
  (minimum s̈) to rest, capped by the velocity curve — the 1-D case of time-optimal path
  parameterisation; it can later share the machinery of ``motionstack.dynamics``.

Examples
--------
>>> import numpy as np
>>> from motionstack.limits import CartesianLimits
>>> from motionstack.mobile import Unicycle, plan_path, uniform_timing, time_optimal_timing
>>> path = plan_path(Unicycle(), [0, 0, 0], [4, 0, 0])
>>> base = CartesianLimits(linear_velocity=2.0, angular_velocity=1.0)
>>> round(uniform_timing(path, base).duration, 9)
2.0
>>> round(time_optimal_timing(path, base).duration, 6)
2.0
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput, LimitViolation
from ..limits import CartesianLimits
from ..validation import FloatArray, as_float_array, as_positive_scalar
from .flat_path import FlatPath
from .models import CarLike

__all__ = ["TabulatedTiming", "UniformTiming", "path_peaks", "realised_ratio", "time_optimal_timing",
           "uniform_timing"]

_PEAK_GRID = 4097
_CHECKS_PER_INTERVAL = 8   # realised-input checks per grid interval of a tabulated timing
_TIGHTENINGS = 8


@dataclass(frozen=True, slots=True)
class UniformTiming:
    """s = t/T on [0, T]."""

    duration: float

    def evaluate(self, t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """(s, ṡ, s̈) at times t (clamped to [0, T])."""
        tt = np.clip(t, 0.0, self.duration)
        inside = (t >= 0.0) & (t <= self.duration)
        return tt / self.duration, np.where(inside, 1.0 / self.duration, 0.0), np.zeros_like(tt)


@dataclass(frozen=True, slots=True, eq=False)
class TabulatedTiming:
    """s(t) piecewise quadratic: constant s̈ between grid points ``s`` reached at times ``t``."""

    s: FloatArray
    t: FloatArray
    sdot: FloatArray

    @property
    def duration(self) -> float:
        return float(self.t[-1])

    def evaluate(self, t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """(s, ṡ, s̈) at times t (clamped to [0, T]; ṡ = s̈ = 0 outside)."""
        tt = np.clip(t, 0.0, self.duration)
        i = np.clip(np.searchsorted(self.t, tt, side="right") - 1, 0, self.t.size - 2)
        dt = np.diff(self.t)
        acc = np.diff(self.sdot) / np.where(dt > 0, dt, 1.0)
        tau = tt - self.t[i]
        s = self.s[i] + self.sdot[i] * tau + 0.5 * acc[i] * tau**2
        sd = self.sdot[i] + acc[i] * tau
        inside = (t >= 0.0) & (t <= self.duration)
        return np.clip(s, 0.0, 1.0), np.where(inside, sd, 0.0), np.where(inside, acc[i], 0.0)


Row = tuple[str, FloatArray, float | None, float | None]


def _per_unit_s(path: FlatPath, cartesian: CartesianLimits, steering_velocity: float | None,
                s: FloatArray) -> list[Row]:
    """(name, quantity per unit s, velocity bound, acceleration bound) of every bounded quantity.

    The unicycle-like models' second input is the yaw rate; a car's is the steering rate,
    and its yaw rate θ′(s) is a quantity of its own.
    """
    v, w = path.inputs(s)
    out: list[Row] = [("v", v, cartesian.linear_velocity, cartesian.linear_acceleration)]
    yaw = (cartesian.angular_velocity, cartesian.angular_acceleration)
    if isinstance(path.model, CarLike):
        if steering_velocity is not None:
            out.append(("steering_velocity", w, steering_velocity, None))
        if yaw != (None, None):
            out.append(("yaw_rate", path.yaw_rate(s), *yaw))
    elif yaw != (None, None):
        out.append(("omega", w, *yaw))
    return out


def _peak(f, n: int = _PEAK_GRID) -> tuple[float, float]:  # noqa: ANN001
    """max |f(s)| on [0, 1] and where: a dense grid, then two zooms of 129 points around the maximum.

    Resolution in s ≈ 1/(4096·64·64) ≈ 6e-8, so the peak value is exact to ~1e-14 relative
    for the smooth functions of a polynomial path.
    """
    grid = np.linspace(0.0, 1.0, n)
    vals = np.abs(f(grid))
    j = int(np.argmax(vals))
    best, where = float(vals[j]), float(grid[j])
    half = 1.0 / (n - 1)
    for _ in range(2):
        zoom = np.clip(np.linspace(where - half, where + half, 129), 0.0, 1.0)
        zv = np.abs(f(zoom))
        k = int(np.argmax(zv))
        if zv[k] > best:
            best, where = float(zv[k]), float(zoom[k])
        half /= 64.0
    return best, where


def path_peaks(path: FlatPath, *, derivatives: bool = True) -> dict[str, float]:
    """Peaks over s of |ṽ|, |ω̃|, |θ′|, |φ| and (optionally) of |ṽ′|, |ω̃′|, |θ″| (per unit s).

    Keys ``v, omega, yaw_rate, steering`` and ``dv, domega, dyaw_rate``; ``omega`` is the
    model's second input (a car's steering rate), ``yaw_rate`` the heading's rate.
    """
    eps = 1e-6

    def deriv(k: int):  # noqa: ANN202
        def f(s: FloatArray) -> FloatArray:
            a, b = np.clip(s - eps, 0, 1), np.clip(s + eps, 0, 1)
            return (path.inputs(b)[k] - path.inputs(a)[k]) / (b - a)
        return f

    def dyaw(s: FloatArray) -> FloatArray:
        a, b = np.clip(s - eps, 0, 1), np.clip(s + eps, 0, 1)
        return (path.yaw_rate(b) - path.yaw_rate(a)) / (b - a)

    out = {
        "v": _peak(lambda s: path.inputs(s)[0])[0],
        "omega": _peak(lambda s: path.inputs(s)[1])[0],
        "yaw_rate": _peak(path.yaw_rate)[0],
        "steering": _peak(path.steering)[0],
    }
    if derivatives:
        out["dv"] = _peak(deriv(0))[0]
        out["domega"] = _peak(deriv(1))[0]
        out["dyaw_rate"] = _peak(dyaw)[0]
    return out


#: path_peaks' keys of each bounded quantity: (its peak, the peak of its derivative)
_PEAK_KEYS = {"v": ("v", "dv"), "omega": ("omega", "domega"), "steering_velocity": ("omega", "domega"),
              "yaw_rate": ("yaw_rate", "dyaw_rate")}


def uniform_timing(path: FlatPath, cartesian: CartesianLimits, *, steering_velocity: float | None = None) -> UniformTiming:
    """The shortest uniform duration T (s) for which the path respects the limits.

    Parameters
    ----------
    path : FlatPath
    cartesian : CartesianLimits
        The base's limits: |v| ≤ ``linear_velocity`` (m/s), |v̇| ≤ ``linear_acceleration``
        (m/s²), yaw rate |θ̇| ≤ ``angular_velocity`` (rad/s), |θ̈| ≤ ``angular_acceleration``
        (rad/s²); ``None`` = unbounded.
    steering_velocity : float, optional
        A car's steering-rate bound |φ̇|, rad/s (its second input). Cars only.

    Raises
    ------
    InvalidInput
        If ``path`` is not a FlatPath, ``cartesian`` not a CartesianLimits, or
        ``steering_velocity`` is not > 0 or given for a vehicle without steering.
    """
    steering_velocity = _check(path, cartesian, steering_velocity)
    probe = _per_unit_s(path, cartesian, steering_velocity, np.zeros(1))
    pk = path_peaks(path, derivatives=any(amax is not None for *_, amax in probe))
    need = []
    for name, _, vmax, amax in probe:
        peak, dpeak = _PEAK_KEYS[name]
        if vmax is not None:
            need.append(pk[peak] / vmax)
        if amax is not None:
            need.append(np.sqrt(pk[dpeak] / amax))
    T = float(max(need))
    if not np.isfinite(T) or T <= 0.0:  # pragma: no cover - a validated path always moves
        raise InvalidInput(f"cannot time {path!r}: duration {T!r}")
    return UniformTiming(T)


def _check(path: FlatPath, cartesian: CartesianLimits, steering_velocity: float | None) -> float | None:
    """Check the arguments of a timing; returns ``steering_velocity`` as a float (or None)."""
    if not isinstance(path, FlatPath):
        raise InvalidInput(f"`path` must be a FlatPath (from plan_path), got {type(path).__name__}")
    return check_limits(path.model, cartesian, steering_velocity)


def check_limits(model: object, cartesian: CartesianLimits, steering_velocity: float | None) -> float | None:
    """Check a vehicle's limits: a CartesianLimits, and a steering rate > 0 for a car only."""
    if not isinstance(cartesian, CartesianLimits):
        raise InvalidInput("`cartesian` must be a CartesianLimits(linear_velocity=…, angular_velocity=…) "
                           f"(motionstack.limits), got {type(cartesian).__name__}")
    if steering_velocity is None:
        return None
    if not isinstance(model, CarLike):
        raise InvalidInput(f"`steering_velocity` bounds a car's steering; a {getattr(model, 'name', model)!r} has none — "
                           "bound its yaw rate with the CartesianLimits' `angular_velocity`")
    return as_positive_scalar("steering_velocity", steering_velocity)


def _scaled(cartesian: CartesianLimits, factor: float) -> CartesianLimits:
    """Every bound of ``cartesian`` times ``factor``."""
    return replace(cartesian, **{f.name: getattr(cartesian, f.name) * factor for f in fields(cartesian)
                                 if getattr(cartesian, f.name) is not None})


def _passes(ds: float, xcap: FloatArray, lo_a: FloatArray, lo_b: FloatArray, hi_a: FloatArray,
            hi_b: FloatArray) -> FloatArray:
    """Rest-to-rest phase-plane passes on x = ṡ².

    Constraint k allows s̈ ∈ [lo_a[k] + lo_b[k]·x, hi_a[k] + hi_b[k]·x] at each grid point
    (arrays (K, N)); the forward pass takes the largest admissible s̈, the backward pass
    the smallest, both capped by ``xcap``. Sequential by nature: one step per grid point.
    """
    n = xcap.size
    x = xcap.copy()
    x[0] = 0.0
    for i in range(n - 1):
        hi = float(np.min(hi_a[:, i] + hi_b[:, i] * x[i]))
        x[i + 1] = min(x[i + 1], max(x[i] + 2.0 * ds * hi, 0.0))
    x[-1] = 0.0
    for i in range(n - 1, 0, -1):
        lo = float(np.max(lo_a[:, i] + lo_b[:, i] * x[i]))
        x[i - 1] = min(x[i - 1], max(x[i] - 2.0 * ds * lo, 0.0))
    return x


def time_optimal_timing(path: FlatPath, cartesian: CartesianLimits, *, steering_velocity: float | None = None,
                        samples: int = 2001) -> TabulatedTiming:
    """The fastest s(t) along ``path`` under the limits (rest to rest when accelerations are bounded).

    Reachability passes on the grid give the time-optimal profile of the grid problem; the
    realised inputs are then checked at :data:`_CHECKS_PER_INTERVAL` points of every grid
    interval (the grid's constant-s̈ steps can overshoot between its points by O(1/samples)),
    and where they exceed a bound the bounds are tightened by the overshoot and the profile
    recomputed, so the returned timing respects every bound at every instant checked.

    Parameters
    ----------
    path : FlatPath
    cartesian : CartesianLimits
        The base's limits (as in :func:`uniform_timing`).
    steering_velocity : float, optional
        A car's steering-rate bound, rad/s.
    samples : int
        Grid points in s (≥ 11). The duration is within O(1/samples) of the optimum.

    Returns
    -------
    TabulatedTiming

    Raises
    ------
    InvalidInput
        Bad ``path``, ``cartesian``, ``steering_velocity`` or ``samples``.
    LimitViolation
        The tightening did not converge (not seen in practice; the message is a reproducer).
    """
    steering_velocity = _check(path, cartesian, steering_velocity)
    if not isinstance(samples, int | np.integer) or samples < 11:
        raise InvalidInput(f"`samples` must be an integer ≥ 11, got {samples!r}")
    used, used_steering = cartesian, steering_velocity
    for _ in range(_TIGHTENINGS):
        timing = _grid_timing(path, used, used_steering, int(samples))
        ratio = realised_ratio(path, cartesian, timing, steering_velocity=steering_velocity)
        if ratio <= 1.0 + 1e-9:
            return timing
        f = (1.0 - 1e-6) / ratio
        used = _scaled(used, f)
        used_steering = None if used_steering is None else used_steering * f
    raise LimitViolation(f"time_optimal_timing({path!r}, {cartesian!r}, steering_velocity={steering_velocity!r}, "
                         f"samples={samples}): the realised inputs still exceed the bounds by a factor "
                         f"{ratio:.9g} after {_TIGHTENINGS} tightenings")


def realised_ratio(path: FlatPath, cartesian: CartesianLimits, timing: TabulatedTiming | UniformTiming, *,
                   steering_velocity: float | None = None) -> float:
    """Largest ratio of a realised quantity (v, yaw rate, steering rate, and their rates) to its bound.

    Evaluated at :data:`_CHECKS_PER_INTERVAL` points per grid interval of a tabulated timing
    (or on 20,001 points of a uniform one), both ends included.
    """
    n = (timing.s.size - 1) * _CHECKS_PER_INTERVAL + 1 if isinstance(timing, TabulatedTiming) else 20_001
    t = np.linspace(0.0, timing.duration, n)
    if isinstance(timing, TabulatedTiming):
        t = np.union1d(t, timing.t)
    s, sd, sdd = timing.evaluate(t)
    eps = 1e-6
    lo, hi = np.clip(s - eps, 0, 1), np.clip(s + eps, 0, 1)
    steering_velocity = _check(path, cartesian, steering_velocity)
    worst = 0.0
    for (_, f, vmax, amax), (_, fa, _, _), (_, fb, _, _) in zip(
            _per_unit_s(path, cartesian, steering_velocity, s), _per_unit_s(path, cartesian, steering_velocity, lo),
            _per_unit_s(path, cartesian, steering_velocity, hi), strict=True):
        if vmax is not None:
            worst = max(worst, float(np.max(np.abs(f * sd))) / vmax)
        if amax is not None:
            fp = (fb - fa) / np.where(hi > lo, hi - lo, 1.0)
            worst = max(worst, float(np.max(np.abs(fp * sd**2 + f * sdd))) / amax)
    return worst


def _grid_timing(path: FlatPath, cartesian: CartesianLimits, steering_velocity: float | None,
                 samples: int) -> TabulatedTiming:
    """The reachability passes of :func:`time_optimal_timing` on ``samples`` grid points."""
    s = np.linspace(0.0, 1.0, int(samples))
    ds = float(s[1] - s[0])
    rows = _per_unit_s(path, cartesian, steering_velocity, s)
    big = 1e300
    xcap = np.full(s.size, big)
    for _, f, vmax, _ in rows:
        if vmax is None:
            continue
        af = np.abs(f)
        xcap = np.minimum(xcap, np.where(af > 0, (vmax / np.where(af > 0, af, 1.0)) ** 2, big))
    eps = 1e-6
    shifted = (_per_unit_s(path, cartesian, steering_velocity, np.clip(s - eps, 0, 1)),
               _per_unit_s(path, cartesian, steering_velocity, np.clip(s + eps, 0, 1)))
    accel = [(f, shifted[0][k][1], shifted[1][k][1], amax)
             for k, (_, f, _, amax) in enumerate(rows) if amax is not None]
    if not accel:
        x = xcap
    else:
        sa, sb = np.clip(s - eps, 0, 1), np.clip(s + eps, 0, 1)
        rows_lo, rows_hi = [], []
        for f, fa, fb, amax in accel:
            fp = (fb - fa) / (sb - sa)
            # |f s̈ + f′ x| ≤ a  →  s̈ ∈ [(−a − f′x)/f, (a − f′x)/f] for f > 0 (ends swapped for f < 0);
            # where f ≈ 0 the bound acts on x alone: x ≤ a/|f′|
            tiny = np.abs(f) < 1e-12
            fs = np.where(tiny, 1.0, f)
            la, ha = -amax / np.abs(fs), amax / np.abs(fs)
            slope = np.where(tiny, 0.0, -fp / fs)
            rows_lo.append((np.where(tiny, -big, la), slope))
            rows_hi.append((np.where(tiny, big, ha), slope))
            xcap = np.minimum(xcap, np.where(tiny & (np.abs(fp) > 0), amax / np.maximum(np.abs(fp), 1e-300), big))
        lo_a = np.array([r[0] for r in rows_lo])
        lo_b = np.array([r[1] for r in rows_lo])
        hi_a = np.array([r[0] for r in rows_hi])
        hi_b = np.array([r[1] for r in rows_hi])
        x = _passes(ds, np.minimum(xcap, 1e200), lo_a, lo_b, hi_a, hi_b)
    sd = np.sqrt(np.maximum(x, 0.0))
    denom = sd[1:] + sd[:-1]
    if np.any(denom <= 0.0):
        raise InvalidInput(f"cannot time {path!r} under {cartesian!r}, steering_velocity={steering_velocity!r}: "
                           "the path speed vanishes on a segment")
    t = np.concatenate(([0.0], np.cumsum(2.0 * ds / denom)))
    return TabulatedTiming(s=s, t=t, sdot=sd)


def as_times(t: ArrayLike) -> FloatArray:
    """Times as a finite 1-D array (a scalar becomes one sample)."""
    return np.atleast_1d(as_float_array("t", t)).reshape(-1)
