"""Closed-loop tracking simulation: scipy ``solve_ivp`` (reference) or the compiled fixed-step RK4.

Examples
--------
>>> from motionstack.mobile import CarLike, IOLinearization, Perturbation, references, track
>>> res = track(CarLike(), references.circle(), controller=IOLinearization(offset=0.2, gains=(2.0, 2.0)),
...             duration=10.0, perturbation=Perturbation(offset=0.5))
>>> res.final_error < 1e-6
True
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from scipy.integrate import solve_ivp

from ..budget import check_sample_budget, sample_count
from ..errors import InvalidInput, Singularity, Unreachable
from ..validation import FloatArray, as_positive_scalar, check_choice
from .controllers import (
    IOLinearization,
    PurePursuit,
    iolin_command,
    output_point,
    pure_pursuit_command,
)
from .fast_loop import noise_on_grid, rk4_loop
from .models import CarLike, DifferentialDrive, VehicleModel
from .perturbation import Perturbation
from .references import Reference
from .tracking_result import TrackingResult

__all__ = ["track", "initial_state", "steering_limit"]

_RTOL, _ATOL = 1e-9, 1e-11


def steering_limit(model: VehicleModel) -> float:
    """|φ| a car may reach during tracking (rad): its ``steering_max`` or 80°."""
    if isinstance(model, CarLike):
        return model.steering_max if model.steering_max is not None else float(np.radians(80.0))
    return np.inf


def initial_state(model: VehicleModel, reference: Reference, controller: IOLinearization | PurePursuit,
                  perturbation: Perturbation) -> FloatArray:
    """The configuration whose controlled point sits on zd(0), heading along żd(0), then displaced."""
    p, pd, pdd = reference.evaluate(np.array([0.0]))
    th = float(np.arctan2(pd[0, 1], pd[0, 0])) if np.hypot(*pd[0]) > 1e-12 else 0.0
    q = np.zeros(model.n)
    q[2] = th
    pos = p[0].copy()
    if isinstance(model, CarLike):
        kap = float(reference.curvature(np.array([0.0]))[0])
        lim = steering_limit(model)
        q[3] = float(np.clip(np.arctan(model.wheelbase * kap), -0.9 * lim, 0.9 * lim))
    if isinstance(controller, IOLinearization):
        q[:2] = 0.0
        pos = pos - output_point(model, q[None], controller.offset)[0]
    q[:2] = pos + perturbation.initial_displacement()
    return q


def _check_reach(model: VehicleModel, name: str, t: FloatArray, p: FloatArray, pd: FloatArray,
                 pdd: FloatArray) -> None:
    if not (np.all(np.isfinite(p)) and np.all(np.isfinite(pd)) and np.all(np.isfinite(pdd))):
        raise InvalidInput(f"reference {name!r} is not finite on [0, {t[-1]:g}] s")
    if isinstance(model, CarLike):
        sp = np.hypot(pd[:, 0], pd[:, 1])
        c = pd[:, 0] * pdd[:, 1] - pd[:, 1] * pdd[:, 0]
        kap = np.abs(np.where(sp > 1e-12, c / np.maximum(sp, 1e-12) ** 3, 0.0))
        kmax = np.tan(steering_limit(model)) / model.wheelbase
        bad = np.flatnonzero(kap > kmax)
        if bad.size:
            i = int(bad[0])
            raise Unreachable(
                f"reference {name!r} leaves the car's reach at t={t[i]:.3g} s: curvature "
                f"{kap[i]:.3g} 1/m > tan(φmax)/ℓ = {kmax:.3g} 1/m (turning radius {1 / kmax:.3g} m) — "
                "hint: a wider or slower-turning reference, a shorter wheelbase or a larger steering_max")


def _kind(model: VehicleModel) -> int:
    if isinstance(model, CarLike):
        return 1 if model.drive == "rear" else 2
    return 0


def _slips(model: VehicleModel, pert: Perturbation) -> tuple[float, float]:
    k = 1.0 - pert.slip
    return (k, 1.0) if isinstance(model, CarLike) else (k, k)


def track(
    model: VehicleModel,
    reference: Reference,
    *,
    controller: IOLinearization | PurePursuit | None = None,
    duration: float = 10.0,
    perturbation: Perturbation | None = None,
    period: float = 1e-3,
    method: Literal["solve_ivp", "rk4"] = "solve_ivp",
    initial: FloatArray | None = None,
    settle_tol: float = 0.02,
) -> TrackingResult:
    """Simulate ``model`` tracking ``reference`` in closed loop for ``duration`` s.

    Parameters
    ----------
    model : VehicleModel
        A differential drive is simulated through its (v, ω) equivalent (see
        :func:`~motionstack.mobile.two_level.track_two_level` for wheel-level control).
    reference : Reference
    controller : IOLinearization or PurePursuit
        Default: ``IOLinearization()``.
    duration : float
        Simulated time, s (> 0).
    perturbation : Perturbation, optional
    period : float
        Output sample period, s (default 1 ms); also the step of ``method="rk4"``.
    method : {"solve_ivp", "rk4"}
        Adaptive DOP853 (rtol 1e-9; the reference) or the compiled fixed-step RK4 (IO
        linearisation only).
    initial : array_like, optional
        Start configuration; default :func:`initial_state`.
    settle_tol : float
        Error band of ``settled_time``, m.

    Returns
    -------
    TrackingResult

    Raises
    ------
    InvalidInput
        Bad arguments.
    Unreachable
        The reference needs more curvature than a car can steer, or the steering reaches
        its limit during the run.
    Singularity
        The decoupling matrix becomes singular.
    """
    if not isinstance(model, VehicleModel):
        raise InvalidInput(f"`model` must be a VehicleModel, got {type(model).__name__}")
    if not isinstance(reference, Reference):
        raise InvalidInput(f"`reference` must be a Reference (references.line(), …), got {type(reference).__name__}")
    ctrl = IOLinearization() if controller is None else controller
    if not isinstance(ctrl, IOLinearization | PurePursuit):
        raise InvalidInput(f"`controller` must be IOLinearization or PurePursuit, got {type(ctrl).__name__}")
    pert = Perturbation() if perturbation is None else perturbation
    if not isinstance(pert, Perturbation):
        raise InvalidInput(f"`perturbation` must be a Perturbation, got {type(pert).__name__}")
    T = as_positive_scalar("duration", duration)
    h = as_positive_scalar("period", period)
    fs = 1.0 / h                                    # samples per second: the grid is m steps of `period`
    check_choice("method", method, ("solve_ivp", "rk4"))
    tol = as_positive_scalar("settle_tol", settle_tol)
    check_sample_budget(sample_count(T, h), dof=3, what=f"simulating {T:.4g} s at a period of {h:g} s",
                        hint="shorten `duration` or give a longer `period`")
    m = max(int(round(T * fs)), 1)
    t = np.linspace(0.0, m / fs, m + 1)
    th = np.linspace(0.0, t[-1], 2 * m + 1)          # the half-step grid of RK4
    zh, zhd, zhdd = reference.evaluate(th)
    _check_reach(model, reference.name, th, zh, zhd, zhdd)
    q0 = initial_state(model, reference, ctrl, pert) if initial is None else model._q(initial).astype(float).copy()
    sv, sw = _slips(model, pert)
    lim = steering_limit(model)
    if method == "rk4":
        if not isinstance(ctrl, IOLinearization):
            raise InvalidInput("`method='rk4'` supports the IOLinearization controller; use method='solve_ivp' for pure pursuit")
        prm = (np.array([ctrl.offset, *ctrl.gains]) if _kind(model) == 0
               else np.array([model.wheelbase, ctrl.offset, *ctrl.gains]))
        if pert.noise > 0.0:
            noise = noise_on_grid(*pert.noise_parameters(), 0.5 / fs, th.size)
        else:
            noise = np.zeros((th.size, 2))
        Q, U, status, step = rk4_loop(_kind(model), prm, q0, zh, zhd, noise, sv, sw, 1.0 / fs, lim)
        _raise_status(status, t[min(step, m)], Q, lim)
    else:
        Q, U = _solve(model, reference, ctrl, pert, q0, t, sv, sw, lim)
    zd = zh[::2]
    z = output_point(model, Q, ctrl.offset) if isinstance(ctrl, IOLinearization) else Q[:, :2].copy()
    name = getattr(model, "label", model.name)
    return TrackingResult(model=name, controller=ctrl.name, reference_name=reference.name, t=t, reference=zd,
                          state=Q, output=z, inputs=U, error=zd - z, settle_tol=tol)


def _raise_status(status: int, when: float, Q: FloatArray, lim: float) -> None:
    if status == 1:
        raise Singularity(f"decoupling matrix singular at t={when:.4g} s (steering at ±90°) — hint: lower the gains")
    if status == 2:
        raise Unreachable(f"the steering reached its limit {np.degrees(lim):.3g}° at t={when:.4g} s: the reference "
                          "leaves the car's reach — hint: lower the gains or the initial offset, or smooth the reference")


def _commands(model, ctrl, pert, reference, q, tt):  # noqa: ANN001, ANN202
    zd, zdd, _ = reference.evaluate(tt)
    if isinstance(ctrl, IOLinearization):
        return iolin_command(model, ctrl, q, zd, zdd)
    speed = np.maximum(np.hypot(zdd[:, 0], zdd[:, 1]), 1e-6)
    goal = reference.evaluate(tt + ctrl.lookahead / speed)[0]
    return pure_pursuit_command(model, ctrl, q, zd, zdd, goal)


def _solve(model, reference, ctrl, pert, q0, t, sv, sw, lim):  # noqa: ANN001, ANN202
    gain = np.array([sv, sw])
    unic = not isinstance(model, CarLike)
    body = model if not isinstance(model, DifferentialDrive) else None

    def rhs(tt: float, q: FloatArray) -> FloatArray:
        u = _commands(model, ctrl, pert, reference, q[None], np.array([tt]))
        ua = (u + pert.noise_at(np.array([tt]))) * gain
        if unic:
            th = q[2]
            return np.array([ua[0, 0] * np.cos(th), ua[0, 0] * np.sin(th), ua[0, 1]])
        return (body.G(q) @ ua[0]) if body is not None else ua[0]  # pragma: no branch

    events = []
    if isinstance(model, CarLike):
        def hit(tt: float, q: FloatArray) -> float:
            return lim - abs(q[3])
        hit.terminal = True
        events.append(hit)
    sol = solve_ivp(rhs, (t[0], t[-1]), q0, method="DOP853", t_eval=t, rtol=_RTOL, atol=_ATOL,
                    events=events or None)
    if sol.status == 1:
        _raise_status(2, float(sol.t_events[0][0]), sol.y.T, lim)
    if sol.status != 0:  # pragma: no cover - integrator breakdown
        raise Singularity(f"solve_ivp failed: {sol.message}")
    Q = sol.y.T
    U = _commands(model, ctrl, pert, reference, Q, t)
    return Q, U
