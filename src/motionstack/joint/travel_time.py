"""Minimum travel time of a cubic spline under velocity and acceleration limits.

[Rocco, p. 80] ("spline travel time"): choose the segment durations ``T_k`` that
minimise ``T = Σ T_k`` subject to ``|q̇(t)| ≤ v_max`` and ``|q̈(t)| ≤ a_max`` at every
instant — a nonlinear programme with a linear cost.

Method:

1. Reference: the spline with the fastest synchronised rest-to-rest durations (or the
   given times), scaled uniformly to the smallest factor meeting every limit — the best
   *uniform* time scaling of that spline.
2. From there, SLSQP (:func:`scipy.optimize.minimize`) varies the durations ``T_k``
   with the constraints sampled smoothly: acceleration at both ends of every piece
   (exact: it is linear on a piece, and continuous across knots) and velocity at the
   knots and at each piece's vertex clipped into the piece (exact, and continuously
   differentiable in ``T_k`` since ``q̈ = 0`` at a vertex).
3. The optimised durations are scaled uniformly once more so that the limits hold
   exactly at every instant (exact per-piece peaks), and the result is kept only if it is
   faster than the reference — so it never loses to uniform scaling.

The result is itself the trajectory (:class:`~motionstack.trajectory.TrajectoryResult`):
``duration``, ``dof`` and ``sample(t)`` are the fastest spline's, and it carries its
``report`` against the limits (exact per-piece peaks) and its ``warnings``.
"""

from __future__ import annotations

import time
import warnings as warnings_module
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import minimize

from ..errors import InvalidInput, LimitWarning
from ..limits import ConstraintReport, JointLimits
from ..timing import exact_report, verify_limits
from ..trajectory import TrajectoryResult
from ..validation import FloatArray, check_choice
from .cubic import cubic_coefficients
from .interpolated import InterpolatedTrajectory
from .knots import Knots, as_knot_times, as_knot_vector, as_limits, as_points
from .segment_timing import fastest_uniform, rest_to_rest_durations
from .spline import SPLINE_ENDS, SplineEnds, check_periodic, cubic_spline, spline_velocities

__all__ = ["TravelTimeResult", "min_time_spline"]



@dataclass(frozen=True, slots=True, eq=False)
class TravelTimeResult(TrajectoryResult):
    """The fastest spline timing found: a trajectory, reported against the best uniform time scaling.

    It *is* its trajectory (``duration`` s, ``dof``, ``sample(t)``: those of
    :attr:`trajectory`), and carries what was computed about it.

    Attributes
    ----------
    trajectory : InterpolatedTrajectory
        The fastest spline found (method ``"spline"``); respects the limits everywhere.
    durations : ndarray, shape (n − 1,)
        Its segment durations ``T_k``, s (they sum to ``duration``).
    uniform_trajectory : InterpolatedTrajectory
        The reference: the initial timing scaled uniformly to the limits.
    uniform_durations : ndarray, shape (n − 1,)
        The reference's segment durations, s.
    uniform_duration : float
        The reference's duration, s (``≥ duration``).
    optimizer_converged : bool
        Whether SLSQP reported success.
    optimizer_message : str
        SLSQP's message, and whether its answer was kept.
    iterations : int
        SLSQP iterations.
    solve_time : float
        Wall-clock time of the whole computation, s.
    report : ConstraintReport
        The trajectory against the limits, from its exact per-piece extrema:
        ``report.peak_values()`` (SI), ``report.peak_fractions()``, ``report.binding`` (the
        limit closest to its bound, joint from 1).
    warnings : tuple of str
        What was said while it was computed: an optimiser that stopped without converging,
        and every :class:`~motionstack.LimitWarning` raised (also emitted as such).
    """

    trajectory: InterpolatedTrajectory
    durations: FloatArray
    uniform_trajectory: InterpolatedTrajectory
    uniform_durations: FloatArray
    uniform_duration: float
    optimizer_converged: bool
    optimizer_message: str
    iterations: int
    solve_time: float
    report: ConstraintReport
    warnings: tuple[str, ...] = ()

    @property
    def time_saved(self) -> float:
        """``uniform_duration − duration``, s (≥ 0)."""
        return self.uniform_duration - self.duration

    @property
    def speedup(self) -> float:
        """``uniform_duration / duration`` (≥ 1)."""
        return self.uniform_duration / self.duration

    def __repr__(self) -> str:
        return (f"TravelTimeResult(duration={self.duration:.6g}, uniform_duration={self.uniform_duration:.6g}, "
                f"segments={self.durations.shape[0]}, iterations={self.iterations}, "
                f"converged={self.optimizer_converged})")


def min_time_spline(
    points: ArrayLike,
    limits: JointLimits,
    *,
    times: ArrayLike | None = None,
    bc: SplineEnds = "clamped",
    v0: ArrayLike | None = None,
    v1: ArrayLike | None = None,
    max_iterations: int = 200,
) -> TravelTimeResult:
    """The cubic spline through ``points`` with the least total time meeting ``limits``.

    Parameters
    ----------
    points : array_like, shape (n, dof) or (n,)
        Knot positions, rad, ``n ≥ 2``.
    limits : JointLimits
        Must give ``velocity`` and ``acceleration`` (rad/s, rad/s²); a ``jerk`` limit is
        honoured too (the spline's jerk is constant per piece). Position limits are
        checked.
    times : array_like, shape (n,), optional
        Initial knot times, s (only their ratios matter: they set the reference spline).
        Default: the fastest synchronised rest-to-rest durations.
    bc : {"clamped", "natural", "periodic"}
        Spline end conditions.
    v0, v1 : array_like, shape (dof,), optional
        End velocities for ``clamped`` (default 0), rad/s.
    max_iterations : int
        SLSQP iteration cap.

    Returns
    -------
    TravelTimeResult
        The optimised trajectory (the result samples as it), the uniform-scaling
        reference, the report against the limits and the warnings.

    Raises
    ------
    InvalidInput
        Bad points/limits, missing velocity/acceleration limits, periodic ends with first ≠
        last point, an end velocity above the velocity limit.

    Warns
    -----
    LimitWarning
        Whatever the limit check says about the result (also in ``warnings``).

    Notes
    -----
    [Rocco, p. 80]. The optimiser is local; the answer is never slower than the best uniform
    scaling of the reference spline, which is also returned.

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack import JointLimits
    >>> res = min_time_spline(np.radians([10, 20, 0, 30, 40]), JointLimits(velocity=1.0, acceleration=2.0))
    >>> res.duration <= res.uniform_duration, res.sample([0.0, res.duration]).q.shape
    (True, (2, 1))
    >>> res.report.binding.quantity in ("velocity", "acceleration"), round(res.report.binding.fraction, 6)
    (True, 1.0)
    """
    clock = time.perf_counter()
    q = as_points(points)
    n, dof = q.shape
    if not isinstance(limits, JointLimits):
        raise InvalidInput(f"`limits` must be a motionstack.JointLimits, got {type(limits).__name__}")
    lim = as_limits(limits, dof)
    lim.require("velocity", "acceleration")
    bc = check_choice("bc", bc, SPLINE_ENDS)
    if bc != "clamped" and (v0 is not None or v1 is not None):
        raise InvalidInput(f"`v0`/`v1` only apply to bc='clamped', not bc={bc!r}")
    vs = as_knot_vector("v0", 0.0 if v0 is None else v0, dof)
    ve = as_knot_vector("v1", 0.0 if v1 is None else v1, dof)
    for name, value in (("v0", vs), ("v1", ve)):
        over = np.flatnonzero(np.abs(value) > lim.velocity)
        if over.size:
            j = int(over[0])
            raise InvalidInput(
                f"`{name}[{j}]` = {float(value[j])!r} exceeds the velocity limit "
                f"{float(lim.velocity[j])!r}, so no timing can meet the limits"
            )
    if bc == "periodic":
        q = check_periodic(q)
    if max_iterations < 0:
        raise InvalidInput(f"`max_iterations` must be >= 0, got {max_iterations!r}")
    if times is None:
        d0 = rest_to_rest_durations(q, lim)
    else:
        t, _ = as_knot_times(times, n)
        d0 = np.diff(t)

    def build(d: FloatArray) -> InterpolatedTrajectory:
        knots = Knots(np.concatenate([[0.0], np.cumsum(d)]), q)
        pp, _ = cubic_spline(knots, bc=bc, v0=vs, v1=ve)
        params: dict[str, object] = {"bc": bc, "timing": "min_time_spline"}
        if bc == "clamped":
            params.update(v0=vs, v1=ve)
        return InterpolatedTrajectory("spline", pp, knots, parameters=params)

    uniform = fastest_uniform(build, d0, lim, what="min_time_spline").trajectory
    d_uniform = np.diff(uniform.knot_times)
    total_uniform = float(np.sum(d_uniform))
    best, best_total = uniform, total_uniform
    converged, message, iterations = True, "single segment: uniform scaling is optimal", 0
    if n > 2 and max_iterations > 0:
        x, converged, message, iterations = _optimise(q, d_uniform, lim, bc, vs, ve, max_iterations)
        try:
            candidate = fastest_uniform(build, x * d_uniform, lim, what="min_time_spline").trajectory
        except InvalidInput:
            candidate = None
        if candidate is not None:
            total = float(candidate.knot_times[-1])
            if total < best_total:
                best, best_total = candidate, total
                message += "; optimised timing kept"
            else:
                message += "; no gain over uniform scaling, uniform kept"
    said = [] if converged else [f"min_time_spline: the optimiser stopped without converging ({message})"]
    with warnings_module.catch_warnings(record=True) as caught:
        warnings_module.simplefilter("always", LimitWarning)
        verify_limits(best.piecewise, lim, what="min_time_spline", knot_times=best.knot_times)
    for w in caught:
        warnings_module.warn(w.message, w.category, stacklevel=2)
        said.append(str(w.message))
    return TravelTimeResult(
        trajectory=best,
        durations=_frozen(np.diff(best.knot_times)),
        uniform_trajectory=uniform,
        uniform_durations=_frozen(d_uniform),
        uniform_duration=total_uniform,
        optimizer_converged=bool(converged),
        optimizer_message=message,
        iterations=int(iterations),
        solve_time=time.perf_counter() - clock,
        report=exact_report(best, lim),
        warnings=tuple(said),
    )


def _frozen(x: FloatArray) -> FloatArray:
    out = np.array(x, dtype=np.float64)
    out.flags.writeable = False
    return out


def _optimise(
    q: FloatArray,
    d_ref: FloatArray,
    lim: JointLimits,
    bc: str,
    vs: FloatArray,
    ve: FloatArray,
    max_iterations: int,
) -> tuple[FloatArray, bool, str, int]:
    """SLSQP on ``x = T / T_ref``: minimise ``Σ x_k T_ref,k`` under sampled limits."""
    total = float(np.sum(d_ref))
    weights = d_ref / total
    inv_v = 1.0 / lim.velocity
    inv_a = 1.0 / lim.acceleration
    inv_j = None if lim.jerk is None else 1.0 / lim.jerk

    def constraints(x: FloatArray) -> FloatArray:
        d = x * d_ref
        t = np.concatenate([[0.0], np.cumsum(d)])
        c = cubic_coefficients(t, q, spline_velocities(t, q, bc=bc, v0=vs, v1=ve))  # (dof, K, 4)
        a1, a2, a3 = c[..., 1], c[..., 2], c[..., 3]
        flat = np.abs(a3) * d <= 1e-12 * (np.abs(a2) + 1e-300)
        with np.errstate(divide="ignore", invalid="ignore"):
            tau = np.where(flat, 0.0, np.clip(-a2 / (3.0 * a3), 0.0, d))
        vel = np.concatenate(
            [a1, a1 + (2.0 * a2 + 3.0 * a3 * tau) * tau, a1[:, -1:] + (2.0 * a2[:, -1:] + 3.0 * a3[:, -1:] * d[-1]) * d[-1]],
            axis=1,
        )
        acc = np.concatenate([2.0 * c[..., 2], 2.0 * c[:, -1:, 2] + 6.0 * c[:, -1:, 3] * d[-1]], axis=1)
        parts = [1.0 - (vel * inv_v[:, None]) ** 2, 1.0 - (acc * inv_a[:, None]) ** 2]
        if inv_j is not None:
            parts.append(1.0 - (6.0 * c[..., 3] * inv_j[:, None]) ** 2)
        return np.concatenate([p.ravel() for p in parts])

    res = minimize(
        lambda x: float(weights @ x),
        np.ones_like(d_ref),
        jac=lambda x: weights,
        method="SLSQP",
        bounds=[(1e-3, 1e3)] * d_ref.shape[0],
        constraints=[{"type": "ineq", "fun": constraints}],
        options={"maxiter": max_iterations, "ftol": 1e-10},
    )
    x = np.clip(np.asarray(res.x, dtype=float), 1e-3, 1e3)
    if not np.all(np.isfinite(x)):
        x = np.ones_like(d_ref)
    return x, bool(res.success), str(res.message), int(getattr(res, "nit", 0))
