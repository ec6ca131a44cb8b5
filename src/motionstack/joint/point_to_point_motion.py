"""Multi-joint point-to-point motion: every joint starts and stops together.

:func:`point_to_point` is the joint-space entry point. It validates the problem
(:func:`motionstack.timing.axis_motion.motion_spec`), times it — normalised laws and
trapezoidal/double-S profiles by the multi-axis synchronisation of
:mod:`motionstack.timing.multi_axis` (which the Cartesian package shares), cubic and
quintic with boundary states by :mod:`.boundary_polynomial` — verifies it against the
limits with exact peaks, and returns a :class:`PointToPoint`. Batches of problems:
:func:`~motionstack.joint.point_to_point_durations`.
"""

from __future__ import annotations

from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..limits import JointLimits
from ..timing import (
    LAW_NAMES,
    LawChoice,
    PointToPointSync,
    SynchronizedMotion,
    motion_spec,
    synchronize,
    verify_motion,
)
from .boundary_polynomial import boundary_polynomial
from .state_to_state import state_to_state_motion
from .waypoints import WaypointMotion, waypoint_motion

__all__ = ["LAW_NAMES", "LawChoice", "PointToPoint", "point_to_point"]


class PointToPoint(SynchronizedMotion):
    """A synchronised point-to-point joint trajectory and how it was timed.

    Behaves as a :class:`~motionstack.Trajectory` (``duration`` s, ``dof``, ``sample``)
    and adds what a user asks next: which ``law`` was used, which limit set the duration
    (``binding``, a :class:`~motionstack.limits.Binding`: quantity, joint from 1, fraction
    1.0; ``None`` for a given duration or no motion), the ``sync`` (``"phase"`` when all
    joints share one normalised profile, ``"time"`` when they only start and stop
    together), each joint's own ``min_durations`` (s), the exact ``peak`` velocity,
    acceleration and jerk per joint, :meth:`extrema` (signed, with times) and ``report``
    (a :class:`~motionstack.limits.ConstraintReport` of the limits on the exact extrema,
    computed on first use).

    Examples
    --------
    >>> from motionstack import JointLimits
    >>> lim = JointLimits(velocity=[2.0] * 2, acceleration=[5.0] * 2, jerk=[50.0] * 2)
    >>> m = point_to_point([0.0, 0.0], [1.0, -0.5], limits=lim)
    >>> m.min_durations.round(4).tolist(), round(float(m.extrema(1).low[1]), 4)
    ([1.0, 0.7403], -1.0)
    >>> m.report.peak_fractions()["velocity"].round(4).tolist()
    [1.0, 0.5]
    """

    __slots__ = ()

    @classmethod
    def of(cls, motion: SynchronizedMotion) -> PointToPoint:
        """The same motion as a :class:`PointToPoint`."""
        return cls(motion.trajectory, law=motion.law, binding=motion.binding, sync=motion.sync,
                   min_durations=motion.min_durations, limits=motion.limits)


def point_to_point(
    q0: ArrayLike,
    q1: ArrayLike,
    *,
    limits: JointLimits | None = None,
    duration: float | None = None,
    law: LawChoice = "double_s",
    v0: ArrayLike | None = None,
    v1: ArrayLike | None = None,
    a0: ArrayLike | None = None,
    a1: ArrayLike | None = None,
    sync: PointToPointSync = "phase",
    accel_time: float | None = None,
    waypoints: ArrayLike | None = None,
    pass_velocities: ArrayLike | None = None,
    pass_accelerations: ArrayLike | None = None,
) -> PointToPoint | WaypointMotion:
    """Move all joints from ``q0`` to ``q1``, starting and stopping together.

    Parameters
    ----------
    q0, q1 : array_like, shape (dof,)
        Start and goal configuration, rad (or m), dof ≥ 1.
    limits : JointLimits, optional
        Velocity and acceleration limits (and jerk for ``double_s``). Position limits are
        checked; for ``double_s`` from or to a moving state they are planned: a joint whose
        time-optimal profile would leave its range gets the fastest one that stays inside
        (:mod:`motionstack.timing.position_limited`). With limits the motion is as fast as
        they allow. Asymmetric velocity or acceleration bounds (``velocity_min``/
        ``velocity_max``, ...) are planned exactly by ``double_s`` (time-synchronised, from
        any state, even rest to rest); the other laws plan with the largest symmetric bounds
        inside them (``limits.velocity`` = ``min(velocity_max, −velocity_min)``:
        conservative) and check the signed ones.
    duration : float, optional
        Duration, s. With ``limits`` too, it must be at least the minimum they allow.
    law : str
        ``cubic``, ``quintic``, ``septic``, ``harmonic``, ``cycloidal``, ``trapezoidal`` or
        ``double_s`` (:data:`LAW_NAMES`).
    v0, v1 : array_like, shape (dof,), optional
        Boundary velocities, rad/s (``cubic`` and ``quintic`` over a duration or with limits;
        ``trapezoidal`` and ``double_s`` with limits). Default 0.
    a0, a1 : array_like, shape (dof,), optional
        Boundary accelerations, rad/s² (``quintic`` only). Default 0.
    sync : {"phase", "time"}
        For ``trapezoidal``/``double_s``: ``"phase"`` (default) shares one normalised
        profile among the joints when that costs no time, else falls back to time
        synchronisation; ``"time"`` always times each joint's own profile to the duration.
    accel_time : float, optional
        ``trapezoidal`` over a given duration without limits: acceleration time ``Ta``
        (s, ≤ T/2; default T/3).
    waypoints : array_like, shape (W, dof), optional
        Intermediate configurations to pass in order, rad (``double_s`` with limits): a
        near time-optimal jerk-limited motion through them
        (:func:`~motionstack.joint.waypoints.through_waypoints`), returned as a
        :class:`~motionstack.joint.waypoints.WaypointMotion` with ``waypoint_times``.
    pass_velocities, pass_accelerations : array_like, shape (W, dof), optional
        With ``waypoints``: the state at each waypoint, rad/s and rad/s²; ``None``
        (default) or NaN entries = free (optimised for the shortest total time).

    Returns
    -------
    PointToPoint or WaypointMotion
        A trajectory; ``sample(t)`` gives arrays of shape (N, dof).

    Raises
    ------
    InvalidInput
        No joint, mismatched lengths, NaN/inf, booleans or strings as numbers,
        non-positive limits or duration, an unknown law or sync mode, an option the law
        does not support, or values whose motion overflows floating point (the message
        names the input).
    LimitViolation
        ``duration`` shorter than the limits allow, a start/goal outside the position
        limits, a start state even the hardest brake cannot keep in its range (or a target
        state only reached from beyond it), or a boundary velocity above the velocity
        limit (joints numbered from 1).

    Warns
    -----
    LimitWarning
        A jerk limit with a law whose acceleration steps (cubic, harmonic, trapezoidal):
        the jerk limit holds between the steps only.

    Examples
    --------
    >>> from motionstack import JointLimits
    >>> lim = JointLimits(velocity=[2.0] * 2, acceleration=[5.0] * 2, jerk=[50.0] * 2)
    >>> traj = point_to_point([0.0, 0.0], [1.0, -0.5], limits=lim, law="double_s")
    >>> round(traj.duration, 4), traj.binding, traj.sync
    (1.0, Binding(quantity='velocity', joint=1, fraction=1.0), 'phase')
    """
    spec = motion_spec(q0, q1, limits=limits, duration=duration, law=law, v0=v0, v1=v1, a0=a0, a1=a1,
                       sync=sync, accel_time=accel_time)
    if waypoints is not None:
        return waypoint_motion(spec, waypoints, pass_velocities, pass_accelerations)
    if pass_velocities is not None or pass_accelerations is not None:
        raise InvalidInput("`pass_velocities`/`pass_accelerations` need `waypoints`")
    if spec.law in ("cubic", "quintic") and (spec.has_boundary_velocity or spec.has_boundary_acceleration):
        if spec.accel_time is not None:
            raise InvalidInput("`accel_time` applies to law 'trapezoidal' over a duration without limits")
        motion = boundary_polynomial(spec)
        if spec.limits is not None:
            verify_motion(motion.trajectory, spec.limits, what=f"{spec.law} point-to-point motion")
    elif spec.law == "double_s" and spec.limits is not None and (
            spec.has_boundary_velocity or spec.has_boundary_acceleration or spec.limits.is_asymmetric):
        motion = state_to_state_motion(spec)  # the signed bounds: asymmetric limits plan here, even rest to rest
    elif spec.has_boundary_velocity and spec.law not in ("trapezoidal", "double_s"):
        raise InvalidInput(
            f"boundary velocities `v0`/`v1` need law 'cubic', 'quintic', 'trapezoidal' or "
            f"'double_s', got {spec.law!r}"
        )
    else:
        motion = synchronize(spec)
    return PointToPoint.of(motion)
