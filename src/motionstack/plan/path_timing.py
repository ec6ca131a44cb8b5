"""Timing a certified polyline: one synchronised rest-to-rest motion per straight edge.

Edge *k* from ``q_k`` to ``q_{k+1}`` is ``q(t) = q_k + s(t)·Δq`` with a scalar double-S
(jerk-limited) or trapezoidal law ``s: 0 → 1`` whose limits are the tightest joint's,
``v_s = min_i v_i / |Δq_i|`` (likewise acceleration and jerk). Every joint therefore
stays on the straight, certified edge and within its limits, and stops at each
waypoint. The time-optimal version — one non-stop motion along a smoothed path under
the path-form constraints — belongs to the ``dynamics`` package (TOPP).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..joint import point_to_point
from ..limits import JointLimits
from ..trajectory import JointSamples
from ..validation import FloatArray, as_float_array, as_times

__all__ = ["PlannedTrajectory", "time_path"]

_STILL = 1e-12


class PlannedTrajectory:
    """Stop-and-go joint trajectory along a polyline (the :class:`~motionstack.Trajectory` protocol).

    Attributes
    ----------
    waypoints : ndarray, shape (n, dof)
    knot_times : ndarray, shape (n,)
        Time at which each waypoint is reached, s.
    """

    def __init__(self, waypoints: FloatArray, laws: list, knot_times: FloatArray) -> None:  # noqa: ANN001
        self.waypoints = waypoints
        self._laws = laws
        self.knot_times = knot_times

    @property
    def duration(self) -> float:
        return float(self.knot_times[-1])

    @property
    def dof(self) -> int:
        return int(self.waypoints.shape[1])

    def sample(self, t: ArrayLike) -> JointSamples:
        """States at times ``t`` (s); shape (N, dof) each; clamped outside [0, duration]."""
        tt, _ = as_times("t", t)
        tc = np.clip(tt, 0.0, self.duration)
        seg = np.clip(np.searchsorted(self.knot_times, tc, side="right") - 1, 0, len(self._laws) - 1)
        N, dof = tt.shape[0], self.dof
        q = np.empty((N, dof))
        qd, qdd, qddd = np.zeros((N, dof)), np.zeros((N, dof)), np.zeros((N, dof))
        for k, law in enumerate(self._laws):            # one vectorised evaluation per edge
            sel = np.flatnonzero(seg == k)
            if not sel.size:
                continue
            dq = self.waypoints[k + 1] - self.waypoints[k]
            if law is None:
                q[sel] = self.waypoints[k]
                continue
            s = law.sample(tc[sel] - self.knot_times[k])
            q[sel] = self.waypoints[k] + s.q * dq
            qd[sel] = s.qd * dq
            qdd[sel] = s.qdd * dq
            qddd[sel] = s.qddd * dq
        return JointSamples(t=tt, q=q, qd=qd, qdd=qdd, qddd=qddd)


def time_path(path: ArrayLike, *, limits: JointLimits | None = None, robot=None) -> PlannedTrajectory:  # noqa: ANN001
    """Time a polyline with one jerk-limited rest-to-rest motion per edge (module docstring).

    Parameters
    ----------
    path : array_like, shape (n, dof)
        Waypoints, rad (or m).
    limits : JointLimits, optional
        Needs ``velocity`` and ``acceleration``; with ``jerk`` each edge is double-S,
        otherwise trapezoidal. Default: ``robot.limits``.
    robot : Robot, optional

    Returns
    -------
    PlannedTrajectory

    Raises
    ------
    InvalidInput
        No limits, missing velocity/acceleration, or a size mismatch.

    Examples
    --------
    >>> from motionstack import JointLimits
    >>> lim = JointLimits(velocity=[1.0, 1.0], acceleration=[2.0, 2.0])
    >>> traj = time_path([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]], limits=lim)
    >>> round(traj.duration, 6)      # two trapezoids of 1 rad at 1 rad/s, 2 rad/s²
    3.0
    """
    P = as_float_array("path", path, ndim=2)
    if P.shape[0] < 1:
        raise InvalidInput("`path` needs at least one waypoint")
    dof = P.shape[1]
    if limits is None:
        if robot is None:
            raise InvalidInput("`to_trajectory` needs `limits` (velocity, acceleration) or a `robot` that has them")
        limits = robot.limits
    if not isinstance(limits, JointLimits):
        raise InvalidInput(f"`limits` must be a JointLimits, got {type(limits).__name__}")
    if limits.velocity is None or limits.acceleration is None:
        raise InvalidInput("`limits` needs `velocity` and `acceleration` to time a planned path — hint: JointLimits(velocity=…, acceleration=…)")
    lim = limits.broadcast(dof)
    v, a = np.asarray(lim.velocity), np.asarray(lim.acceleration)
    j = None if lim.jerk is None else np.asarray(lim.jerk)
    laws: list = []
    knots = [0.0]
    for k in range(P.shape[0] - 1):
        dq = np.abs(P[k + 1] - P[k])
        moving = dq > _STILL
        if not moving.any():
            laws.append(None)
            knots.append(knots[-1])
            continue
        vs = float(np.min(v[moving] / dq[moving]))
        as_ = float(np.min(a[moving] / dq[moving]))
        js = None if j is None else [float(np.min(j[moving] / dq[moving]))]
        law = point_to_point([0.0], [1.0], limits=JointLimits(velocity=[vs], acceleration=[as_], jerk=js),
                             law="double_s" if js is not None else "trapezoidal")
        laws.append(law)
        knots.append(knots[-1] + law.duration)
    if not laws:
        laws.append(None)
        P = np.vstack([P, P])
        knots.append(0.0)
    return PlannedTrajectory(P, laws, np.asarray(knots))
