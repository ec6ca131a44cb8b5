"""Flat-output planning: Cartesian polynomials x(s), y(s), s ∈ [0, 1], between two configurations.

For the unicycle and the car-like vehicle the position (x, y) is a flat output: the heading,
the steering angle and the inputs follow from x(s), y(s) and their derivatives
([Chowdhury, Q. 5]):

* the cubic of [Chowdhury, Q. 5.1], ``x(s) = s³x_f − (s−1)³x_i + α_x s²(s−1) + β_x s(s−1)²``
  (the same for y) with ``α_x = k_f cos θ_f − 3x_f``, ``β_x = k_i cos θ_i + 3x_i``,
  ``α_y = k_f sin θ_f − 3y_f``, ``β_y = k_i sin θ_i + 3y_i``, so that
  ``(x′, y′)(0) = k_i (cos θ_i, sin θ_i)`` and ``(x′, y′)(1) = k_f (cos θ_f, sin θ_f)``;
  ``k_i, k_f`` are the free gains (negated for reverse motion);
* a quintic (``degree=5``) that also imposes the end curvatures, hence the end steering
  angles of a car: ``(x″, y″) = k² tan φ / ℓ · (−sin θ, cos θ)`` at both ends.

With σ = +1 forward, −1 in reverse and r′ = (x′, y′), w = |r′|, c = x′y″ − y′x″:
``θ = atan2(σy′, σx′)``, ``θ′ = c/w²``, ``φ = atan(σℓc/w³)``, ``ṽ = σw`` (rear wheel) or
``σw/cos φ`` (front wheel), ``φ′ = σℓ(c′w² − 3c(x′x″ + y′y″))·w / (w⁶ + ℓ²c²)``.

Examples
--------
>>> import numpy as np
>>> from motionstack.mobile import Unicycle, plan_path
>>> p = plan_path(Unicycle(), [1, 1, np.pi / 2], [4, 4, -np.pi])
>>> np.round(p.configuration(1.0), 9).tolist()     # θ continuous: π/2 → π (≡ −π)
[[4.0, 4.0, 3.141592654]]
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.polynomial import polynomial as P
from numpy.typing import ArrayLike

from ..errors import InvalidInput, LimitViolation, PlanningFailed
from ..validation import FloatArray, as_float_array, as_positive_scalar
from .angles import unwrap_from, wrap_angle
from .models import CarLike, RhombicLike, VehicleModel

__all__ = ["FlatPath", "plan_path"]

_GRID = 2049          # samples of s for peaks and cusp checks
_GAUSS = np.polynomial.legendre.leggauss(64)


@dataclass(frozen=True, slots=True, eq=False)
class FlatPath:
    """A geometric path (no timing) of a vehicle: power-basis coefficients of x(s), y(s).

    Attributes
    ----------
    model : VehicleModel
    cx, cy : ndarray
        Coefficients (ascending powers of s) of x(s), y(s), m.
    sigma : float
        +1 forward, −1 reverse motion.
    start, goal : ndarray
        Requested configurations (x, y, θ[, φ]).
    gains : tuple of float
        (k_i, k_f) magnitudes, m.
    """

    model: VehicleModel
    cx: FloatArray
    cy: FloatArray
    sigma: float
    start: FloatArray
    goal: FloatArray
    gains: tuple[float, float]

    # ---- derivatives of the flat outputs ------------------------------------------------
    def _s(self, s: ArrayLike) -> FloatArray:
        arr = np.atleast_1d(as_float_array("s", s))
        if arr.ndim != 1:
            raise InvalidInput(f"`s` must be a scalar or 1-D, got shape {arr.shape}")
        return np.clip(arr, 0.0, 1.0)

    def flat(self, s: ArrayLike, *, order: int = 0) -> FloatArray:
        """d^order (x, y)/ds^order at ``s`` (clamped to [0, 1]), shape (N, 2)."""
        ss = self._s(s)
        return np.stack([P.polyval(ss, P.polyder(self.cx, order) if order else self.cx),
                         P.polyval(ss, P.polyder(self.cy, order) if order else self.cy)], -1)

    def _parts(self, s: ArrayLike) -> dict[str, FloatArray]:
        d1, d2, d3 = self.flat(s, order=1), self.flat(s, order=2), self.flat(s, order=3)
        w2 = np.einsum("ij,ij->i", d1, d1)
        w = np.sqrt(w2)
        c = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
        cd = d1[:, 0] * d3[:, 1] - d1[:, 1] * d3[:, 0]
        dot = np.einsum("ij,ij->i", d1, d2)
        return {"d1": d1, "w": w, "w2": w2, "c": c, "cd": cd, "dot": dot}

    def heading(self, s: ArrayLike) -> FloatArray:
        """θ(s) in rad, continuous along the path and starting at the wrapped θ_i."""
        ss = self._s(s)
        d1 = self.flat(ss, order=1)
        raw = np.arctan2(self.sigma * d1[:, 1], self.sigma * d1[:, 0])
        # the continuous branch: unwrap on a dense grid (steps ≪ π) anchored at θ_i, then
        # put each exact value on the branch nearest the interpolated continuous heading
        dense = np.linspace(0.0, 1.0, _GRID)
        dd = self.flat(dense, order=1)
        cont = unwrap_from(float(wrap_angle(self.start[2])),
                           np.arctan2(self.sigma * dd[:, 1], self.sigma * dd[:, 0]))
        near = np.interp(ss, dense, cont)
        return raw + 2.0 * np.pi * np.round((near - raw) / (2.0 * np.pi))

    def curvature(self, s: ArrayLike) -> FloatArray:
        """Signed curvature of the traced curve, 1/m (positive: turning left when moving forward)."""
        p = self._parts(s)
        return self.sigma * p["c"] / p["w"] ** 3

    def steering(self, s: ArrayLike) -> FloatArray:
        """φ(s), rad: the car's steering angle, the rhombic vehicle's front wheel angle, else 0."""
        p = self._parts(s)
        m = self.model
        if isinstance(m, CarLike):
            return np.arctan(self.sigma * m.wheelbase * p["c"] / p["w"] ** 3)
        if isinstance(m, RhombicLike):
            return np.arctan(self.sigma * m.half_length * p["c"] / p["w"] ** 3)
        return np.zeros_like(p["w"])

    def yaw_rate(self, s: ArrayLike) -> FloatArray:
        """θ′(s) = dθ/ds, rad per unit s."""
        p = self._parts(s)
        return p["c"] / p["w2"]

    def inputs(self, s: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """Geometric inputs (ṽ(s), ω̃(s)): v = ṽ·ṡ, ω = ω̃·ṡ.

        ṽ is the driving speed per unit s (m): signed, negative in reverse. ω̃ is the
        yaw rate θ′ for the unicycle-like models and the steering rate φ′ for cars.
        """
        p = self._parts(s)
        m = self.model
        v = self.sigma * p["w"]
        if isinstance(m, CarLike):
            ell = m.wheelbase
            g = self.sigma * ell * p["c"] / p["w"] ** 3
            if m.drive == "front":
                v = v * np.sqrt(1.0 + g * g)      # ṽ_front = σw / cos φ
            dphi = self.sigma * ell * (p["cd"] * p["w2"] - 3.0 * p["c"] * p["dot"]) * p["w"] \
                / (p["w2"] ** 3 + (ell * p["c"]) ** 2)
            return v, dphi
        return v, p["c"] / p["w2"]

    def configuration(self, s: ArrayLike) -> FloatArray:
        """(x, y, θ[, φ]) at ``s``, shape (N, n); θ continuous (see :meth:`heading`)."""
        xy = self.flat(s)
        cols = [xy[:, 0], xy[:, 1], self.heading(s)]
        if self.model.has_steering:
            cols.append(self.steering(s))
        return np.stack(cols, -1)

    @property
    def length(self) -> float:
        """Arc length ∫₀¹ |r′(s)| ds, m (64-point Gauss–Legendre, exact to ~1e-12 here)."""
        nodes, weights = _GAUSS
        s = 0.5 * (nodes + 1.0)
        d1 = self.flat(s, order=1)
        return float(0.5 * weights @ np.hypot(d1[:, 0], d1[:, 1]))

    def __repr__(self) -> str:
        kind = "reverse" if self.sigma < 0 else "forward"
        return (f"FlatPath({getattr(self.model, 'label', self.model.name)}, degree {len(self.cx) - 1}, {kind}, "
                f"k=({self.gains[0]:.4g}, {self.gains[1]:.4g}), length {self.length:.4g} m)")


#: Largest accepted position coordinate, angle or gain (m, rad): far beyond any parking
#: manoeuvre, and small enough that lengths and times computed from it stay finite.
MAX_DISTANCE = 1e6


def _config(model: VehicleModel, name: str, q: ArrayLike) -> FloatArray:
    arr = as_float_array(name, q, ndim=1)
    if arr.size == 3 and model.has_steering:
        arr = np.append(arr, 0.0)
    if arr.size != model.n:
        raise InvalidInput(
            f"wrong argument size: `{name}` of a {model.name} expected {model.n} values "
            f"({', '.join(model.state_names)}), got {arr.size}"
        )
    big = np.flatnonzero(np.abs(arr) > MAX_DISTANCE)
    if big.size:
        i = int(big[0])
        raise InvalidInput(f"`{name}[{i}]` ({model.state_names[i]}) = {arr[i]:.6g} is beyond ±{MAX_DISTANCE:.0e} "
                           "(m, rad) — positions are in metres and angles in radians")
    return arr


def _cubic(pi: FloatArray, pf: FloatArray, ti: FloatArray, tf: FloatArray) -> FloatArray:
    """Power coefficients (4, 2) of the cubic of [Chowdhury, Q. 5.1] with end tangents ti, tf (already × k)."""
    alpha = tf - 3.0 * pf
    beta = ti + 3.0 * pi
    s3 = np.array([0, 0, 0, 1.0])
    sm13 = np.array([-1.0, 3, -3, 1])             # (s−1)³
    s2sm1 = np.array([0, 0, -1.0, 1])             # s²(s−1)
    ssm12 = np.array([0, 1.0, -2, 1])             # s(s−1)²
    return (np.outer(s3, pf) - np.outer(sm13, pi) + np.outer(s2sm1, alpha) + np.outer(ssm12, beta))


def _quintic(pi, vi, ai, pf, vf, af) -> FloatArray:  # noqa: ANN001
    """Power coefficients (6, 2) of the quintic with given value, first and second derivative at 0 and 1."""
    a0, a1, a2 = pi, vi, 0.5 * ai
    # a3 + a4 + a5 = pf − a0 − a1 − a2 ; 3a3 + 4a4 + 5a5 = vf − a1 − 2a2 ; 6a3 + 12a4 + 20a5 = af − 2a2
    m = np.array([[1.0, 1, 1], [3, 4, 5], [6, 12, 20]])
    rhs = np.stack([pf - a0 - a1 - a2, vf - a1 - 2 * a2, af - 2 * a2])
    a345 = np.linalg.solve(m, rhs)
    return np.vstack([a0, a1, a2, a345])


def plan_path(
    model: VehicleModel,
    start: ArrayLike,
    goal: ArrayLike,
    *,
    gains: float | tuple[float, float] | None = None,
    reverse: bool = False,
    degree: int | None = None,
) -> FlatPath:
    """Plan the flat-output polynomial path from ``start`` to ``goal``.

    Parameters
    ----------
    model : VehicleModel
    start, goal : array_like
        (x, y, θ) or, for cars, (x, y, θ, φ); m and rad. A car given (x, y, θ) gets φ = 0.
    gains : float or (float, float), optional
        The free gains (k_i, k_f) > 0, m: the length of r′(s) at the ends. Default: the
        distance between the two positions for both (a straight-line problem then gives
        the uniform straight line).
    reverse : bool
        Drive backwards (k_i, k_f negated, ṽ < 0).
    degree : {3, 5}, optional
        3: the cubic of [Chowdhury, Q. 5.1] (end headings imposed). 5: also the end steering angles.
        Default 5 for cars, 3 otherwise.

    Returns
    -------
    FlatPath

    Raises
    ------
    InvalidInput
        Wrong sizes, non-finite values, gains ≤ 0, coincident positions without gains,
        a degree other than 3 or 5, |φ| ≥ π/2 at an end.
    PlanningFailed
        If the path has a cusp (r′ = 0): heading undefined.
    LimitViolation
        If a car's path needs |φ| > ``model.steering_max`` (when the model has one).
    """
    if not isinstance(model, VehicleModel):
        raise InvalidInput(f"`model` must be a VehicleModel (Unicycle, CarLike, …), got {type(model).__name__}")
    qi, qf = _config(model, "start", start), _config(model, "goal", goal)
    pi, pf = qi[:2], qf[:2]
    chord = float(np.hypot(*(pf - pi)))
    if gains is None:
        if chord < 1e-9:
            raise InvalidInput("`start` and `goal` positions coincide; give `gains` (k_i, k_f > 0, m) to plan a loop")
        ki = kf = chord
    else:
        g = np.atleast_1d(as_float_array("gains", gains))
        if g.size == 1:
            g = np.repeat(g, 2)
        if g.size != 2:
            raise InvalidInput(f"`gains` takes one value or two (k_i, k_f), got {g.size}")
        ki = as_positive_scalar("gains[0] (k_i)", g[0])
        kf = as_positive_scalar("gains[1] (k_f)", g[1])
        if max(ki, kf) > MAX_DISTANCE:
            raise InvalidInput(f"`gains` must be at most {MAX_DISTANCE:.0e} m, got {g.tolist()}")
    if degree is None:
        degree = 5 if model.has_steering else 3
    if degree not in (3, 5):
        raise InvalidInput(f"`degree` must be 3 (cubic, [Chowdhury, Q. 5.1]) or 5 (quintic, end steering imposed), got {degree!r}")
    sigma = -1.0 if reverse else 1.0
    ti = sigma * ki * np.array([np.cos(qi[2]), np.sin(qi[2])])
    tf = sigma * kf * np.array([np.cos(qf[2]), np.sin(qf[2])])
    if degree == 3:
        coef = _cubic(pi, pf, ti, tf)
    else:
        ell = model.wheelbase if isinstance(model, CarLike) else 1.0
        ends = []
        for name, q, k in (("start", qi, ki), ("goal", qf, kf)):
            phi = q[3] if model.has_steering else 0.0
            if abs(phi) >= 0.5 * np.pi:
                raise InvalidInput(f"`{name}` steering angle φ must satisfy |φ| < π/2, got {phi!r}")
            ends.append(k * k * np.tan(phi) / ell * np.array([-np.sin(q[2]), np.cos(q[2])]))
        coef = _quintic(pi, ti, ends[0], pf, tf, ends[1])
    path = FlatPath(model=model, cx=coef[:, 0].copy(), cy=coef[:, 1].copy(), sigma=sigma,
                    start=qi, goal=qf, gains=(ki, kf))
    # the speed |r′|² is a polynomial: its minimum on [0, 1] is at an end or a real root of its derivative
    dx, dy = P.polyder(path.cx), P.polyder(path.cy)
    w2 = P.polyadd(P.polymul(dx, dx), P.polymul(dy, dy))
    crit = np.roots(P.polyder(w2)[::-1]) if len(w2) > 2 else np.array([])
    crit = np.real(crit[(np.abs(np.imag(crit)) < 1e-9) & (np.real(crit) >= 0) & (np.real(crit) <= 1)])
    cand = np.concatenate(([0.0, 1.0], crit))
    wc = np.sqrt(np.maximum(P.polyval(cand, w2), 0.0))
    scale = max(chord, ki, kf)
    if wc.min() < 1e-6 * scale:
        j = int(np.argmin(wc))
        raise PlanningFailed(
            f"the planned path has a cusp at s={cand[j]:.4g} (|r′| = {wc[j]:.3g} m): heading undefined — "
            "hint: change the gains or plan in the other direction", result=path)
    grid = np.linspace(0.0, 1.0, _GRID)
    if isinstance(model, CarLike) and model.steering_max is not None:
        phi = path.steering(grid)
        j = int(np.argmax(np.abs(phi)))
        if abs(phi[j]) > model.steering_max + 1e-12:
            raise LimitViolation(
                f"the path needs steering |φ| = {np.degrees(abs(phi[j])):.4g}° at s={grid[j]:.3g}, over "
                f"`steering_max` {np.degrees(model.steering_max):.4g}° — hint: raise the gains or "
                "`steering_max`, or plan in the other direction")
    return path
