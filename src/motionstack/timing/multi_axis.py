"""Multi-axis synchronisation: several axes start and stop together.

The axes are joints for :func:`motionstack.joint.point_to_point` and, for Cartesian
motions, the path length and the rotation angle, which the Cartesian package
synchronises the same way through :func:`synchronize`: it times the normalised laws
(cubic, quintic, septic, harmonic, cycloidal; rest to rest) and the trapezoidal and
double-S profiles (also with boundary velocities, :mod:`.profile_synchronization`), over
a given duration or as fast as the limits allow. The slowest axis sets the duration and
the others are slowed to it (time synchronisation, [Niku, §5.4]); profiles are also *phase*
synchronised when that costs no time (one normalised profile: a straight line in joint
space).

Polynomials with boundary velocities and accelerations (cubic, quintic) are joint-space
point-to-point motions: :mod:`motionstack.joint.boundary_polynomial`.
"""

from __future__ import annotations

import numpy as np

from ..errors import InvalidInput
from ..validation import check_finite_result
from .axis_motion import (
    PROFILE_LAWS,
    MotionSpec,
    SynchronizedMotion,
    check_given_duration,
    motion_spec,
    verify_motion,
)
from .laws import get_law
from .profile_synchronization import synchronize_profiles
from .scaling import minimum_duration
from .synchronized import LawParameter, SynchronizedTrajectory

__all__ = ["MotionSpec", "SynchronizedMotion", "motion_spec", "synchronize"]


def synchronize(spec: MotionSpec) -> SynchronizedMotion:
    """Time a normalised law or a trapezoidal/double-S profile on every axis, together.

    Parameters
    ----------
    spec : MotionSpec
        The problem (:func:`motion_spec`). Boundary velocities need a profile law
        (``trapezoidal`` or ``double_s``); boundary accelerations are not supported here.

    Returns
    -------
    SynchronizedMotion
        Verified against ``spec.limits`` (exact peaks).

    Raises
    ------
    InvalidInput
        Boundary velocities or accelerations with a normalised law, or an option the law
        does not support.
    LimitViolation
        ``spec.duration`` shorter than the limits allow.

    Examples
    --------
    >>> from motionstack import JointLimits
    >>> lim = JointLimits(velocity=[2.0, 2.0], acceleration=[5.0, 5.0], jerk=[50.0, 50.0])
    >>> m = synchronize(motion_spec([0.0, 0.0], [1.0, -0.5], limits=lim))
    >>> round(m.duration, 4), m.binding.describe(), m.min_durations.round(4).tolist()
    (1.0, 'joint 1 velocity (100 % of its limit)', [1.0, 0.7403])
    """
    if not isinstance(spec, MotionSpec):
        raise InvalidInput(f"`spec` must be a MotionSpec (see motion_spec), got {type(spec).__name__}")
    if spec.law in PROFILE_LAWS:
        result = synchronize_profiles(spec)
    else:
        if spec.has_boundary_velocity or spec.has_boundary_acceleration:
            raise InvalidInput(
                f"boundary velocities `v0`/`v1` need law 'trapezoidal' or 'double_s' here, got {spec.law!r} "
                "— hint: motionstack.joint.point_to_point also takes 'cubic' or 'quintic'"
            )
        result = _synchronize_law(spec)
    if spec.limits is not None:
        verify_motion(result.trajectory, spec.limits, what=f"{spec.law} point-to-point motion")
    return result


def _synchronize_law(spec: MotionSpec) -> SynchronizedMotion:
    """A normalised law on every axis over one duration: the slowest axis's or the given one."""
    if spec.accel_time is not None:
        raise InvalidInput("`accel_time` applies to law 'trapezoidal' over a duration without limits")
    big_t, binding = spec.duration, None
    h, limits = spec.h, spec.limits
    min_durations = np.zeros(spec.dof)
    if limits is not None:
        limits.require("velocity", "acceleration")
        res = minimum_duration(spec.law, h, velocity=limits.velocity, acceleration=limits.acceleration,
                               jerk=limits.jerk)
        min_durations = np.max(np.stack(list(res.by_limit.values())), axis=0)
        if big_t is None:
            big_t, binding = res.duration, res.binding
        else:
            check_given_duration(big_t, res.duration)
    if not np.any(h):
        big_t, binding = 0.0, None
    law = get_law(spec.law)
    if big_t > 0.0:
        # |h|·σ⁽ⁿ⁾/Tⁿ must stay finite: a huge displacement over a short time overflows.
        with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
            bt = np.float64(big_t)
            per_unit = np.array([law.peak_velocity / bt, law.peak_acceleration / bt**2, law.peak_jerk / bt**3])
            peaks = np.abs(h[h != 0.0])[None, :] * per_unit[:, None]
        check_finite_result("peak velocity/acceleration/jerk", peaks,
                            cause="`q1 − q0` is too large for `duration` (the motion's derivatives overflow)")
    traj = SynchronizedTrajectory(spec.q0, h, LawParameter(law, big_t))
    return SynchronizedMotion(traj, law=spec.law, binding=binding, sync="phase",
                              min_durations=min_durations, limits=limits)
