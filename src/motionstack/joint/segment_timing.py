"""Segment durations from limits, and the best uniform time scaling of a multi-point law.

When knot times are omitted, each segment first gets the duration of the fastest
rest-to-rest trapezoidal move under the velocity and acceleration limits, the slowest
joint setting it for all (joints synchronised, [Niku, §5.4] "normalized movements"). The
chosen method then builds its curve through the points, and the whole timing is scaled
uniformly, ``T_k → s·T_k``, to the smallest ``s`` whose curve respects every limit
(kinematic scaling, [Rocco, pp. 50–56]). For laws that are
invariant under time scaling (spline with zero end velocities, heuristic cubics, the
single polynomial, 3-5-3, 4-3-4) a scaling by ``s`` divides velocities by ``s`` and
accelerations by ``s²``, so one step of ``s ← s·max(r_v, √r_a, ∛r_j)`` is exact; for the
others (fixed blend accelerations) the search falls back to bisection.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from ..errors import InvalidInput, LimitViolation
from ..limits import JointLimits
from ..timing import limit_ratios, rest_to_rest_duration
from ..validation import FloatArray
from .interpolated import InterpolatedTrajectory

__all__ = ["UniformTiming", "fastest_uniform", "required_time_scale", "rest_to_rest_durations"]

_SCALE_RTOL = 1e-10  # relative precision of the uniform scale factor
_MAX_STEPS = 12  # fixed-point steps before bisection
_MAX_BISECT = 80
_FEASIBLE_SLACK = 1e-11  # rounding slack on the peak/limit ratio


def rest_to_rest_durations(q: FloatArray, limits: JointLimits) -> FloatArray:
    """Fastest synchronised rest-to-rest trapezoid duration of each segment, s.

    Per joint ``T = |h|/v + v/a`` when the cruise velocity is reached (``|h| > v²/a``),
    else ``T = 2·√(|h|/a)`` (triangular); the slowest joint sets the segment's duration.

    Parameters
    ----------
    q : ndarray, shape (n, dof)
        Knot positions, rad.
    limits : JointLimits
        Must give ``velocity`` and ``acceleration`` for ``dof`` joints.

    Raises
    ------
    InvalidInput
        A limit is missing, or two consecutive points are equal (a segment without motion
        has no duration from the limits).
    """
    limits.require("velocity", "acceleration")
    durations = np.max(rest_to_rest_duration(np.diff(q, axis=0), limits.velocity, limits.acceleration), axis=1)
    still = np.flatnonzero(durations <= 0.0)
    if still.size:
        k = int(still[0])
        raise InvalidInput(
            f"`points` rows {k} and {k + 1} are equal, so segment {k} has no motion and the "
            "limits give it no duration — hint: remove the repeated knot, or give `times`"
        )
    return durations


class UniformTiming(NamedTuple):
    """The fastest uniformly scaled timing of a multi-point law.

    Attributes
    ----------
    trajectory : InterpolatedTrajectory
        The trajectory at ``time_scale · durations``; it respects the limits.
    time_scale : float
        The factor applied to the initial segment durations (dimensionless).
    """

    trajectory: InterpolatedTrajectory
    time_scale: float


def required_time_scale(traj: InterpolatedTrajectory, limits: JointLimits) -> float:
    """Uniform time scale that would make ``traj`` touch its tightest limit (dimensionless).

    ``max(r_v, √r_a, ∛r_j)`` with ``r`` the peak-to-limit ratios; exact for laws invariant
    under time scaling.
    """
    r = limit_ratios(traj.piecewise, limits)
    parts = [r.get("velocity", 0.0), np.sqrt(r.get("acceleration", 0.0)), np.cbrt(r.get("jerk", 0.0))]
    return float(max(parts))


def fastest_uniform(
    build: Callable[[FloatArray], InterpolatedTrajectory],
    durations: FloatArray,
    limits: JointLimits,
    *,
    what: str,
) -> UniformTiming:
    """The smallest uniform time scale ``s`` whose trajectory at ``s·durations`` respects ``limits``.

    Parameters
    ----------
    build : callable
        Builds the trajectory for given segment durations (s); raises
        :class:`LimitViolation` when that timing cannot work (e.g. blends that overlap).
    durations : ndarray, shape (n − 1,)
        Initial segment durations, s.
    limits : JointLimits
        The limits to meet (velocity, acceleration and, if given, jerk).
    what : str
        The method's name, for messages.

    Returns
    -------
    UniformTiming
        The trajectory and the time scale ``s`` applied to ``durations``.

    Raises
    ------
    InvalidInput
        No uniform scaling meets the limits (e.g. an assigned knot velocity above the
        velocity limit).
    """

    def attempt(s: float) -> tuple[InterpolatedTrajectory | None, bool, float]:
        try:
            traj = build(durations * s)
        except LimitViolation:
            return None, False, np.inf
        rho = required_time_scale(traj, limits)
        return traj, rho <= 1.0 + _FEASIBLE_SLACK, rho

    # 1. A scale whose timing can be built at all (e.g. LSPB blends that fit).
    s = 1.0
    traj, ok, rho = attempt(s)
    for _ in range(60):
        if traj is not None:
            break
        s *= 4.0
        traj, ok, rho = attempt(s)
    else:
        raise InvalidInput(
            f"{what}: no uniform time scaling of the segment durations gives a feasible motion "
            f"for {limits!r} — hint: check the method's options"
        )
    # 2. Fixed-point steps s ← s·ρ: exact in one step for laws invariant under scaling.
    for _ in range(_MAX_STEPS):
        if rho == 0.0 or abs(rho - 1.0) <= _SCALE_RTOL:
            break
        s_new = s * rho
        traj_new, ok_new, rho_new = attempt(s_new)
        if traj_new is None:
            break
        s, traj, ok, rho = s_new, traj_new, ok_new, rho_new
    # 3. Bracket [lo (fails), hi (works)] tightly around the guess, widening as needed.
    best: InterpolatedTrajectory | None = traj if ok else None
    hi = s if ok else np.inf
    lo = s if not ok else 0.0
    if best is None:
        for step in range(60):
            trial = s * (1.0 + 1e-9) * 2.0**step
            traj, ok, _ = attempt(trial)
            if ok:
                best, hi = traj, trial
                break
            lo = trial
        else:
            raise InvalidInput(
                f"{what}: no time scaling meets the limits {limits!r} — hint: an assigned "
                "velocity (knot or end velocity) is probably above the velocity limit"
            )
    if lo == 0.0:
        for step in range(60):
            trial = hi * (1.0 - 1e-9) * 0.5**step
            traj, ok, _ = attempt(trial)
            if not ok:
                lo = trial
                break
            best, hi = traj, trial
    # 4. Bisection on feasibility (monotone: a slower timing is easier).
    for _ in range(_MAX_BISECT):
        if hi - lo <= _SCALE_RTOL * hi:
            break
        mid = 0.5 * (lo + hi)
        traj, ok, _ = attempt(mid)
        if ok:
            best, hi = traj, mid
        else:
            lo = mid
    return UniformTiming(best, hi)
