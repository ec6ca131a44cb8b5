"""Tracking controllers: input–output linearisation with an offset point, and pure pursuit.

**Input–output linearisation** ([Chowdhury, Q. 5.4]). The position (x, y) has a
singular decoupling matrix, so the output is a point ahead of the vehicle:

* unicycle-like: ``z = (x + b cos θ, y + b sin θ)``, ``ż = A(θ)(v, ω)``, det A = b;
* rear-driven car: ``z = (x + ℓ cos θ + Δ cos(θ+φ), y + ℓ sin θ + Δ sin(θ+φ))``,
  ``ż = A(θ, φ)(v, φ̇)``, det A = Δ / cos φ;
* front-driven car: the same point, det A = Δ.

With ``u = A⁻¹(żd + K(zd − z))`` the output error obeys ė = −K e: each component decays
as exp(−kᵢ t) — the designed rate. θ (and φ) are internal dynamics, bounded when the
point leads the vehicle in forward motion.

**Pure pursuit** (baseline): steer the reference point (rear axle / centre) along the arc
through a look-ahead point of the reference, κ = 2 sin α / L; speed = reference speed plus
a proportional along-track correction; a car servoes φ to atan(ℓκ).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InvalidInput, Singularity
from ..validation import FloatArray, as_positive_scalar, as_scalar, as_vector
from .models import CarLike, DifferentialDrive, VehicleModel

__all__ = ["IOLinearization", "PurePursuit", "output_point", "decoupling_matrix", "iolin_command",
           "pure_pursuit_command"]


@dataclass(frozen=True, slots=True)
class IOLinearization:
    """Offset-point linearising controller: ``offset`` b (or Δ for cars), m, ≠ 0; ``gains`` k₁, k₂ > 0 (1/s)."""

    offset: float = 0.2
    gains: tuple[float, float] = (1.0, 1.0)

    def __post_init__(self) -> None:
        b = as_scalar("offset", self.offset)
        if b == 0.0:
            raise InvalidInput("`offset` must be non-zero (m): at b = 0 the decoupling matrix is singular — hint: use 0.1")
        object.__setattr__(self, "offset", b)
        k = as_vector("gains", self.gains)
        if k.size == 1:
            k = np.repeat(k, 2)
        if k.size != 2:
            raise InvalidInput(f"`gains` takes one value or two (k1, k2), got {k.size}")
        for i in range(2):
            as_positive_scalar(f"gains[{i}]", k[i])
        object.__setattr__(self, "gains", (float(k[0]), float(k[1])))

    name = "io-linearization"


@dataclass(frozen=True, slots=True)
class PurePursuit:
    """Pure pursuit: ``lookahead`` L (m) > 0, ``speed_gain`` (1/s) ≥ 0, ``steering_gain`` (1/s, cars) > 0."""

    lookahead: float = 1.0
    speed_gain: float = 1.0
    steering_gain: float = 10.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "lookahead", as_positive_scalar("lookahead", self.lookahead))
        kv = as_scalar("speed_gain", self.speed_gain)
        if kv < 0:
            raise InvalidInput(f"`speed_gain` must be ≥ 0 (1/s), got {kv!r}")
        object.__setattr__(self, "speed_gain", kv)
        object.__setattr__(self, "steering_gain", as_positive_scalar("steering_gain", self.steering_gain))

    name = "pure-pursuit"


def output_point(model: VehicleModel, q: FloatArray, offset: float) -> FloatArray:
    """The linearising output z(q), shape (N, 2), m."""
    x, y, th = q[:, 0], q[:, 1], q[:, 2]
    if isinstance(model, CarLike):
        ell, ph = model.wheelbase, q[:, 3]
        return np.stack([x + ell * np.cos(th) + offset * np.cos(th + ph),
                         y + ell * np.sin(th) + offset * np.sin(th + ph)], -1)
    return np.stack([x + offset * np.cos(th), y + offset * np.sin(th)], -1)


def decoupling_matrix(model: VehicleModel, q: FloatArray, offset: float) -> FloatArray:
    """A(q) with ż = A(q)·(v, ω), shape (N, 2, 2); ω is φ̇ for cars, the yaw rate otherwise."""
    th = q[:, 2]
    if isinstance(model, CarLike):
        ell, ph, d = model.wheelbase, q[:, 3], offset
        ctp, stp = np.cos(th + ph), np.sin(th + ph)
        if model.drive == "rear":
            tp = np.tan(ph)
            a11 = np.cos(th) - tp * (np.sin(th) + d * stp / ell)
            a21 = np.sin(th) + tp * (np.cos(th) + d * ctp / ell)
        else:
            sp = np.sin(ph)
            a11 = ctp - d * sp * stp / ell
            a21 = stp + d * sp * ctp / ell
        return np.stack([np.stack([a11, -d * stp], -1), np.stack([a21, d * ctp], -1)], -2)
    c, s = np.cos(th), np.sin(th)
    return np.stack([np.stack([c, -offset * s], -1), np.stack([s, offset * c], -1)], -2)


def iolin_command(model: VehicleModel, ctrl: IOLinearization, q: FloatArray, zd: FloatArray,
                  zd_dot: FloatArray) -> FloatArray:
    """u = A⁻¹(żd + K(zd − z)) as body inputs (v, ω), shape (N, 2).

    Raises
    ------
    Singularity
        If A(q) is singular (a car's steering at ±90°).
    """
    A = decoupling_matrix(model, q, ctrl.offset)
    r = zd_dot + np.asarray(ctrl.gains) * (zd - output_point(model, q, ctrl.offset))
    det = A[:, 0, 0] * A[:, 1, 1] - A[:, 0, 1] * A[:, 1, 0]
    if np.any(np.abs(det) < 1e-12):
        i = int(np.argmin(np.abs(det)))
        raise Singularity(f"decoupling matrix singular at q = {q[i].tolist()} (det {det[i]:.3g}) — hint: "
                          "the steering reached ±90°; lower the gains or smooth the reference")
    v = (A[:, 1, 1] * r[:, 0] - A[:, 0, 1] * r[:, 1]) / det
    w = (-A[:, 1, 0] * r[:, 0] + A[:, 0, 0] * r[:, 1]) / det
    return np.stack([v, w], -1)


def pure_pursuit_command(model: VehicleModel, ctrl: PurePursuit, q: FloatArray, zd: FloatArray,
                         zd_dot: FloatArray, goal: FloatArray) -> FloatArray:
    """Pure-pursuit body inputs (v, ω) toward the look-ahead point ``goal`` (N, 2)."""
    p, th = q[:, :2], q[:, 2]
    heading = np.stack([np.cos(th), np.sin(th)], -1)
    normal = np.stack([-np.sin(th), np.cos(th)], -1)
    d = goal - p
    ld2 = np.maximum(np.einsum("ij,ij->i", d, d), 1e-12)
    kappa = 2.0 * np.einsum("ij,ij->i", d, normal) / ld2          # 2 sin α / L
    v = np.hypot(zd_dot[:, 0], zd_dot[:, 1]) + ctrl.speed_gain * np.einsum("ij,ij->i", zd - p, heading)
    if isinstance(model, CarLike):
        phi_des = np.arctan(model.wheelbase * kappa)
        return np.stack([v, ctrl.steering_gain * (phi_des - q[:, 3])], -1)
    return np.stack([v, v * kappa], -1)


def model_inputs(model: VehicleModel, u_body: FloatArray) -> FloatArray:
    """The model's own inputs from body inputs (v, ω): wheel speeds for a differential drive."""
    if isinstance(model, DifferentialDrive):
        wr, wl = model.wheel_speeds(u_body[:, 0], u_body[:, 1])
        return np.stack([wr, wl], -1)
    return u_body
