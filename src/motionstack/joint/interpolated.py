"""The result of multi-point interpolation: a trajectory that remembers its knots."""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

import numpy as np
from numpy.typing import ArrayLike

from ..timing import Extrema, PiecewisePolynomial, extrema
from ..trajectory import JointSamples
from ..validation import FloatArray
from .knots import Knots

__all__ = ["InterpolatedTrajectory", "KNOT_ATOL"]

KNOT_ATOL = 1e-8  # rad (scaled by max(1, |q|)): "passes through a point" tolerance


class InterpolatedTrajectory:
    """A multi-point joint trajectory and the knots it was built from.

    Implements the :class:`~motionstack.Trajectory` protocol by delegating to its
    :class:`~motionstack.timing.PiecewisePolynomial` (``.piecewise``). Time 0 of the
    trajectory is the first knot: the caller's time ``t`` corresponds to ``t -
    start_time``. Times outside ``[0, duration]`` clamp to the end states.

    Attributes
    ----------
    method : str
        The method that built it (``"spline"``, ``"lspb"``, ...).
    piecewise : PiecewisePolynomial
        The representation: per-joint polynomial pieces.
    knot_times : ndarray, shape (n,)
        Knot times relative to the first knot, s.
    knot_points : ndarray, shape (n, dof)
        The points that were asked for, rad.
    knot_positions, knot_velocities, knot_accelerations : ndarray, shape (n, dof)
        The trajectory's own state at the knot times (rad, rad/s, rad/s²). For methods
        that pass near, not through, the via points, ``knot_positions`` differs from
        ``knot_points``.
    max_knot_error : float
        ``max |knot_positions − knot_points|``, rad.
    passes_through_points : bool
        Whether ``max_knot_error`` is within ``KNOT_ATOL · max(1, max |q|)``.
    start_time : float
        The caller's time of the first knot, s.
    parameters : Mapping[str, object]
        The options as resolved by the method (defaults filled in), e.g. the blend
        accelerations chosen by ``lspb``.
    condition_number : float or None
        For ``polynomial``: the 2-norm condition number of the Vandermonde system solved.
    """

    __slots__ = (
        "method",
        "piecewise",
        "knot_times",
        "knot_points",
        "start_time",
        "parameters",
        "condition_number",
        "_knot_state",
    )

    def __init__(
        self,
        method: str,
        piecewise: PiecewisePolynomial,
        knots: Knots,
        *,
        parameters: Mapping[str, object] | None = None,
        condition_number: float | None = None,
    ) -> None:
        self.method = method
        self.piecewise = piecewise
        self.knot_times = _frozen(knots.t)
        self.knot_points = _frozen(knots.q)
        self.start_time = float(knots.start_time)
        self.parameters = MappingProxyType(dict(parameters or {}))
        self.condition_number = condition_number
        self._knot_state: tuple[FloatArray, FloatArray, FloatArray, float] | None = None

    # -- knot states (computed on first use) ----------------------------------------
    def _state(self) -> tuple[FloatArray, FloatArray, FloatArray, float]:
        if self._knot_state is None:
            at = self.piecewise.sample(self.knot_times)
            err = float(np.max(np.abs(at.q - self.knot_points))) if self.knot_times.size else 0.0
            self._knot_state = (_frozen(at.q), _frozen(at.qd), _frozen(at.qdd), err)
        return self._knot_state

    @property
    def knot_positions(self) -> FloatArray:
        """The trajectory's positions at the knot times, shape (n, dof), rad."""
        return self._state()[0]

    @property
    def knot_velocities(self) -> FloatArray:
        """The trajectory's velocities at the knot times, shape (n, dof), rad/s."""
        return self._state()[1]

    @property
    def knot_accelerations(self) -> FloatArray:
        """The trajectory's accelerations at the knot times, shape (n, dof), rad/s²."""
        return self._state()[2]

    @property
    def max_knot_error(self) -> float:
        """``max |knot_positions − knot_points|``, rad."""
        return self._state()[3]

    @property
    def passes_through_points(self) -> bool:
        """Whether the trajectory meets every knot point within ``KNOT_ATOL·max(1, |q|)``."""
        scale = max(1.0, float(np.max(np.abs(self.knot_points))))
        return bool(self.max_knot_error <= KNOT_ATOL * scale)

    # -- Trajectory protocol ----------------------------------------------------------
    @property
    def duration(self) -> float:
        """Total time, s."""
        return self.piecewise.duration

    @property
    def dof(self) -> int:
        """Number of joints."""
        return self.piecewise.dof

    def sample(self, t: ArrayLike) -> JointSamples:
        """States at times ``t`` (s from the first knot, scalar or 1-D), shape (N, dof)."""
        return self.piecewise.sample(t)

    # -- analysis ---------------------------------------------------------------------
    @property
    def peak(self) -> dict[str, FloatArray]:
        """Exact largest ``|q̇|``, ``|q̈|``, ``|q⃛|`` per joint (from the pieces), shape (dof,)."""
        return self.piecewise.peak

    def extrema(self, order: int) -> Extrema:
        """Exact min/max of the ``order``-th derivative per joint (0 = position)."""
        return extrema(self.piecewise, order)

    def __repr__(self) -> str:
        return (
            f"InterpolatedTrajectory(method={self.method!r}, dof={self.dof}, "
            f"knots={self.knot_times.shape[0]}, duration={self.duration:.6g})"
        )


def _frozen(a: FloatArray) -> FloatArray:
    """A read-only float64 view (the knot arrays are private copies made by validation)."""
    a = np.asarray(a, dtype=np.float64).view()
    a.setflags(write=False)
    return a
