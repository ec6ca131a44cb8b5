"""Pose trajectories planned from a path and an orientation, timed together.

The path length ``L`` and the orientation "length" ``Θ`` (rate bound of the orientation
interpolator, rad) are two axes of one synchronised point-to-point motion
(:func:`motionstack.timing.multi_axis.synchronize`): both start and finish together and the slower
sets the time; rest to rest they share one normalised profile, so the orientation turns
in proportion to the distance travelled. Where the path's curvature (over-fly corners,
arcs) or a non-geodesic orientation method pushes the sampled Cartesian acceleration or
speed over its limit, the whole timing is stretched uniformly (kinematic scaling: speeds
÷k, accelerations ÷k², jerks ÷k³) and ``time_scale`` reports ``k``.

``ṗ = p′(s)·ṡ``, ``p̈ = p″(s)·ṡ² + p′(s)·s̈``, ``p⃛ = p‴(s)·ṡ³ + 3·p″(s)·ṡ·s̈ + p′(s)·s⃛``
([Niku, §5.6]).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput, LimitViolation
from ..limits import CartesianLimits, JointLimits, evaluate, tcp_constraints
from ..timing import motion_spec, synchronize
from ..trajectory import JointSamples, Trajectory
from ..validation import as_positive_scalar, as_scalar, as_times
from .orientation import OrientationInterpolator
from .paths import Path
from .pose_trajectory import POSE_DOF, PoseSamples

__all__ = ["TimedPosePath", "plan_pose_trajectory"]

_CHECK_SAMPLES = 2001
_RTOL = 1e-9


class TimedPosePath:
    """A timed pose trajectory: ``path`` (positions) and ``orientation`` on one clock.

    Build with :func:`plan_pose_trajectory`; implements
    :class:`~motionstack.cartesian.PoseTrajectory`.

    Parameters
    ----------
    path : Path
        Positions by arc length, m.
    orientation : OrientationInterpolator
        Rotations along ``u ∈ [0, 1]``.
    timing : Trajectory
        The two-axis trajectory of ``(s, Θ·u)`` (m, rad).
    time_scale : float
        Uniform stretch ``k > 0`` of ``timing`` (≥ 1 when applied to meet limits).
    """

    def __init__(self, path: Path, orientation: OrientationInterpolator, timing: Trajectory, *,
                 time_scale: float = 1.0) -> None:
        self.path = path
        self.orientation = orientation
        self.timing = timing
        self.time_scale = as_positive_scalar("time_scale", time_scale)
        self._theta = float(orientation.rate_bound)

    def rescaled(self, time_scale: float) -> TimedPosePath:
        """The same motion with another uniform time scale (``time_scale`` > 0)."""
        return TimedPosePath(self.path, self.orientation, self.timing, time_scale=time_scale)

    #: A pose has 6 coordinates (3 of position, 3 of rotation): the `dof` of the trajectory protocol.
    dof = POSE_DOF

    @property
    def duration(self) -> float:
        """Total time, s."""
        return self.timing.duration * self.time_scale

    @property
    def path_length(self) -> float:
        """Length of the path, m."""
        return float(self.path.length)

    def sample(self, t: ArrayLike) -> PoseSamples:
        """Poses and their derivatives at times ``t`` (s, scalar or 1-D)."""
        times, _ = as_times("t", t)
        k = self.time_scale
        st: JointSamples = self.timing.sample(np.clip(times, 0.0, self.duration) / k)
        s, sd, sdd, sddd = st.q[:, 0], st.qd[:, 0] / k, st.qdd[:, 0] / k**2, st.qddd[:, 0] / k**3
        p, dp, ddp = self.path.derivatives(s)
        dddp = self.path.third_derivative(s)
        vel = dp * sd[:, None]
        acc = ddp * (sd * sd)[:, None] + dp * sdd[:, None]
        jerk = dddp * (sd**3)[:, None] + 3.0 * ddp * (sd * sdd)[:, None] + dp * sddd[:, None]
        if self._theta > 0:
            u, ud, udd = st.q[:, 1] / self._theta, st.qd[:, 1] / (k * self._theta), st.qdd[:, 1] / (k * k * self._theta)
        else:
            u, ud, udd = np.clip(s / max(self.path.length, 1e-300), 0, 1), np.zeros_like(s), np.zeros_like(s)
        R, w, a = self.orientation.evaluate(u, ud, udd)
        return PoseSamples(times, p, R, vel, acc, jerk, w, a, s, sd)

    def __repr__(self) -> str:
        return (
            f"TimedPosePath(length={self.path_length:.6g} m, rotation={self._theta:.6g} rad, "
            f"duration={self.duration:.6g} s, time_scale={self.time_scale:.6g})"
        )


def plan_pose_trajectory(
    path: Path,
    orientation: OrientationInterpolator,
    limits: CartesianLimits,
    *,
    law: str | None = None,
    v0: float = 0.0,
    v1: float = 0.0,
    strict: bool = False,
) -> TimedPosePath:
    """Time ``path`` and ``orientation`` together under Cartesian limits.

    Parameters
    ----------
    path : Path
        Positions by arc length (m).
    orientation : OrientationInterpolator
        Rotations along ``u ∈ [0, 1]``.
    limits : CartesianLimits
        Linear (and optionally angular) speed, acceleration and jerk bounds.
    law : str, optional
        Any law of :func:`motionstack.timing.multi_axis.synchronize`; default ``double_s`` when
        ``limits.linear_jerk`` is given, else ``trapezoidal``.
    v0, v1 : float
        Speed along the path at the start and the end, m/s (0 = rest).
    strict : bool
        Raise :class:`LimitViolation` instead of stretching time when the sampled motion
        exceeds a limit (curvature, Euler orientation).

    Returns
    -------
    TimedPosePath
        A :class:`~motionstack.cartesian.PoseTrajectory`.

    Raises
    ------
    InvalidInput
        Wrong limits type, a sharp corner, a motion that neither moves nor turns, end
        speeds on a zero-length path, or ``double_s`` without a linear jerk.
    LimitViolation
        The limits need a stretch that ``strict`` or non-zero end speeds forbid.

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.cartesian import Line, ConstantOrientation
    >>> from motionstack.limits import CartesianLimits
    >>> tr = plan_pose_trajectory(Line([0, 0, 0], [0.2, 0, 0]), ConstantOrientation(np.eye(3)),
    ...                           CartesianLimits(linear_velocity=0.1, linear_acceleration=1.0))
    >>> round(tr.duration, 6)  # 0.2 m at 0.1 m/s plus one 0.1 s ramp
    2.1
    """
    if not isinstance(limits, CartesianLimits):
        raise InvalidInput(f"`limits` must be a CartesianLimits, got {type(limits).__name__}")
    if limits.linear_acceleration is None:
        raise InvalidInput("timing a tool motion needs `linear_acceleration` in the CartesianLimits")
    if (limits.angular_velocity is None) != (limits.angular_acceleration is None):
        raise InvalidInput("give both `angular_velocity` and `angular_acceleration`, or neither")
    v0 = as_scalar("v0", v0)
    v1 = as_scalar("v1", v1)
    if law is None:
        law = "double_s" if limits.linear_jerk is not None else "trapezoidal"
    length = float(path.length)
    theta = float(orientation.rate_bound)
    corners = getattr(path, "corners", ())
    if corners:
        s_c, angle = corners[0]
        raise InvalidInput(
            f"the path has a sharp corner ({np.degrees(angle):.3g}°) at s = {s_c:.6g} m that cannot be "
            "passed at speed — over-fly it (`polyline(..., blend=d)` with d > 0) or split the motion there"
        )
    if length <= 0 and theta <= 0:
        raise InvalidInput("the motion neither moves nor turns: start and end poses coincide")
    if (v0 or v1) and length <= 0:
        raise InvalidInput("path speeds `v0`/`v1` need a path of non-zero length")
    ang = limits.angular_velocity is not None
    jerk_needed = law == "double_s"
    lin_j = limits.linear_jerk
    if jerk_needed and lin_j is None:
        raise InvalidInput("law 'double_s' needs `linear_jerk` in the CartesianLimits (or use 'trapezoidal')")
    if length > 0 and (theta <= 0 or not ang):
        # translation only, or no angular limits: the orientation simply follows the path's
        # normalised timing; the path is the one axis
        lim = JointLimits(velocity=[limits.linear_velocity], acceleration=[limits.linear_acceleration],
                          jerk=None if lin_j is None else [lin_j])
        one = synchronize(motion_spec(np.zeros(1), np.array([length]), limits=lim, law=law, v0=[v0], v1=[v1]))
        timing = _OrientationFollowsPath(one, theta, length)
    elif length <= 0:
        # pure reorientation: time the rotation alone; the path (a point) stays put
        ang_j = limits.effective_angular_jerk
        if not ang:
            raise InvalidInput("a pure reorientation needs `angular_velocity` and `angular_acceleration` limits")
        lim = JointLimits(velocity=[limits.angular_velocity], acceleration=[limits.angular_acceleration],
                          jerk=None if (lin_j is None or ang_j is None) else [ang_j])
        one = synchronize(motion_spec(np.zeros(1), np.array([theta]), limits=lim, law=law))
        timing = _PathFollowsOrientation(one)
    else:
        ang_j = limits.effective_angular_jerk
        if jerk_needed and ang_j is None:
            raise InvalidInput("law 'double_s' needs an angular jerk limit (or `linear_jerk` to derive it)")
        lim = JointLimits(velocity=[limits.linear_velocity, limits.angular_velocity],
                          acceleration=[limits.linear_acceleration, limits.angular_acceleration],
                          jerk=None if lin_j is None else [lin_j, ang_j])
        timing = synchronize(motion_spec(np.zeros(2), np.array([length, theta]), limits=lim, law=law,
                                         v0=[v0, 0.0], v1=[v1, 0.0]))
    traj = TimedPosePath(path, orientation, timing)
    k = _required_stretch(traj, limits)
    if k > 1.0:
        if strict:
            raise LimitViolation(
                f"the timed motion exceeds the Cartesian limits by a factor {k:.6g} in time "
                "(path curvature or orientation method) — slow down or pass strict=False"
            )
        if v0 or v1:
            raise LimitViolation(
                f"the motion exceeds the Cartesian limits (needs {k:.6g}× more time) but cannot be "
                "stretched with non-zero end speeds — lower `v0`/`v1` or the speeds on curved parts"
            )
        traj = traj.rescaled(k * (1 + 1e-12))
    return traj


class _OrientationFollowsPath:
    """Two-axis timing ``(s, Θ·u)`` where axis 1 mirrors the one-axis path timing in proportion."""

    def __init__(self, inner: Trajectory, theta: float, length: float) -> None:
        self.inner = inner
        self.ratio = theta / length
        self.duration = inner.duration
        self.dof = 2

    @property
    def trajectory(self) -> Trajectory:
        """The underlying one-axis timing (its ``trajectory`` when it is a point-to-point result)."""
        return getattr(self.inner, "trajectory", self.inner)

    def sample(self, t: ArrayLike) -> JointSamples:
        """``(s, Θ·u)`` states at ``t``, shape (N, 2)."""
        s = self.inner.sample(t)
        f = np.array([1.0, self.ratio])
        return JointSamples(s.t, s.q[:, :1] * f, s.qd[:, :1] * f, s.qdd[:, :1] * f, s.qddd[:, :1] * f)


class _PathFollowsOrientation:
    """Two-axis timing ``(s, Θ·u)`` of a pure reorientation: ``s`` stays 0."""

    def __init__(self, inner: Trajectory) -> None:
        self.inner = inner
        self.duration = inner.duration
        self.dof = 2

    @property
    def trajectory(self) -> Trajectory:
        """The underlying one-axis timing."""
        return getattr(self.inner, "trajectory", self.inner)

    def sample(self, t: ArrayLike) -> JointSamples:
        """``(0, Θ·u)`` states at ``t``, shape (N, 2)."""
        s = self.inner.sample(t)
        z = np.zeros_like(s.q)
        return JointSamples(s.t, np.hstack([z, s.q]), np.hstack([z, s.qd]), np.hstack([z, s.qdd]), np.hstack([z, s.qddd]))


def _required_stretch(traj: TimedPosePath, limits: CartesianLimits) -> float:
    """Smallest uniform time stretch k ≥ 1 bringing sampled speeds/accelerations within limits."""
    if traj.duration == 0:
        return 1.0
    t = np.linspace(0.0, traj.duration, _CHECK_SAMPLES)
    breaks = getattr(getattr(traj.timing, "trajectory", None), "breaks", None)
    if breaks is not None:
        t = np.union1d(t, np.ravel(breaks) * traj.time_scale)
    k = evaluate(tcp_constraints(limits), traj.sample(t)).time_scale
    return k if k > 1.0 + _RTOL else 1.0
