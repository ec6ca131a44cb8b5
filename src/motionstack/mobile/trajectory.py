"""A timed vehicle motion: a flat-output path with a timing law, sampled as x, y, θ, φ, v, ω.

Examples
--------
>>> import numpy as np
>>> from motionstack.limits import CartesianLimits
>>> from motionstack.mobile import CarLike, plan_trajectory
>>> traj = plan_trajectory(CarLike(), [1, 1, 0, 0], [4, 4, 0, 0],
...                        cartesian=CartesianLimits(linear_velocity=1.0), steering_velocity=1.0)
>>> smp = traj.sample(np.linspace(0.0, traj.duration, 5))
>>> bool(np.max(np.abs(smp.v)) <= 1.0 + 1e-9 and np.max(np.abs(smp.omega)) <= 1.0 + 1e-9)
True
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from ..limits import CartesianLimits
from ..trajectory import Samples
from ..validation import FloatArray, check_choice
from .angles import wrap_angle
from .flat_path import FlatPath, plan_path
from .models import VehicleModel
from .timing_law import (
    TabulatedTiming,
    UniformTiming,
    as_times,
    check_limits,
    time_optimal_timing,
    uniform_timing,
)

__all__ = ["MobileSamples", "MobileTrajectory", "plan_trajectory"]


@dataclass(frozen=True, slots=True, eq=False)
class MobileSamples(Samples):
    """Sampled vehicle motion: the shared :class:`~motionstack.trajectory.Samples` with the vehicle's channels.

    Every array has shape (N,), the sample axis first.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Times, s.
    x, y : ndarray, shape (N,)
        Position of the reference point (rear axle, centre), m.
    theta : ndarray, shape (N,)
        Heading, rad (continuous).
    phi : ndarray, shape (N,)
        Steering of a car, front wheel angle of a rhombic vehicle, else 0; rad.
    v : ndarray, shape (N,)
        Driving speed, m/s (signed, negative in reverse).
    omega : ndarray, shape (N,)
        The model's second input: the yaw rate, or a car's steering rate; rad/s.
    """

    x: FloatArray
    y: FloatArray
    theta: FloatArray
    phi: FloatArray
    v: FloatArray
    omega: FloatArray

    def table(self) -> FloatArray:
        """Columns t, x, y, θ, φ, v, ω as an (N, 7) array."""
        return np.column_stack([self.t, self.x, self.y, self.theta, self.phi, self.v, self.omega])


@dataclass(frozen=True, slots=True, eq=False)
class MobileTrajectory:
    """A planned vehicle motion: ``path`` timed by ``timing``; ``sample(t)`` is vectorised.

    A :class:`~motionstack.trajectory.Trajectory` (``duration``, ``dof``, ``sample``) whose
    samples are :class:`MobileSamples`. Times outside ``[0, duration]`` clamp to the end
    configurations with zero inputs. ``cartesian`` and ``steering_velocity`` are the limits it
    was timed under (``None`` when it was timed otherwise).
    """

    path: FlatPath
    timing: UniformTiming | TabulatedTiming
    cartesian: CartesianLimits | None = None
    steering_velocity: float | None = None

    @property
    def model(self) -> VehicleModel:
        return self.path.model

    @property
    def duration(self) -> float:
        """Total time, s."""
        return float(self.timing.duration)

    @property
    def dof(self) -> int:
        """Coordinates of the configuration: 3 (x, y, θ), or 4 with a car's steering φ."""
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
        return MobileSamples(t=tt, x=q[:, 0], y=q[:, 1], theta=q[:, 2], phi=phi, v=vt * sd, omega=wt * sd)

    def final_state(self) -> FloatArray:
        """(x, y, θ, φ) at the end (SI, θ canonical in (−π, π])."""
        q = self.path.configuration(1.0)[0]
        return np.array([q[0], q[1], float(wrap_angle(q[2])), float(self.path.steering(1.0)[0])])

    def peaks(self, *, n: int = 4001) -> dict[str, float]:
        """Largest |v| (m/s), |ω| (rad/s) and |φ| (rad) on a dense time grid of ``n`` samples."""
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
    cartesian: CartesianLimits,
    steering_velocity: float | None = None,
    timing: Literal["uniform", "optimal"] = "uniform",
    gains: float | tuple[float, float] | None = None,
    reverse: bool = False,
    degree: int | None = None,
) -> MobileTrajectory:
    """Plan a flat-output path (:func:`plan_path`) and time it under the base's limits.

    Parameters
    ----------
    model : VehicleModel
    start, goal : array_like
        Configurations (x, y, θ[, φ]), m and rad.
    cartesian : CartesianLimits
        The base's Cartesian limits: ``linear_velocity`` bounds |v| (m/s),
        ``angular_velocity`` the yaw rate (rad/s), ``linear_acceleration`` and
        ``angular_acceleration`` their rates (m/s², rad/s²); ``None`` = unbounded.
    steering_velocity : float, optional
        A car's steering-rate bound |φ̇|, rad/s (the car's second input; cars only).
    timing : {"uniform", "optimal"}
        ``"uniform"`` gives s = t/T with the shortest T ([Chowdhury, Q. 1]); ``"optimal"``
        the time-optimal non-uniform s(t).
    gains, reverse, degree
        As :func:`plan_path`.

    Raises
    ------
    InvalidInput
        What :func:`plan_path`, :func:`uniform_timing` and :func:`time_optimal_timing` raise.
    """
    check_choice("timing", timing, ("uniform", "optimal"))
    steering_velocity = check_limits(model, cartesian, steering_velocity)
    path = plan_path(model, start, goal, gains=gains, reverse=reverse, degree=degree)
    law = (uniform_timing(path, cartesian, steering_velocity=steering_velocity) if timing == "uniform"
           else time_optimal_timing(path, cartesian, steering_velocity=steering_velocity))
    return MobileTrajectory(path=path, timing=law, cartesian=cartesian, steering_velocity=steering_velocity)
