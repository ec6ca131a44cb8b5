"""Actuator torque–speed curves as a constraint ([Niku, §5.8]: the motor's torque falls with speed).

Per joint the admissible torque is ``U₀`` up to the knee speed ``ω_k`` and falls linearly
to zero at ``ω_max``:  ``|τ| + κ·max(|q̇| − ω_k, 0) ≤ U₀`` with ``κ = U₀/(ω_max − ω_k)``.

Along a path (``q̇ = q'ṡ``) the falling part reads ``±τ + κ|q'|·√x ≤ U₀ + κω_k`` with
``x = ṡ²``: concave in ``x``, so not a TOPP-RA row. Its **tangent** at a reference profile
``x̄`` (``√x ≤ √x̄/2 + x/(2√x̄)``, a concave function lies below its tangents) gives a
linear row that implies the true one: an inner approximation, exact at ``x = x̄``.
:func:`~motionstack.dynamics.time_optimal` solves first without the falling part (a
relaxation: its profile lies above the optimum), then re-linearises at each new profile
a few times; the 1 ms verification uses the exact curve.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..limits import Constraint, Evaluation, PathForm
from ..validation import FloatArray, as_positive_vector

__all__ = ["TorqueSpeedCurve"]


class TorqueSpeedCurve(Constraint):
    """``|τᵢ| ≤ Uᵢ(|q̇ᵢ|)``: flat to the knee speed, then falling linearly to zero.

    Parameters
    ----------
    robot : Robot
        With dynamics (``inverse_dynamics``, ``gravity``).
    stall_torque : array_like, shape (dof,)
        ``U₀``, N·m.
    knee_speed, max_speed : array_like, shape (dof,)
        ``ω_k < ω_max``, rad/s.

    Examples
    --------
    >>> from motionstack.robot import load_robot
    >>> ur5 = load_robot("ur5")
    >>> curve = TorqueSpeedCurve(ur5, ur5.limits.torque, [2.0] * 6, [3.5] * 6)
    >>> float(curve.torque_at(1, 2.75))      # joint 2 at 2.75 rad/s: half way down
    75.0
    """

    quantity = "speed-dependent torque"
    unit = "N·m"
    linearised = True

    def __init__(self, robot: Any, stall_torque: ArrayLike, knee_speed: ArrayLike, max_speed: ArrayLike) -> None:
        self.robot = robot
        dof = int(getattr(robot, "dof", np.size(stall_torque)))
        self.stall = as_positive_vector("stall_torque", stall_torque, size=dof)
        self.knee = as_positive_vector("knee_speed", knee_speed, size=dof)
        self.max_speed = as_positive_vector("max_speed", max_speed, size=dof)
        bad = np.flatnonzero(self.max_speed <= self.knee)
        if bad.size:
            i = int(bad[0])
            raise InvalidInput(f"`max_speed[{i}]` must be > `knee_speed[{i}]`, got {self.max_speed[i]!r} ≤ {self.knee[i]!r}")
        self.slope = self.stall / (self.max_speed - self.knee)
        self.limit = self.stall
        self._cache: tuple[int, tuple[FloatArray, FloatArray, FloatArray]] | None = None

    def __repr__(self) -> str:
        return f"TorqueSpeedCurve(stall_torque={self.stall!r}, knee_speed={self.knee!r}, max_speed={self.max_speed!r})"

    def limit_of(self, component: int) -> float:
        return float(self.stall[component])

    def torque_at(self, joint: int, speed: float) -> float:
        """Admissible torque of joint ``joint`` (0-based) at speed ``|q̇|`` (rad/s), N·m."""
        w = abs(float(speed))
        return float(max(0.0, self.stall[joint] - self.slope[joint] * max(w - self.knee[joint], 0.0)))

    def evaluate(self, samples: Any) -> Evaluation:
        """Ratios ``(|τ| + κ·max(|q̇| − ω_k, 0))/U₀`` (≤ 1 where the curve holds)."""
        if len(samples.t) == 0:
            z = np.zeros((0, self.stall.shape[0]))
            return Evaluation(self, samples.t, z, z, 1.0)
        tau = np.asarray(self.robot.inverse_dynamics(samples.q, samples.qd, samples.qdd), dtype=float)
        effective = np.abs(tau) + self.slope * np.maximum(np.abs(samples.qd) - self.knee, 0.0)
        ratio = effective / self.stall
        worst = float(np.max(ratio))
        return Evaluation(self, samples.t, effective, ratio, self.scale_for_ratio(worst))

    def _dynamics(self, geometry: Any) -> tuple[FloatArray, FloatArray, FloatArray]:
        key = id(geometry)
        if self._cache is None or self._cache[0] != key:
            q, dq, ddq = (np.asarray(getattr(geometry, n), dtype=float) for n in ("q", "dq", "ddq"))
            g = np.asarray(self.robot.gravity(q), dtype=float).reshape(q.shape)
            a = np.asarray(self.robot.inverse_dynamics(q, np.zeros_like(q), dq), dtype=float).reshape(q.shape) - g
            b = np.asarray(self.robot.inverse_dynamics(q, dq, ddq), dtype=float).reshape(q.shape) - g
            self._cache = (key, (a, b, g))
        return self._cache[1]

    def path_form(self, geometry: Any, *, x_ref: ArrayLike | None = None) -> tuple[PathForm, ...]:
        """The flat part, the speed bound and (given ``x_ref``, shape (N,)) the tangent rows."""
        a, b, c = self._dynamics(geometry)
        dq = np.asarray(geometry.dq, dtype=float)
        U = np.broadcast_to(self.stall, a.shape)
        inf = np.full(a.shape, np.inf)
        zero = np.zeros_like(a)
        wmax = np.broadcast_to(self.max_speed, a.shape)
        forms = [PathForm(self, "second-order", a, b, c, -U, U),
                 PathForm(self, "second-order", zero, dq * dq, zero, -inf, wmax * wmax, 2)]
        if x_ref is not None:
            r = np.sqrt(np.maximum(np.asarray(x_ref, dtype=float), 1e-12))[:, None]
            k = self.slope * np.abs(dq)
            H = U + self.slope * self.knee - 0.5 * k * r
            forms.append(PathForm(self, "second-order", a, b + 0.5 * k / r, c, -inf, H))
            forms.append(PathForm(self, "second-order", a, b - 0.5 * k / r, c, -H, inf))
        return tuple(forms)
