"""Wheeled-vehicle kinematic models q̇ = G(q)·u and their Pfaffian constraints A(q)·q̇ = 0.

Four families ([Chowdhury, Q. 3]):

=================  ===================  =============  ==========================================
model              configuration q      inputs u       G(q) columns g1, g2
=================  ===================  =============  ==========================================
``Unicycle``       (x, y, θ)            (v, ω)         (cos θ, sin θ, 0), (0, 0, 1)
``DifferentialDrive`` (x, y, θ)         (ω_R, ω_L)     r/2·(cos θ, sin θ, ±2/d)
``CarLike`` rear   (x, y, θ, φ)         (v, ω = φ̇)    (cos θ, sin θ, tan φ/ℓ, 0), (0, 0, 0, 1)
``CarLike`` front  (x, y, θ, φ)         (v, ω = φ̇)    (cos θ cos φ, sin θ cos φ, sin φ/ℓ, 0), e4
``RhombicLike``    (x, y, θ)            (v, ω)         (cos θ, sin θ, 0), (0, 0, 1)
=================  ===================  =============  ==========================================

Units: m, rad, m/s, rad/s. (x, y) is the rear-axle centre for a car, the body centre
otherwise; θ the heading; φ the front steering angle relative to the body.

The rhombic-like vehicle (RLV) has a steerable wheel at the front and one at the rear, at
``±a`` along the body axis, and two fixed lateral wheels at the centre. The lateral wheels
forbid sideways motion of the centre; rolling without slipping of the steered wheels then
forces coordinated steering φ_r = −φ_f with tan φ_f = a·ω/v. Summing the two steered-wheel
constraints gives the centre's constraint ẋ sin θ − ẏ cos θ = 0, so (x, y, θ) obeys a
unicycle-like model with two input fields (accessibility rank 3, as computed in [Chowdhury, Q. 3]);
:meth:`RhombicLike.steering_angles` recovers the wheel angles and speeds.

Examples
--------
>>> import numpy as np
>>> from motionstack.mobile.models import CarLike
>>> car = CarLike(wheelbase=2.0)
>>> car.velocity([0.0, 0.0, 0.0, np.pi / 4], [1.0, 0.0]).round(6).tolist()
[1.0, 0.0, 0.5, 0.0]
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Any, ClassVar, Literal

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import FloatArray, as_float_array, as_positive_scalar, check_choice
from .angles import angle_difference, wrap_angle

__all__ = [
    "VehicleModel",
    "Unicycle",
    "DifferentialDrive",
    "CarLike",
    "RhombicLike",
    "make_model",
    "MODEL_NAMES",
]

MODEL_NAMES = ("unicycle", "diffdrive", "car", "car-fd", "rhombic")


class VehicleModel(ABC):
    """Common behaviour of the kinematic models (subclasses define the fields)."""

    name: ClassVar[str]
    state_names: ClassVar[tuple[str, ...]]
    input_names: ClassVar[tuple[str, ...]]

    @property
    def n(self) -> int:
        """Dimension of the configuration space."""
        return len(self.state_names)

    @property
    def m(self) -> int:
        """Number of inputs (input vector fields)."""
        return len(self.input_names)

    @property
    def has_steering(self) -> bool:
        """Whether φ is part of the configuration (car-like models)."""
        return self.n == 4

    # -- defined by each model -------------------------------------------------------
    @abstractmethod
    def _G(self, q: FloatArray) -> FloatArray:
        """The input vector fields as columns, ``q̇ = G(q)·u``: shape (…, n, m) for q of shape (…, n)."""

    @abstractmethod
    def _A(self, q: FloatArray) -> FloatArray:
        """The Pfaffian constraints ``A(q)·q̇ = 0``: shape (…, n − m, n) for q of shape (…, n)."""

    @abstractmethod
    def symbolic_fields(self) -> tuple[tuple[Any, ...], list[Any]]:
        """(configuration symbols, [g1, …, gm] as sympy column matrices)."""

    # -- public API ----------------------------------------------------------------------
    def _q(self, q: ArrayLike) -> FloatArray:
        arr = as_float_array("q", q)
        if arr.ndim == 0 or arr.shape[-1] != self.n:
            raise InvalidInput(
                f"wrong argument size: `q` of a {self.name} expected {self.n} values "
                f"({', '.join(self.state_names)}), got shape {arr.shape}"
            )
        return arr

    def _u(self, u: ArrayLike) -> FloatArray:
        arr = as_float_array("u", u)
        if arr.ndim == 0 or arr.shape[-1] != self.m:
            raise InvalidInput(
                f"wrong argument size: `u` of a {self.name} expected {self.m} values "
                f"({', '.join(self.input_names)}), got shape {arr.shape}"
            )
        return arr

    def G(self, q: ArrayLike) -> FloatArray:
        """Input matrix G(q), shape ``q.shape[:-1] + (n, m)``; its columns span the admissible velocities."""
        return self._G(self._q(q))

    def constraints(self, q: ArrayLike) -> FloatArray:
        """Pfaffian constraint rows A(q) with A(q)·q̇ = 0, shape ``q.shape[:-1] + (k, n)``."""
        return self._A(self._q(q))

    def velocity(self, q: ArrayLike, u: ArrayLike) -> FloatArray:
        """q̇ = G(q)·u, shape ``q.shape``."""
        return np.einsum("...ij,...j->...i", self.G(q), self._u(u))

    def integrate(self, q: ArrayLike, dq: ArrayLike) -> FloatArray:
        """``q ⊕ dq``: add a tangent increment, keeping θ on the circle (wrapped to (−π, π])."""
        out = self._q(q) + as_float_array("dq", dq)
        out[..., 2] = wrap_angle(out[..., 2])
        return out

    def difference(self, qa: ArrayLike, qb: ArrayLike) -> FloatArray:
        """``qa ⊖ qb``: component differences with the heading difference taken on the circle."""
        a, b = self._q(qa), self._q(qb)
        d = a - b
        d[..., 2] = angle_difference(a[..., 2], b[..., 2])
        return d

    def unicycle_inputs(self, u: ArrayLike) -> FloatArray:
        """Body inputs (v, ω) for models whose inputs are not already (v, ω)."""
        return self._u(u)


def _trig(q: FloatArray) -> tuple[FloatArray, FloatArray]:
    return np.cos(q[..., 2]), np.sin(q[..., 2])


@dataclass(frozen=True, slots=True)
class Unicycle(VehicleModel):
    """The unicycle: one wheel rolling without slipping; inputs driving speed v and yaw rate ω."""

    name: ClassVar[str] = "unicycle"
    state_names: ClassVar[tuple[str, ...]] = ("x", "y", "theta")
    input_names: ClassVar[tuple[str, ...]] = ("v", "omega")

    def _G(self, q: FloatArray) -> FloatArray:
        c, s = _trig(q)
        z, o = np.zeros_like(c), np.ones_like(c)
        return np.stack([np.stack([c, z], -1), np.stack([s, z], -1), np.stack([z, o], -1)], -2)

    def _A(self, q: FloatArray) -> FloatArray:
        c, s = _trig(q)
        return np.stack([s, -c, np.zeros_like(c)], -1)[..., None, :]

    def symbolic_fields(self) -> tuple[tuple[Any, ...], list[Any]]:
        import sympy as sp

        x, y, th = sp.symbols("x y theta", real=True)
        return (x, y, th), [sp.Matrix([sp.cos(th), sp.sin(th), 0]), sp.Matrix([0, 0, 1])]


@dataclass(frozen=True, slots=True)
class RhombicLike(Unicycle):
    """Rhombic-like vehicle: steered wheels at ±``half_length`` (m), fixed lateral wheels at the centre."""

    name: ClassVar[str] = "rhombic"
    half_length: float = 0.5

    def __post_init__(self) -> None:
        object.__setattr__(self, "half_length", as_positive_scalar("half_length", self.half_length))

    def steering_angles(self, v: ArrayLike, omega: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Front steering φ_f (rad, rear is −φ_f) and the steered wheels' ground speed (m/s).

        tan φ_f = a·ω/v, wheel speed = sign(v)·√(v² + (a ω)²); a pure rotation (v = 0)
        steers both wheels to ±π/2.
        """
        vv = as_float_array("v", v)
        ww = as_float_array("omega", omega)
        a = self.half_length
        sgn = np.where(vv < 0.0, -1.0, 1.0)
        phi = np.arctan2(sgn * a * ww, np.abs(vv))
        return phi, -phi, sgn * np.hypot(vv, a * ww)

    def symbolic_fields(self) -> tuple[tuple[Any, ...], list[Any]]:
        return Unicycle.symbolic_fields(self)


@dataclass(frozen=True, slots=True)
class DifferentialDrive(VehicleModel):
    """Two driven wheels of radius ``wheel_radius`` (m), ``track`` (m) apart; inputs ω_R, ω_L (rad/s)."""

    name: ClassVar[str] = "diffdrive"
    state_names: ClassVar[tuple[str, ...]] = ("x", "y", "theta")
    input_names: ClassVar[tuple[str, ...]] = ("omega_right", "omega_left")
    wheel_radius: float = 0.1
    track: float = 0.5

    def __post_init__(self) -> None:
        object.__setattr__(self, "wheel_radius", as_positive_scalar("wheel_radius", self.wheel_radius))
        object.__setattr__(self, "track", as_positive_scalar("track", self.track))

    def wheel_speeds(self, v: ArrayLike, omega: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """(ω_R, ω_L) in rad/s giving body speed v (m/s) and yaw rate ω (rad/s)."""
        vv, ww = as_float_array("v", v), as_float_array("omega", omega)
        half = 0.5 * self.track * ww
        return (vv + half) / self.wheel_radius, (vv - half) / self.wheel_radius

    def body_velocity(self, omega_right: ArrayLike, omega_left: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """(v, ω) from the wheel speeds: v = r(ω_R + ω_L)/2, ω = r(ω_R − ω_L)/d."""
        wr, wl = as_float_array("omega_right", omega_right), as_float_array("omega_left", omega_left)
        r = self.wheel_radius
        return 0.5 * r * (wr + wl), r * (wr - wl) / self.track

    def unicycle_inputs(self, u: ArrayLike) -> FloatArray:
        uu = self._u(u)
        v, w = self.body_velocity(uu[..., 0], uu[..., 1])
        return np.stack([v, w], -1)

    def _G(self, q: FloatArray) -> FloatArray:
        c, s = _trig(q)
        r, k = 0.5 * self.wheel_radius, self.wheel_radius / self.track
        ones = np.ones_like(c)
        return np.stack([np.stack([r * c, r * c], -1), np.stack([r * s, r * s], -1),
                         np.stack([k * ones, -k * ones], -1)], -2)

    def _A(self, q: FloatArray) -> FloatArray:
        return Unicycle._A(self, q)  # type: ignore[arg-type]

    def symbolic_fields(self) -> tuple[tuple[Any, ...], list[Any]]:
        import sympy as sp

        x, y, th = sp.symbols("x y theta", real=True)
        r, d = sp.Rational(self.wheel_radius).limit_denominator(10**9), sp.Rational(self.track).limit_denominator(10**9)
        return (x, y, th), [sp.Matrix([r / 2 * sp.cos(th), r / 2 * sp.sin(th), r / d]),
                            sp.Matrix([r / 2 * sp.cos(th), r / 2 * sp.sin(th), -r / d])]


@dataclass(frozen=True, slots=True)
class CarLike(VehicleModel):
    """A car (bicycle model) of ``wheelbase`` ℓ (m), rear- or front-driven.

    ``steering_max`` (rad, < π/2), when given, is the mechanical steering limit that
    planned paths must respect; by default only |φ| < π/2 is required.

    Inputs: the driving speed v (m/s) — of the rear wheel for ``drive="rear"``, of the
    front wheel for ``drive="front"`` — and the steering rate ω = φ̇ (rad/s).
    """

    name: ClassVar[str] = "car"
    state_names: ClassVar[tuple[str, ...]] = ("x", "y", "theta", "phi")
    input_names: ClassVar[tuple[str, ...]] = ("v", "omega")
    wheelbase: float = 0.5
    drive: Literal["rear", "front"] = "rear"
    steering_max: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "wheelbase", as_positive_scalar("wheelbase", self.wheelbase))
        check_choice("drive", self.drive, ("rear", "front"))
        if self.steering_max is None:
            return
        smax = as_positive_scalar("steering_max", self.steering_max)
        if smax >= 0.5 * np.pi:
            raise InvalidInput(f"`steering_max` must be < π/2 rad (90°), got {smax!r} — hint: a wheel at 90° cannot roll the car")
        object.__setattr__(self, "steering_max", smax)

    @property
    def label(self) -> str:
        return "car" if self.drive == "rear" else "car-fd"

    def _G(self, q: FloatArray) -> FloatArray:
        c, s = _trig(q)
        phi = q[..., 3]
        z, o = np.zeros_like(c), np.ones_like(c)
        if self.drive == "rear":
            g1 = [c, s, np.tan(phi) / self.wheelbase, z]
        else:
            cp = np.cos(phi)
            g1 = [c * cp, s * cp, np.sin(phi) / self.wheelbase, z]
        g2 = [z, z, z, o]
        return np.stack([np.stack([a, b], -1) for a, b in zip(g1, g2, strict=True)], -2)

    def _A(self, q: FloatArray) -> FloatArray:
        th, phi = q[..., 2], q[..., 3]
        z = np.zeros_like(th)
        rear = np.stack([np.sin(th), -np.cos(th), z, z], -1)
        front = np.stack([np.sin(th + phi), -np.cos(th + phi), -self.wheelbase * np.cos(phi), z], -1)
        return np.stack([rear, front], -2)

    def symbolic_fields(self) -> tuple[tuple[Any, ...], list[Any]]:
        import sympy as sp

        x, y, th, ph = sp.symbols("x y theta phi", real=True)
        ell = sp.Symbol("ell", positive=True)
        if self.drive == "rear":
            g1 = sp.Matrix([sp.cos(th), sp.sin(th), sp.tan(ph) / ell, 0])
        else:
            g1 = sp.Matrix([sp.cos(th) * sp.cos(ph), sp.sin(th) * sp.cos(ph), sp.sin(ph) / ell, 0])
        return (x, y, th, ph), [g1.subs(ell, self._ell_symbolic()), sp.Matrix([0, 0, 0, 1])]

    def _ell_symbolic(self) -> Any:
        import sympy as sp

        return sp.Rational(self.wheelbase).limit_denominator(10**9)


def make_model(name: str, **params: float) -> VehicleModel:
    """A model by its CLI name: ``unicycle``, ``diffdrive``, ``car`` (rear-driven), ``car-fd``, ``rhombic``.

    ``params`` go to the model (``wheelbase``, ``wheel_radius``, ``track``, ``half_length``,
    ``steering_max``).
    """
    check_choice("model", name, MODEL_NAMES)
    try:
        if name == "unicycle":
            return Unicycle(**params)
        if name == "diffdrive":
            return DifferentialDrive(**params)
        if name == "rhombic":
            return RhombicLike(**params)
        return CarLike(drive="rear" if name == "car" else "front", **params)
    except TypeError as exc:
        raise InvalidInput(f"bad parameter for model {name!r}: {exc}") from None
