"""Per-joint limits: the specification every planner and check in motionstack reads."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import FloatArray, as_float_array, as_positive_vector, as_vector

__all__ = ["LIMIT_FIELDS", "SIGNED_QUANTITIES", "JointLimits"]

_DERIVATIVE_FIELDS = ("velocity", "acceleration", "jerk", "torque")
#: The quantities that may have signed (asymmetric) bounds, and their unit.
SIGNED_QUANTITIES = {"velocity": "rad/s", "acceleration": "rad/s²"}
_SIGNED_FIELDS = tuple(f"{q}_{side}" for q in SIGNED_QUANTITIES for side in ("min", "max"))
#: Every field a user may give, in the order :func:`repr` shows them.
LIMIT_FIELDS = ("position_min", "position_max", *_DERIVATIVE_FIELDS, *_SIGNED_FIELDS)
MIN_DERIVATIVE_LIMIT = 1e-12  # SI; a limit below this is a unit mistake and makes durations overflow
_AGREE_RTOL = 1e-12  # a symmetric bound given with signed ones must equal min(max, −min) to this


def _numbers_only(name: str, value: object) -> object:
    """``value`` unchanged, or InvalidInput if it is or holds a bool or a string (which numpy
    would silently read as 1.0 / a number)."""
    kind = np.asarray(value).dtype.kind if isinstance(value, np.ndarray | np.generic) else None
    items = value if isinstance(value, list | tuple) else [value]
    if kind in ("b", "U", "S") or any(isinstance(v, bool | np.bool_ | str | bytes) for v in items):
        raise InvalidInput(f"`{name}` must be numeric (booleans and strings are not limits), got "
                           f"{type(value).__name__} {str(value)[:60]!r}")
    return value


@dataclass(frozen=True, slots=True, kw_only=True, eq=False)
class JointLimits:
    """Per-joint limits, validated once at construction.

    Units: rad (or m for prismatic joints) for positions, rad/s, rad/s², rad/s³ and N·m
    (or N). Every field is optional; ``None`` means unlimited. Given fields are stored as
    read-only float arrays of shape (dof,); a scalar is broadcast to the number of joints
    implied by the other fields (or 1).

    Velocity and acceleration may be bounded asymmetrically (``velocity_min ≤ q̇ ≤
    velocity_max``, a gravity-loaded axis or a conveyor): give ``velocity_min`` and/or
    ``velocity_max`` instead of ``velocity`` (a missing side mirrors the other). Whatever
    was given, both forms can be read:

    - only ``velocity`` given: ``velocity_max = velocity``, ``velocity_min = −velocity``;
    - signed bounds given: ``velocity = min(velocity_max, −velocity_min)``, the largest
      symmetric bound inside them, so a consumer of the symmetric field stays safe
      (conservative).

    Giving ``velocity`` together with a signed bound is ambiguous and refused, unless
    ``velocity`` equals that derived value (the same for acceleration). ``repr`` shows
    the fields as given; :meth:`given_fields` returns them.

    Parameters
    ----------
    position_min, position_max : array_like, shape (dof,), optional
        Joint range; ``position_min[i] < position_max[i]``.
    velocity, acceleration, jerk, torque : array_like, shape (dof,), optional
        Symmetric bounds on ``|q̇|``, ``|q̈|``, ``|q⃛|`` and ``|τ|``; each entry finite and > 0.
    velocity_min, velocity_max : array_like, shape (dof,), optional
        Signed velocity bounds, rad/s (m/s): ``velocity_min < 0 < velocity_max``, finite,
        magnitudes ≥ 1e-12.
    acceleration_min, acceleration_max : array_like, shape (dof,), optional
        Signed acceleration bounds, rad/s² (m/s²), likewise.

    Raises
    ------
    InvalidInput
        A value is NaN/inf or not > 0 (signed bounds: on the wrong side of 0), the lengths
        disagree, ``position_min >= position_max``, or ``velocity``/``acceleration`` given
        with signed bounds it does not agree with.

    Examples
    --------
    >>> lim = JointLimits(velocity=[2.0] * 7, acceleration=[5.0] * 7, jerk=[50.0] * 7)
    >>> lim.dof, float(lim.velocity_min[0]), lim.is_asymmetric
    (7, -2.0, False)
    >>> up = JointLimits(velocity_min=[-1.0], velocity_max=[3.0], acceleration=[5.0])
    >>> up.velocity.tolist(), up.is_asymmetric
    ([1.0], True)
    """

    position_min: FloatArray | None = None
    position_max: FloatArray | None = None
    velocity: FloatArray | None = None
    acceleration: FloatArray | None = None
    jerk: FloatArray | None = None
    torque: FloatArray | None = None
    velocity_min: FloatArray | None = None
    velocity_max: FloatArray | None = None
    acceleration_min: FloatArray | None = None
    acceleration_max: FloatArray | None = None
    # The fields this object derived (name -> the very array stored), so that
    # ``dataclasses.replace`` — which passes every field back in — can tell a copied
    # derived value (re-derived) from a new one (given): internal, not for users.
    _derived: tuple[tuple[str, FloatArray], ...] = field(default=(), repr=False)
    dof: int = field(init=False)
    _given: tuple[str, ...] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        for name, arr in self._derived:  # copied back by dataclasses.replace: not given
            if getattr(self, name) is arr:
                object.__setattr__(self, name, None)
        given = {
            name: as_float_array(name, _numbers_only(name, getattr(self, name)))  # no bools, strings, ragged lists
            for name in LIMIT_FIELDS
            if getattr(self, name) is not None
        }
        for name, v in given.items():
            if v.ndim > 1:
                raise InvalidInput(f"`{name}` must be a scalar or 1-D (one value per joint), got shape {v.shape}")
            if v.ndim == 1 and v.size == 0:
                raise InvalidInput(f"`{name}` is empty — give one value per joint (or omit the field)")
        sizes = {name: v.size for name, v in given.items() if v.ndim > 0}
        if len(set(sizes.values())) > 1:
            listing = ", ".join(f"`{n}` has {s}" for n, s in sizes.items())
            raise InvalidInput(
                f"JointLimits fields must have one value per joint, but {listing} — "
                "hint: give every field the same length"
            )
        dof = next(iter(sizes.values()), 1)
        for name in _DERIVATIVE_FIELDS:
            value = getattr(self, name)
            if value is not None:
                vec = as_positive_vector(name, value, size=dof)
                _check_magnitude(name, vec)
                object.__setattr__(self, name, _frozen(vec))
        for name in ("position_min", "position_max"):
            value = getattr(self, name)
            if value is not None:
                object.__setattr__(self, name, _frozen(as_vector(name, value, size=dof)))
        if self.position_min is not None and self.position_max is not None:
            bad = np.flatnonzero(self.position_min >= self.position_max)
            if bad.size:
                i = int(bad[0])
                raise InvalidInput(
                    f"`position_min[{i}]` must be < `position_max[{i}]`, got "
                    f"{float(self.position_min[i])!r} >= {float(self.position_max[i])!r}"
                )
        derived: list[tuple[str, FloatArray]] = []
        for quantity in SIGNED_QUANTITIES:
            derived += self._resolve_signed(quantity, dof)
        object.__setattr__(self, "_derived", tuple(derived))
        object.__setattr__(self, "_given", tuple(given))
        object.__setattr__(self, "dof", int(dof))

    def _resolve_signed(self, quantity: str, dof: int) -> list[tuple[str, FloatArray]]:
        """Validate the signed bounds of ``quantity``; fill in the missing forms (returned)."""
        sym = getattr(self, quantity)
        lo_name, hi_name = f"{quantity}_min", f"{quantity}_max"
        lo, hi = getattr(self, lo_name), getattr(self, hi_name)
        if lo is None and hi is None:
            if sym is None:
                return []
            lo, hi = _frozen(-sym), sym
            object.__setattr__(self, lo_name, lo)
            object.__setattr__(self, hi_name, hi)
            return [(lo_name, lo), (hi_name, hi)]
        out: list[tuple[str, FloatArray]] = []
        if hi is not None:
            hi = as_vector(hi_name, hi, size=dof)
            bad = np.flatnonzero(hi <= 0.0)
            if bad.size:
                i = int(bad[0])
                raise InvalidInput(f"`{hi_name}` of joint {i + 1} must be > 0 (an upper bound on the signed "
                                   f"{quantity}, {SIGNED_QUANTITIES[quantity]}), got {float(hi[i])!r} — "
                                   f"hint: the lower bound goes in `{lo_name}`")
            _check_magnitude(hi_name, hi)
            hi = _frozen(hi)
        if lo is not None:
            lo = as_vector(lo_name, lo, size=dof)
            bad = np.flatnonzero(lo >= 0.0)
            if bad.size:
                i = int(bad[0])
                raise InvalidInput(f"`{lo_name}` of joint {i + 1} must be < 0 (a lower bound on the signed "
                                   f"{quantity}, {SIGNED_QUANTITIES[quantity]}), got {float(lo[i])!r} — "
                                   f"hint: give it with its sign, e.g. {-abs(float(lo[i])) or -1.0!r}")
            _check_magnitude(lo_name, -lo)
            lo = _frozen(lo)
        if hi is None:
            hi = _frozen(-lo)
            out.append((hi_name, hi))
        if lo is None:
            lo = _frozen(-hi)
            out.append((lo_name, lo))
        conservative = _frozen(np.minimum(hi, -lo))
        if sym is not None:
            off = np.flatnonzero(np.abs(sym - conservative) > _AGREE_RTOL * conservative)
            if off.size:
                i = int(off[0])
                raise InvalidInput(
                    f"`{quantity}` and `{lo_name}`/`{hi_name}` disagree for joint {i + 1}: {float(sym[i])!r} vs "
                    f"[{float(lo[i])!r}, {float(hi[i])!r}] (ambiguous) — hint: give one form, not both")
        else:
            out.append((quantity, conservative))
        object.__setattr__(self, lo_name, lo)
        object.__setattr__(self, hi_name, hi)
        object.__setattr__(self, quantity, conservative if sym is None else sym)
        return out

    def __repr__(self) -> str:
        parts = [f"{name}={np.array2string(getattr(self, name), separator=', ')}" for name in self._given]
        return f"JointLimits({', '.join(parts)})"

    def given_fields(self) -> dict[str, FloatArray]:
        """The fields as the user gave them (read-only arrays, shape (dof,)); derived ones left out.

        ``JointLimits(**lim.given_fields())`` rebuilds ``lim``.
        """
        return {name: getattr(self, name) for name in self._given}

    def asymmetric(self, quantity: str) -> bool:
        """Whether the signed bounds of ``quantity`` (``'velocity'``/``'acceleration'``) differ
        in magnitude for some joint (``velocity_min ≠ −velocity_max``)."""
        if quantity not in SIGNED_QUANTITIES:
            raise InvalidInput(f"`quantity` must be one of {', '.join(map(repr, SIGNED_QUANTITIES))}, got {quantity!r}")
        lo, hi = getattr(self, f"{quantity}_min"), getattr(self, f"{quantity}_max")
        return lo is not None and bool(np.any(-lo != hi))

    @property
    def is_asymmetric(self) -> bool:
        """Whether the velocity or acceleration bounds are asymmetric for some joint."""
        return any(self.asymmetric(q) for q in SIGNED_QUANTITIES)

    def require(self, *names: str) -> None:
        """Raise :class:`InvalidInput` unless every named field is given."""
        missing = [n for n in names if getattr(self, n) is None]
        if missing:
            raise InvalidInput(
                f"JointLimits must give {', '.join(f'`{n}`' for n in missing)} for this "
                f"operation, got {self!r}"
            )

    def check_dof(self, dof: int) -> None:
        """Raise :class:`InvalidInput` if these limits are not for ``dof`` joints.

        A single-joint limit (dof 1, e.g. given as scalars) broadcasts to any ``dof``.
        """
        if self.dof != dof and self.dof != 1:
            raise InvalidInput(
                f"wrong argument size: limits are for {self.dof} joints, the motion has "
                f"{dof} — hint: give one limit value per joint"
            )

    def broadcast(self, dof: int) -> JointLimits:
        """These limits for ``dof`` joints (single-joint limits are repeated)."""
        self.check_dof(dof)
        if self.dof == dof:
            return self
        return JointLimits(**{name: np.repeat(v, dof) for name, v in self.given_fields().items()})

    def updated(self, **changes: ArrayLike | None) -> JointLimits:
        """A copy with the fields in ``changes`` replaced (``None`` removes a limit).

        A change to any form of velocity (``velocity``, ``velocity_min``, ``velocity_max``)
        replaces the whole velocity bound: the forms not in ``changes`` are dropped, not
        kept beside the new ones (the same for acceleration).

        Raises
        ------
        InvalidInput
            An unknown field name, or a resulting field that is invalid.
        """
        unknown = [n for n in changes if n not in LIMIT_FIELDS]
        if unknown:
            raise InvalidInput(f"unknown JointLimits field {unknown[0]!r}; choose among {', '.join(LIMIT_FIELDS)}")
        kwargs: dict[str, Any] = self.given_fields()
        for quantity in SIGNED_QUANTITIES:
            forms = (quantity, f"{quantity}_min", f"{quantity}_max")
            if any(n in changes for n in forms):
                for n in forms:
                    kwargs.pop(n, None)
        kwargs.update({n: v for n, v in changes.items() if v is not None})
        for n, v in changes.items():
            if v is None:
                kwargs.pop(n, None)
        return JointLimits(**kwargs)

    def scaled(self, *, velocity: float = 1.0, acceleration: float = 1.0, jerk: float = 1.0) -> JointLimits:
        """A copy with the derivative limits multiplied by the given factors (overrides).

        The factors apply to every form of the bound (symmetric and signed).
        """
        factor = {"velocity": velocity, "acceleration": acceleration, "jerk": jerk}
        for name, f in factor.items():
            if not (np.isfinite(f) and f > 0):
                raise InvalidInput(f"`{name}` scale must be finite and > 0, got {f!r}")
        kwargs = {}
        for name, value in self.given_fields().items():
            quantity = name.removesuffix("_min").removesuffix("_max")
            kwargs[name] = value * factor[quantity] if quantity in factor else value
        return JointLimits(**kwargs)

    def within_position(self, q: ArrayLike, *, tol: float = 0.0) -> np.ndarray:
        """Boolean mask (same shape as ``q``): which positions lie within the range."""
        q = np.asarray(q, dtype=float)
        ok = np.ones(q.shape, dtype=bool)
        if self.position_min is not None:
            ok &= q >= self.position_min - tol
        if self.position_max is not None:
            ok &= q <= self.position_max + tol
        return ok


def _check_magnitude(name: str, magnitude: FloatArray) -> None:
    tiny = np.flatnonzero(magnitude < MIN_DERIVATIVE_LIMIT)
    if tiny.size:
        i = int(tiny[0])
        raise InvalidInput(f"`{name}` of joint {i + 1} = {float(magnitude[i]):.3g} is below "
                           f"{MIN_DERIVATIVE_LIMIT:g} (SI): durations would overflow — check the units")


def _frozen(arr: FloatArray) -> FloatArray:
    arr = np.array(arr, dtype=np.float64)
    arr.setflags(write=False)
    return arr
