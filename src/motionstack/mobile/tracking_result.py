"""The result of a closed-loop tracking run: reference, actual motion, inputs, errors, summary.

A tracking run computes a motion, so its result is a trajectory (the API contract):
``duration``, ``dof`` and a vectorised ``sample(t)`` that returns
:class:`~motionstack.mobile.MobileSamples` of the simulated vehicle.

Examples
--------
>>> import numpy as np
>>> from motionstack.mobile import Unicycle, references, track
>>> res = track(Unicycle(), references.line(), duration=2.0)
>>> res.duration, res.dof
(2.0, 3)
>>> smp = res.sample(np.array([0.0, 1.0, 2.0]))
>>> smp.x.shape, bool(np.allclose(smp.x, res.state[[0, 1000, 2000], 0]))
((3,), True)
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np
from numpy.typing import ArrayLike

from ..validation import FloatArray
from .timing_law import as_times
from .trajectory import MobileSamples

__all__ = ["TrackingResult"]


@dataclass(frozen=True, slots=True, eq=False)
class TrackingResult:
    """A tracking run sampled at times ``t``; a trajectory of the simulated vehicle.

    Attributes
    ----------
    model, controller, reference_name : str
    t : ndarray (N,)
        Times, s (from 0, one output ``period`` apart).
    reference : ndarray (N, 2)
        The reference point zd(t), m.
    state : ndarray (N, n)
        The vehicle configuration (x, y, θ[, φ]), m and rad (θ continuous).
    output : ndarray (N, 2)
        The controlled point z(q) (offset point, or the vehicle point for pure pursuit), m.
    inputs : ndarray (N, 2)
        Commanded body inputs (v m/s, ω rad/s — φ̇ for cars), before perturbations.
    error : ndarray (N, 2)
        zd − z, m.
    settle_tol : float
        Band (m) used for :attr:`settled_time`.
    extras : Mapping[str, ndarray]
        Extra signals (e.g. wheel-speed references and speeds of the two-level control),
        a read-only mapping.
    """

    model: str
    controller: str
    reference_name: str
    t: FloatArray
    reference: FloatArray
    state: FloatArray
    output: FloatArray
    inputs: FloatArray
    error: FloatArray
    settle_tol: float = 0.02
    extras: Mapping[str, FloatArray] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "extras", MappingProxyType(dict(self.extras)))

    @property
    def duration(self) -> float:
        """Simulated time, s."""
        return float(self.t[-1] - self.t[0])

    @property
    def dof(self) -> int:
        """Coordinates of the configuration: 3 (x, y, θ), or 4 with a car's steering φ."""
        return int(self.state.shape[1])

    def sample(self, t: ArrayLike) -> MobileSamples:
        """The simulated vehicle at times ``t`` (s, scalar or 1-D), measured from the run's start.

        Linear interpolation of the recorded samples (exact at the recorded times); times
        outside ``[0, duration]`` clamp to the first and last samples. ``phi`` is the car's
        steering angle (0 for the other models); ``v, omega`` are the commanded inputs.
        """
        tt = as_times(t)
        grid = self.t - self.t[0]
        tc = np.clip(tt, 0.0, grid[-1])

        def at(column: FloatArray) -> FloatArray:
            return np.interp(tc, grid, column)

        phi = at(self.state[:, 3]) if self.dof == 4 else np.zeros_like(tt)
        return MobileSamples(t=tt, x=at(self.state[:, 0]), y=at(self.state[:, 1]), theta=at(self.state[:, 2]),
                             phi=phi, v=at(self.inputs[:, 0]), omega=at(self.inputs[:, 1]))

    @property
    def error_norm(self) -> FloatArray:
        """‖zd − z‖ at each sample, m."""
        return np.hypot(self.error[:, 0], self.error[:, 1])

    @property
    def rms_error(self) -> float:
        """Root mean square of ‖zd − z‖ over the samples, m."""
        return float(np.sqrt(np.mean(self.error_norm**2)))

    @property
    def max_error(self) -> float:
        """Largest ‖zd − z‖, m."""
        return float(np.max(self.error_norm))

    @property
    def final_error(self) -> float:
        """‖zd − z‖ at the last sample, m."""
        return float(self.error_norm[-1])

    @property
    def settled_time(self) -> float | None:
        """First time after which ‖e‖ ≤ ``settle_tol`` for good (s); ``None`` if it never settles."""
        e = self.error_norm
        out = np.flatnonzero(e > self.settle_tol)
        if out.size == 0:
            return float(self.t[0])
        if out[-1] == e.size - 1:
            return None
        return float(self.t[out[-1] + 1])

    def summary(self) -> dict[str, float | None]:
        """``{rms_error, max_error, final_error, settled_time}`` (m, m, m, s or None)."""
        return {"rms_error": self.rms_error, "max_error": self.max_error, "final_error": self.final_error,
                "settled_time": self.settled_time}

    def __repr__(self) -> str:
        st = self.settled_time
        settled = "never settles" if st is None else f"settled (≤ {self.settle_tol:g} m) at {st:.3g} s"
        return (f"TrackingResult({self.model}, {self.controller} on {self.reference_name}, "
                f"{self.duration:.4g} s, {self.t.size} samples: rms {self.rms_error:.3g} m, "
                f"max {self.max_error:.3g} m, final {self.final_error:.3g} m, {settled})")
