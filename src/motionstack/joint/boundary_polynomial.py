"""Point-to-point polynomials with boundary states: cubic (q, q̇) and quintic (q, q̇, q̈).

[Niku, §5.5.1–5.5.2]. Over a given duration the coefficients are closed form
(:mod:`motionstack.timing.polynomials`). With limits the shortest duration is searched:
the peaks are not monotonic in ``T`` when the boundary velocities are non-zero, so a
geometric grid finds the first feasible duration and bisection refines below it. The
search runs for every joint alone (its own minimum duration) and for all joints
together (the synchronised duration) at once, on polynomials normalised to ``u = t/T``
so that each candidate duration is one row of a single exact-extrema evaluation.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..errors import LimitViolation
from ..limits import Binding, JointLimits
from ..timing import (
    MotionSpec,
    PiecewisePolynomial,
    SynchronizedMotion,
    check_given_duration,
    cubic_coefficients,
    extrema,
    quintic_coefficients,
)
from ..validation import FloatArray, check_finite_result

__all__ = ["PolynomialTiming", "boundary_polynomial", "polynomial_min_durations"]

_GRID = np.geomspace(1e-4, 1e5, 181)  # s, candidate durations of the first search
_BISECT = 80
_QUANTITIES = ("velocity", "acceleration", "jerk")


class PolynomialTiming(NamedTuple):
    """Shortest feasible durations of a boundary-state polynomial.

    Attributes
    ----------
    duration : float
        All joints together, s.
    binding : Binding
        The limit that binds at ``duration`` (joint numbered from 1).
    min_durations : ndarray, shape (dof,)
        Each joint alone, s.
    """

    duration: float
    binding: Binding
    min_durations: FloatArray


def _coefficients(spec: MotionSpec, duration: FloatArray) -> FloatArray:
    """Ascending coefficients (..., dof, w) for durations broadcast over the joints."""
    if spec.law == "cubic":
        return cubic_coefficients(spec.q0, spec.q1, spec.v0, spec.v1, duration)
    return quintic_coefficients(spec.q0, spec.q1, spec.v0, spec.v1, spec.a0, spec.a1, duration)


def _ratios(spec: MotionSpec, limits: JointLimits, durations: FloatArray) -> FloatArray:
    """Peak-to-limit ratios (G, 3, dof) of the polynomials lasting ``durations`` (G,) s."""
    t = np.asarray(durations, dtype=np.float64)[:, None]  # (G, 1)
    c = _coefficients(spec, t)  # (G, dof, w)
    g, dof, w = c.shape
    # in u = t/T: c_i·T^i; the n-th time derivative is (d/du)^n / T^n
    cu = (c * t[:, :, None] ** np.arange(w)).reshape(g * dof, 1, w)
    pp = PiecewisePolynomial(np.array([0.0, 1.0]), cu)
    out = np.zeros((g, 3, dof))
    for k, name in enumerate(_QUANTITIES):
        lim = getattr(limits, name)
        if lim is not None:
            peak = extrema(pp, k + 1).peak.reshape(g, dof) / t ** (k + 1)
            out[:, k] = peak / lim
    return out


def polynomial_min_durations(spec: MotionSpec, limits: JointLimits) -> PolynomialTiming:
    """Shortest durations at which the boundary-state polynomial meets the limits.

    Raises
    ------
    LimitViolation
        No duration up to 1e5 s works (the boundary velocities alone exceed the limits).
    """
    dof = spec.dof
    r = _ratios(spec, limits, _GRID).max(axis=1)  # (grid, dof)
    ok = np.concatenate([r <= 1.0, np.all(r <= 1.0, axis=1, keepdims=True)], axis=1)  # (grid, dof + 1)
    if not np.all(ok.any(axis=0)):
        raise LimitViolation(
            "no duration up to 1e5 s lets this polynomial meet the limits (the boundary "
            f"velocities alone exceed them?) — limits {limits!r}"
        )
    first = np.argmax(ok, axis=0)
    hi = _GRID[first]
    lo = np.where(first > 0, _GRID[np.maximum(first - 1, 0)], 0.0)
    for _ in range(_BISECT):
        mid = 0.5 * (lo + hi)
        rm = _ratios(spec, limits, np.where(mid > 0, mid, hi)).max(axis=1)  # (dof + 1, dof)
        feasible = np.concatenate([rm[np.arange(dof), np.arange(dof)] <= 1.0, [np.all(rm[dof] <= 1.0)]])
        feasible &= mid > 0
        hi = np.where(feasible, mid, hi)
        lo = np.where(feasible, lo, mid)
    r_all = _ratios(spec, limits, hi[dof:])[0]  # (3, dof)
    k, j = np.unravel_index(int(np.argmax(r_all)), r_all.shape)
    still = (spec.h == 0.0) & (spec.v0 == 0.0) & (spec.v1 == 0.0) & (spec.a0 == 0.0) & (spec.a1 == 0.0)
    return PolynomialTiming(float(hi[dof]), Binding(_QUANTITIES[k], int(j) + 1), np.where(still, 0.0, hi[:dof]))


def boundary_polynomial(spec: MotionSpec) -> SynchronizedMotion:
    """A cubic or quintic per joint with the boundary states of ``spec``, all of one duration.

    Parameters
    ----------
    spec : MotionSpec
        Law ``cubic`` (``q0, q1, v0, v1``) or ``quintic`` (adds ``a0, a1``), with a
        duration, limits, or both.

    Returns
    -------
    SynchronizedMotion
        Time-synchronised; not yet verified against the limits.

    Raises
    ------
    LimitViolation
        ``spec.duration`` shorter than the limits allow, or no duration meets them.
    InvalidInput
        The coefficients overflow (a huge displacement over a tiny duration).
    """
    big_t, binding = spec.duration, None
    min_durations = np.zeros(spec.dof)
    if spec.limits is not None:
        spec.limits.require("velocity", "acceleration")
        timing = polynomial_min_durations(spec, spec.limits)
        min_durations = timing.min_durations
        if big_t is None:
            big_t, binding = timing.duration, timing.binding
        else:
            check_given_duration(big_t, timing.duration)
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        c = _coefficients(spec, np.float64(big_t))
    check_finite_result("polynomial coefficients", c,
                        cause="`q1 − q0` (or a boundary state) is too large for `duration`")
    traj = PiecewisePolynomial(np.array([0.0, big_t]), c[:, None, :])
    return SynchronizedMotion(traj, law=spec.law, binding=binding, sync="time",
                              min_durations=min_durations, limits=spec.limits)
