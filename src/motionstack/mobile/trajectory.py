"""A timed vehicle motion: a flat-output path with a timing law, sampled as x, y, θ, φ, v, ω.

Examples
--------
>>> import numpy as np
>>> from motionstack.mobile import Bounds, CarLike, plan_trajectory
>>> traj = plan_trajectory(CarLike(), [1, 1, 0, 0], [4, 4, 0, 0], bounds=Bounds(v_max=1.0, omega_max=1.0))
>>> smp = traj.sample(np.linspace(0.0, traj.duration, 5))
>>> bool(np.max(np.abs(smp.v)) <= 1.0 + 1e-9 and np.max(np.abs(smp.omega)) <= 1.0 + 1e-9)
True
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import FloatArray, check_choice
from .angles import wrap_angle
from .flat_path import FlatPath, plan_path
from .models import VehicleModel
from .timing_law import (
    Bounds,
    TabulatedTiming,
    UniformTiming,
    as_times,
    time_optimal_timing,
    uniform_timing,
)

__all__ = ["MobileSamples", "MobileTrajectory", "plan_trajectory"]


@dataclass(frozen=True, slots=True, eq=False)
class MobileSamples:
    """Sampled vehicle motion; every array has shape (N,).

    Attributes: ``t`` (s), ``x, y`` (m), ``theta`` (rad, continuous), ``phi`` (rad: steering
    of a car, front wheel angle of a rhombic vehicle, else 0), ``v`` (m/s, signed), ``omega``
    (rad/s: yaw rate, or a car's steering rate), ``s`` and ``sdot`` (path parameter, 1/s).
    """

    t: FloatArray
    x: FloatArray
    y: FloatArray
    theta: FloatArray
    phi: FloatArray
    v: FloatArray
    omega: FloatArray
    s: FloatArray
    sdot: FloatArray

    def __len__(self) -> int:
        return int(self.t.shape[0])

    def table(self) -> FloatArray:
        """Columns t, x, y, θ, φ, v, ω as an (N, 7) array."""
        return np.column_stack([self.t, self.x, self.y, self.theta, self.phi, self.v, self.omega])


@dataclass(frozen=True, slots=True, eq=False)
class MobileTrajectory:
    """A planned vehicle motion: ``path`` timed by ``timing``; ``sample(t)`` is vectorised.

    Times outside ``[0, duration]`` clamp to the end configurations with zero inputs.
    """

    path: FlatPath
    timing: UniformTiming | TabulatedTiming
    bounds: Bounds | None = None

    @property
    def model(self) -> VehicleModel:
        return self.path.model

    @property
    def duration(self) -> float:
        """Total time, s."""
        return float(self.timing.duration)

    @property
    def dof(self) -> int:
        return self.path.model.n

    @property
    def length(self) -> float:
        """Path length, m."""
        return self.path.length

    def sample(self, t: ArrayLike) -> MobileSamples:
        """States and inputs at times ``t`` (s, scalar or 1-D)."""
        tt = as_times(t)
        s, sd, _ = self.timing.evaluate(tt)
        q = self.path.configuration(s)
        vt, wt = self.path.inputs(s)
        phi = self.path.steering(s)
        return MobileSamples(t=tt, x=q[:, 0], y=q[:, 1], theta=q[:, 2], phi=phi, v=vt * sd, omega=wt * sd,
                             s=s, sdot=sd)

    def final_state(self) -> FloatArray:
        """(x, y, θ, φ) at the end (SI, θ canonical in (−π, π])."""
        q = self.path.configuration(1.0)[0]
        return np.array([q[0], q[1], float(wrap_angle(q[2])), float(self.path.steering(1.0)[0])])

    def peaks(self, n: int = 4001) -> dict[str, float]:
        """Largest |v| (m/s), |ω| (rad/s) and |φ| (rad) on a dense time grid."""
        smp = self.sample(np.linspace(0.0, self.duration, n))
        return {"v": float(np.max(np.abs(smp.v))), "omega": float(np.max(np.abs(smp.omega))),
                "steering": float(np.max(np.abs(smp.phi)))}

    def summary(self) -> dict[str, object]:
        """``{duration, length, final_state, max_v, max_omega, max_steering}`` (SI)."""
        pk = self.peaks()
        return {"duration": self.duration, "length": self.length, "final_state": self.final_state().tolist(),
                "max_v": pk["v"], "max_omega": pk["omega"], "max_steering": pk["steering"]}

    def __repr__(self) -> str:
        kind = "uniform" if isinstance(self.timing, UniformTiming) else "time-optimal"
        f = self.final_state()
        return (f"MobileTrajectory({getattr(self.model, 'label', self.model.name)}, {kind}, "
                f"duration {self.duration:.4g} s, length {self.length:.4g} m, "
                f"ends at (x={f[0]:.4g}, y={f[1]:.4g}, θ={np.degrees(f[2]):.4g}°, φ={np.degrees(f[3]):.4g}°))")


def plan_trajectory(
    model: VehicleModel,
    start: ArrayLike,
    goal: ArrayLike,
    *,
    bounds: Bounds,
    timing: Literal["uniform", "optimal"] = "uniform",
    gains: float | tuple[float, float] | None = None,
    reverse: bool = False,
    degree: int | None = None,
) -> MobileTrajectory:
    """Plan a flat-output path (:func:`plan_path`) and time it under ``bounds``.

    ``timing="uniform"`` gives s = t/T with the shortest T ([Chowdhury, Q. 1]);
    ``"optimal"`` the time-optimal non-uniform s(t). Raises what :func:`plan_path`,
    :func:`uniform_timing` and :func:`time_optimal_timing` raise.
    """
    check_choice("timing", timing, ("uniform", "optimal"))
    if not isinstance(bounds, Bounds):
        raise InvalidInput(f"`bounds` must be a Bounds(v_max=…, omega_max=…), got {type(bounds).__name__}")
    path = plan_path(model, start, goal, gains=gains, reverse=reverse, degree=degree)
    law = uniform_timing(path, bounds) if timing == "uniform" else time_optimal_timing(path, bounds)
    return MobileTrajectory(path=path, timing=law, bounds=bounds)
