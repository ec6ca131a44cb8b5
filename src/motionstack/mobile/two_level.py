"""Two-level control of a differential drive ([Chowdhury, Q. 1]).

High level: the input–output linearising law gives (v, ω), mapped to wheel-speed
references ω_R* = (v + ωd/2)/r, ω_L* = (v − ωd/2)/r. Low level: one PID per wheel
(derivative on a first-order filtered error) drives a first-order motor
``τ·ω̇_w = −ω_w + K·u_w``. The vehicle moves with the wheels' actual speeds, so the
low-level lag shows up as tracking error.

Examples
--------
>>> from motionstack.mobile import DifferentialDrive, IOLinearization, references
>>> from motionstack.mobile.two_level import track_two_level
>>> res = track_two_level(DifferentialDrive(), references.circle(), controller=IOLinearization(gains=(2.0, 2.0)),
...                       duration=5.0)
>>> res.max_error < 0.05
True
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from ..budget import check_sample_budget, sample_count
from ..errors import InvalidInput, Singularity
from ..validation import FloatArray, as_positive_scalar, as_scalar
from .closed_loop import initial_state
from .controllers import IOLinearization, iolin_command, output_point
from .models import DifferentialDrive
from .perturbation import Perturbation
from .references import Reference
from .tracking_result import TrackingResult

__all__ = ["WheelPID", "Motor", "track_two_level"]


@dataclass(frozen=True, slots=True)
class WheelPID:
    """Per-wheel PID on the speed error: gains kp (V·s/rad), ki (V/rad), kd (V·s²/rad), derivative filter (rad/s)."""

    kp: float = 5.0
    ki: float = 20.0
    kd: float = 0.01
    derivative_filter: float = 200.0

    def __post_init__(self) -> None:
        for name in ("kp", "ki", "kd"):
            x = as_scalar(name, getattr(self, name))
            if x < 0:
                raise InvalidInput(f"PID gain `{name}` must be ≥ 0, got {x!r}")
            object.__setattr__(self, name, x)
        object.__setattr__(self, "derivative_filter", as_positive_scalar("derivative_filter", self.derivative_filter))


@dataclass(frozen=True, slots=True)
class Motor:
    """First-order wheel drive: ``time_constant`` τ (s) and steady-state ``gain`` K (rad/s per V)."""

    time_constant: float = 0.05
    gain: float = 1.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "time_constant", as_positive_scalar("time_constant", self.time_constant))
        object.__setattr__(self, "gain", as_positive_scalar("gain", self.gain))


def track_two_level(
    model: DifferentialDrive,
    reference: Reference,
    *,
    controller: IOLinearization | None = None,
    pid: WheelPID | None = None,
    motor: Motor | None = None,
    duration: float = 10.0,
    perturbation: Perturbation | None = None,
    period: float = 1e-3,
    settle_tol: float = 0.02,
) -> TrackingResult:
    """Simulate high-level IO linearisation over per-wheel PID loops (solve_ivp, LSODA: the wheel loops are stiff).

    Returns a :class:`TrackingResult` whose ``extras`` hold ``wheel_reference`` and
    ``wheel_speed`` (N, 2) as (right, left), rad/s. Perturbations: initial offset, noise
    added to the wheel-speed references (rad/s), slip on the delivered wheel motion.

    Parameters
    ----------
    model : DifferentialDrive
    reference : Reference
    controller : IOLinearization, optional
        The high-level law; default ``IOLinearization()``.
    pid : WheelPID, optional
        The wheel speed loops; default ``WheelPID()``.
    motor : Motor, optional
        The wheel drives; default ``Motor()``.
    duration : float
        Simulated time, s (> 0).
    perturbation : Perturbation, optional
    period : float
        Output sample period, s (default 1 ms).
    settle_tol : float
        Error band of ``settled_time``, m.

    Raises
    ------
    InvalidInput
        A model other than :class:`DifferentialDrive`, or bad arguments.
    """
    if not isinstance(model, DifferentialDrive):
        raise InvalidInput(f"two-level control needs a DifferentialDrive, got {type(model).__name__}")
    if not isinstance(reference, Reference):
        raise InvalidInput(f"`reference` must be a Reference, got {type(reference).__name__}")
    ctrl = IOLinearization() if controller is None else controller
    if not isinstance(ctrl, IOLinearization):
        raise InvalidInput(f"`controller` must be IOLinearization, got {type(ctrl).__name__}")
    pid = WheelPID() if pid is None else pid
    motor = Motor() if motor is None else motor
    pert = Perturbation() if perturbation is None else perturbation
    T = as_positive_scalar("duration", duration)
    h = as_positive_scalar("period", period)
    fs = 1.0 / h                                    # samples per second: the grid is m steps of `period`
    check_sample_budget(sample_count(T, h), dof=3, what=f"simulating {T:.4g} s at a period of {h:g} s",
                        hint="shorten `duration` or give a longer `period`")
    m = max(int(round(T * fs)), 1)
    t = np.linspace(0.0, m / fs, m + 1)
    q0 = initial_state(model, reference, ctrl, pert)
    keep = 1.0 - pert.slip
    r, d = model.wheel_radius, model.track
    tau, K, N = motor.time_constant, motor.gain, pid.derivative_filter

    def wheel_refs(q: FloatArray, tt: FloatArray) -> FloatArray:
        zd, zdd, _ = reference.evaluate(tt)
        u = iolin_command(model, ctrl, q, zd, zdd)
        wr, wl = model.wheel_speeds(u[:, 0], u[:, 1])
        return np.stack([wr, wl], -1) + pert.noise_at(tt)

    w0 = wheel_refs(q0[None], np.array([0.0]))[0]
    # state: x, y, θ | ω_R, ω_L | ∫e_R, ∫e_L | filtered e_R, e_L; integrators preloaded to hold w0
    y0 = np.concatenate([q0, w0, w0 / (K * pid.ki) if pid.ki > 0 else np.zeros(2), np.zeros(2)])
    if pid.ki == 0:
        y0[3:5] = 0.0

    def rhs(tt: float, y: FloatArray) -> FloatArray:
        q, w, integ, filt = y[:3], y[3:5], y[5:7], y[7:9]
        e = wheel_refs(q[None], np.array([tt]))[0] - w
        u = pid.kp * e + pid.ki * integ + pid.kd * N * (e - filt)
        wd = (-w + K * u) / tau
        wr, wl = keep * w[0], keep * w[1]
        v, om = 0.5 * r * (wr + wl), r * (wr - wl) / d
        th = q[2]
        return np.concatenate([[v * np.cos(th), v * np.sin(th), om], wd, e, N * (e - filt)])

    sol = solve_ivp(rhs, (0.0, t[-1]), y0, method="LSODA", t_eval=t, rtol=1e-7, atol=1e-9)
    if sol.status != 0:  # pragma: no cover
        raise Singularity(f"solve_ivp failed: {sol.message}")
    Y = sol.y.T
    Q = Y[:, :3]
    wref = wheel_refs(Q, t)
    zd, _, _ = reference.evaluate(t)
    z = output_point(model, Q, ctrl.offset)
    wr, wl = Y[:, 3], Y[:, 4]
    v, om = model.body_velocity(wr, wl)
    return TrackingResult(model="diffdrive", controller="io-linearization + wheel PID", reference_name=reference.name,
                          t=t, reference=zd, state=Q, output=z, inputs=np.stack([v, om], -1), error=zd - z,
                          settle_tol=as_positive_scalar("settle_tol", settle_tol),
                          extras={"wheel_reference": wref, "wheel_speed": Y[:, 3:5].copy()})
