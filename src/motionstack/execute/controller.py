"""Axis-controller simulation: the robot's forward dynamics under joint-space control at 1 kHz.

Two laws, both written on the tracking error ``e = q_d − q``:

* ``'computed_torque'`` (default) — inverse-dynamics control
  ``τ = M(q)(q̈_d + Kp·e + Kd·ė) + C(q, q̇)q̇ + g(q)``, which linearises the arm exactly, so
  every joint's error obeys ``ë + Kd·ė + Kp·e = 0`` on any model (light or heavy links,
  strongly coupled or not);
* ``'pid'`` — decentralised PID, one loop per axis as in a drive, with gravity
  compensation and acceleration feed-forward and its gains scaled by the joint's inertia
  along the trajectory: ``τ = g(q) + m(q_d)∘(q̈_d + Kp·e + Kd·ė + Ki·∫e)`` with
  ``m = diag M(q_d)`` (refreshed every 10 ms). The continuous loop is stable, but the
  off-diagonal inertia raises the effective gains by the eigenvalues of ``M⁻¹·diag M``;
  on arms whose light distal links are strongly coupled (planar3r) the 1 kHz sampled loop
  then diverges — which the simulation reports rather than hides.

Gains follow from one ``bandwidth`` ``f`` (Hz): ``ω = 2πf``, ``Kp = ω²``, ``Kd = 2ζω``,
``Ki = ki_ratio·ω³``. The plant is integrated with semi-implicit Euler at the controller
period, starting on the desired trajectory. Pinocchio's ABA/RNEA are called directly per
step (the loop is sequential by nature; its arithmetic is kept minimal). A state that
becomes non-finite or a tracking error above ``error_bound`` raises
:class:`ControllerDiverged` naming the time and the joint — never a result.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..errors import InvalidInput, LimitViolation
from ..robot import Robot
from ..trajectory import JointSamples
from ..validation import FloatArray, as_positive_scalar, check_choice
from .modes import CONTROL_LAWS, ControlLaw

__all__ = ["AxisSimulator", "ControllerDiverged", "ControllerGains", "ControllerResult", "simulate_axes"]

_MASS_REFRESH = 10  # controller periods between refreshes of diag M(q_d) (10 ms at 1 ms)
_CHECK_EVERY = 10  # controller periods between divergence checks
_MAX_OMEGA_DT = 0.5  # ω·dt above this: the discrete loop is no longer a sampled continuous one


class ControllerDiverged(LimitViolation):
    """The simulated axis controllers lost the trajectory (``time`` s, ``joint`` from 1)."""

    def __init__(self, message: str, *, time: float, joint: int) -> None:
        super().__init__(message)
        self.time = time
        self.joint = joint


@dataclass(frozen=True, slots=True)
class ControllerGains:
    """The axis controllers: law, bandwidth and the tracking-error bound of the simulation.

    Attributes
    ----------
    bandwidth : float
        Closed-loop natural frequency ``f``, Hz (``ω = 2πf``; default 10 Hz ≈ 63 rad/s);
        ``ω·period`` must stay ≤ 0.5 at the controller period.
    zeta : float
        Damping ratio, > 0 (1 = critically damped).
    ki_ratio : float
        Integral action ``Ki = ki_ratio·ω³``, ≥ 0 (PID only; < 2ζ keeps the loop stable).
    law : {'computed_torque', 'pid'}
        See the module notes (default ``'computed_torque'``, stable on every model).
    error_bound : float
        Largest tracking error |q_d − q| accepted, rad (m for prismatic joints); above it
        the simulation raises :class:`ControllerDiverged`.

    Raises
    ------
    InvalidInput
        An unknown law (e.g. ``'PID'``), a non-positive bandwidth, damping or bound, a
        negative ``ki_ratio`` or one that makes the PID loop unstable.

    Examples
    --------
    >>> g = ControllerGains(bandwidth=5.0, law="computed_torque")
    >>> round(g.omega, 6)
    31.415927
    >>> ControllerGains(law="PID")
    Traceback (most recent call last):
    ...
    motionstack.errors.InvalidInput: unknown `law` 'PID'; choose one of: computed_torque, pid
    """

    bandwidth: float = 10.0
    zeta: float = 1.0
    ki_ratio: float = 0.1
    law: ControlLaw = "computed_torque"
    error_bound: float = 0.05

    def __post_init__(self) -> None:
        check_choice("law", self.law, CONTROL_LAWS)
        for name in ("bandwidth", "zeta", "error_bound"):
            object.__setattr__(self, name, as_positive_scalar(name, getattr(self, name)))
        ki = self.ki_ratio
        if isinstance(ki, bool) or not isinstance(ki, (int, float)) or not math.isfinite(ki) or ki < 0:
            raise InvalidInput(f"`ki_ratio` must be a finite number ≥ 0, got {ki!r}")
        if ki >= 2.0 * self.zeta:
            # s³ + 2ζω s² + ω² s + kω³ is Hurwitz iff 2ζ > k (Routh)
            raise InvalidInput(f"`ki_ratio` = {ki!r} makes the PID loop unstable: it must be below 2·zeta = "
                               f"{2 * self.zeta:g}")
        object.__setattr__(self, "ki_ratio", float(ki))

    @property
    def omega(self) -> float:
        """Natural frequency ω = 2π·bandwidth, rad/s."""
        return 2.0 * math.pi * self.bandwidth


@dataclass(frozen=True, slots=True, eq=False, repr=False)
class ControllerResult:
    """Simulated joint positions (N, dof), torques (N, dof) and tracking errors (N, dof).

    Positions and errors in rad (m for prismatic joints), torques in N·m (N).
    """

    q: FloatArray
    tau: FloatArray
    error: FloatArray

    @property
    def max_error(self) -> FloatArray:
        """Largest |q_d − q| per joint, rad (m)."""
        return np.max(np.abs(self.error), axis=0) if self.error.shape[0] else np.zeros(self.error.shape[1])

    def __repr__(self) -> str:
        worst = float(np.max(self.max_error)) if self.max_error.size else 0.0
        return f"ControllerResult({self.q.shape[0]} steps, dof={self.q.shape[1]}, max tracking error={worst:.3g})"


def simulate_axes(robot: Robot, desired: JointSamples, *, gains: ControllerGains | None = None) -> ControllerResult:
    """Track ``desired`` (uniform period) with the robot's rigid-body dynamics.

    Parameters
    ----------
    robot : Robot
        Needs a dynamic model (``robot.has_dynamics``).
    desired : JointSamples
        Desired joint motion at a uniform period (the controller period; the last step
        may be shorter, ending the motion exactly), SI units.
    gains : ControllerGains, optional
        Law, bandwidth and divergence bound (default: computed torque at 10 Hz).

    Returns
    -------
    ControllerResult

    Raises
    ------
    InvalidInput
        No dynamic model, a non-uniform period, or a bandwidth too high for the period.
    ControllerDiverged
        The state became non-finite or a tracking error exceeded ``gains.error_bound``
        (the message names the time and the joint, from 1).

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.joint import point_to_point
    >>> from motionstack.robot import load_robot
    >>> arm = load_robot("planar2r")
    >>> traj = point_to_point([0.0, 0.0], [0.5, -0.4], limits=arm.limits, law="quintic")
    >>> res = simulate_axes(arm, traj.sample(np.arange(0.0, traj.duration, 1e-3)))
    >>> bool(np.max(res.max_error) < 1e-2)
    True
    """
    n = desired.q.shape[0]
    if n < 2:
        _validated(robot, gains)
        return ControllerResult(desired.q.copy(), np.zeros_like(desired.q), np.zeros_like(desired.q))
    return AxisSimulator(robot, gains, period=float(desired.t[1] - desired.t[0])).track(desired)


class AxisSimulator:
    """The axis-controller simulation run chunk by chunk, its state carried between chunks.

    :meth:`track` on consecutive chunks of one desired motion gives exactly the result of
    one call on the whole motion (:func:`simulate_axes`): the plant state, the PID
    integral and the inertia refresh phase carry over.

    Parameters
    ----------
    robot : Robot
        Needs a dynamic model.
    gains : ControllerGains or None
        Law, bandwidth and divergence bound (``None``: the defaults).
    period : float
        The controller period, s.

    Raises
    ------
    InvalidInput
        No dynamic model, bad gains, or a bandwidth too high for ``period``.

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.joint import point_to_point
    >>> from motionstack.robot import load_robot
    >>> arm = load_robot("planar2r")
    >>> traj = point_to_point([0.0, 0.0], [0.5, -0.4], limits=arm.limits, law="quintic")
    >>> t = np.arange(0.0, 1.0, 1e-3)
    >>> sim = AxisSimulator(arm, None, period=1e-3)
    >>> parts = [sim.track(traj.sample(t[i:i + 300])) for i in range(0, t.size, 300)]
    >>> bool(np.array_equal(np.concatenate([p.q for p in parts]), simulate_axes(arm, traj.sample(t)).q))
    True
    """

    def __init__(self, robot: Robot, gains: ControllerGains | None, *, period: float) -> None:
        gains = _validated(robot, gains)
        dt = period
        if not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
            raise InvalidInput("`desired` must be sampled at a uniform, positive period (the last step may be shorter)")
        omega = gains.omega
        if omega * dt > _MAX_OMEGA_DT:
            raise InvalidInput(f"bandwidth {gains.bandwidth:g} Hz is too high for the controller period {dt * 1e3:g} ms "
                               f"(ω·dt = {omega * dt:.3g} > {_MAX_OMEGA_DT}); at most {_MAX_OMEGA_DT / dt / (2 * math.pi):.4g} Hz")
        self.gains = gains
        self.dt = float(dt)
        self.model = robot.pinocchio_model
        self.data = self.model.createData()
        self.kp, self.kd = omega**2, 2.0 * gains.zeta * omega
        self.ki = gains.ki_ratio * omega**3 if gains.law == "pid" else 0.0
        self.steps = 0  # controller periods simulated so far
        self._t_last: float | None = None
        self._short = False  # a shorter last step was seen: the motion has ended
        self._q: FloatArray | None = None  # plant position and velocity
        self._v: FloatArray | None = None
        self._z: FloatArray | None = None  # PID state [q, v, Σq]
        self._q_sum: FloatArray | None = None  # PID: Σ q_d so far
        self._m_row: FloatArray | None = None  # PID: the last diag M(q_d) row

    def _check_period(self, t: FloatArray) -> None:
        dt = self.dt
        steps = np.diff(t) if self._t_last is None else np.diff(np.concatenate([[self._t_last], t]))
        if self._short and t.size:
            raise InvalidInput("`desired` continues after its shorter last step")
        if steps.size == 0:
            return
        uniform = np.abs(steps[:-1] - dt) <= 1e-9 + 1e-6 * dt
        if not np.all(uniform) or not 0 < steps[-1] <= dt * (1 + 1e-6):
            raise InvalidInput("`desired` must be sampled at a uniform, positive period (the last step may be shorter)")
        self._short = bool(abs(steps[-1] - dt) > 1e-9 + 1e-6 * dt)

    def track(self, desired: JointSamples) -> ControllerResult:
        """Simulate the next chunk ``desired`` of the motion (times after the previous chunk's).

        Only the motion's very last step may be shorter than the period. Raises :class:`ControllerDiverged` at the first sample off the trajectory.
        """
        n, dof = desired.q.shape
        if n == 0:
            return ControllerResult(np.zeros((0, dof)), np.zeros((0, dof)), np.zeros((0, dof)))
        self._check_period(desired.t)
        if self._q is None:  # the simulation starts on the desired trajectory
            self._q = desired.q[0].copy()
            self._v = desired.qd[0].copy()
            self._z = np.concatenate([desired.q[0], desired.qd[0], np.zeros(dof)])
            self._q_sum = np.zeros(dof)
        q_out = np.empty((n, dof))
        tau_out = np.empty((n, dof))
        with np.errstate(all="ignore"):  # a diverging state is detected below, not warned about
            if self.gains.law == "pid":
                self._pid(desired, q_out, tau_out)
            else:
                self._computed_torque(desired, q_out, tau_out)
        self.steps += n
        self._t_last = float(desired.t[-1])
        return ControllerResult(q_out, tau_out, desired.q - q_out)

    def _pid(self, desired: JointSamples, q_out: FloatArray, tau_out: FloatArray) -> None:
        """Inertia-scaled PID with gravity compensation and acceleration feed-forward."""
        model, data, dt, kp, kd, ki = self.model, self.data, self.dt, self.kp, self.kd, self.ki
        bound = self.gains.error_bound
        qd_des, vd_des, ad_des = desired.q, desired.qd, desired.qdd
        n, dof = qd_des.shape
        # Everything that depends only on the desired motion is computed up front, vectorised:
        # u[k] = m∘(q̈_d + Kp·q_d + Kd·q̇_d + Ki·Σq_d·dt), so that the loop needs
        # τ = g(q) + u[k] − m∘(Kp·q + Kd·v + Ki·Σq·dt) (m = diag M(q_d), refreshed every 10 ms).
        m_diag = np.empty((n, dof))
        first = (-self.steps) % _MASS_REFRESH  # local index of the first refresh in this chunk
        if first:
            m_diag[:first] = self._m_row
        for k in range(first, n, _MASS_REFRESH):
            m_diag[k : k + _MASS_REFRESH] = np.diag(pin.crba(model, data, qd_des[k]))
        self._m_row = m_diag[-1].copy()
        q_sum = np.cumsum(np.concatenate([self._q_sum[None, :], qd_des]), axis=0)[1:]
        self._q_sum = q_sum[-1].copy()
        u = m_diag * (ad_des + kp * qd_des + kd * vd_des + ki * dt * q_sum)
        # state z = [q, v, Σq] in one vector so the feedback is one mat-vec: K·z
        z = self._z
        qz, vz, sz = z[:dof], z[dof : 2 * dof], z[2 * dof :]
        eye = np.eye(dof)
        K = np.hstack([kp * eye, kd * eye, (ki * dt) * eye])
        step = np.empty(dof)
        close = (_CHECK_EVERY - 1 - self.steps) % _CHECK_EVERY  # local steps that end a check block
        lo = 0
        for k in range(n):  # sequential by nature: each step integrates the last
            sz += qz
            q_out[k] = qz
            tau = tau_out[k]
            np.multiply(m_diag[k], K @ z, out=step)
            np.subtract(u[k], step, out=tau)
            tau += pin.computeGeneralizedGravity(model, data, qz)
            np.multiply(pin.aba(model, data, qz, vz, tau), dt, out=step)
            vz += step
            np.multiply(vz, dt, out=step)
            qz += step
            if k % _CHECK_EVERY == close:
                _check(qd_des, q_out, desired.t, lo, k + 1, bound)
                lo = k + 1
        _check(qd_des, q_out, desired.t, lo, n, bound)

    def _computed_torque(self, desired: JointSamples, q_out: FloatArray, tau_out: FloatArray) -> None:
        """Inverse-dynamics control: ``τ = RNEA(q, v, q̈_d + Kp·e + Kd·ė)``."""
        model, data, dt, kp, kd = self.model, self.data, self.dt, self.kp, self.kd
        bound = self.gains.error_bound
        t, qd_des, vd_des, ad_des = desired.t, desired.q, desired.qd, desired.qdd
        n, dof = qd_des.shape
        q, v = self._q, self._v
        ref = ad_des + kp * qd_des + kd * vd_des
        step = np.empty(dof)
        close = (_CHECK_EVERY - 1 - self.steps) % _CHECK_EVERY  # local steps that end a check block
        lo = 0
        for k in range(n):  # sequential by nature: each step integrates the last
            tau = pin.rnea(model, data, q, v, ref[k] - kp * q - kd * v)
            q_out[k] = q
            tau_out[k] = tau
            np.multiply(pin.aba(model, data, q, v, tau), dt, out=step)
            v += step
            np.multiply(v, dt, out=step)
            q += step
            if k % _CHECK_EVERY == close:
                _check(qd_des, q_out, t, lo, k + 1, bound)
                lo = k + 1
        _check(qd_des, q_out, t, lo, n, bound)


def _validated(robot: Robot, gains: ControllerGains | None) -> ControllerGains:
    gains = ControllerGains() if gains is None else gains
    if not isinstance(gains, ControllerGains):
        raise InvalidInput(f"`gains` must be a ControllerGains, got {type(gains).__name__}")
    if not getattr(robot, "has_dynamics", False):
        raise InvalidInput(f"{getattr(robot, 'name', type(robot).__name__)} has no dynamic model (no inertial parameters) "
                           "to simulate the controllers with")
    return gains


def _check(q_des: FloatArray, q: FloatArray, t: FloatArray, lo: int, hi: int, bound: float) -> None:
    """Raise :class:`ControllerDiverged` at the first sample in ``[lo, hi)`` off the trajectory."""
    block = np.abs(q_des[lo:hi] - q[lo:hi])
    bad = ~(block <= bound)  # NaN compares False: counted as bad
    if not bad.any():
        return
    i, j = (int(x) for x in np.argwhere(bad)[0])
    value = block[i, j]
    what = "became non-finite" if not np.isfinite(value) else f"tracking error {value:.3g} exceeds the bound {bound:g}"
    raise ControllerDiverged(
        f"the simulated axis controller diverged: joint {j + 1} {what} at t = {t[lo + i]:.4g} s "
        "— use the computed_torque law, lower the bandwidth, or slow the motion down",
        time=float(t[lo + i]), joint=j + 1)

