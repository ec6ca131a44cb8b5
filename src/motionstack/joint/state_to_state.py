"""Point-to-point double-S motion from any start state to any target state.

The entry is :func:`~motionstack.joint.point_to_point` with ``v0``/``a0``/``v1``/``a1``
and law ``double_s``; this module turns its validated :class:`MotionSpec` into the
synchronised time-optimal motion of :func:`motionstack.timing.state_motion.plan_state_to_state`
and verifies it.
"""

from __future__ import annotations

import numpy as np

from ..errors import LimitViolation
from ..timing import (
    MotionSpec,
    SynchronizedMotion,
    check_given_duration,
    keep_in_range,
    plan_state_to_state,
    signed_profile_limits,
    verify_motion,
)

__all__ = ["state_to_state_motion"]


def state_to_state_motion(spec: MotionSpec) -> SynchronizedMotion:
    """The double-S motion of ``spec`` (limits given) with boundary velocities/accelerations
    or asymmetric limits (the signed bounds ``velocity_min ≤ q̇ ≤ velocity_max``,
    ``acceleration_min ≤ q̈ ≤ acceleration_max``; Ruckig's ``min_velocity``/``min_acceleration``).

    Raises
    ------
    LimitViolation
        ``spec.duration`` shorter than the limits allow or not one every joint can last
        exactly, a target state no profile reaches, or a joint that cannot last the
        common duration (joints numbered from 1).
    """
    limits = spec.limits
    v_max, v_min, a_max, a_min, j = signed_profile_limits(limits, law="double_s")
    plan = plan_state_to_state(spec.h, spec.v0, spec.a0, spec.v1, spec.a1, v_max, v_min, a_max, a_min, j,
                               duration=spec.duration, limits=limits)
    plan = keep_in_range(plan, spec.q0, spec.h, spec.v0, spec.a0, spec.v1, spec.a1, v_max, v_min, a_max, a_min, j,
                         limits=limits,
                         duration=spec.duration)  # position limits planned, not just checked
    if spec.duration is not None:
        check_given_duration(spec.duration, float(np.max(plan.min_durations)))
        if plan.duration > spec.duration * (1 + 1e-12):
            raise LimitViolation(
                f"`duration` = {spec.duration!r} s cannot be lasted exactly by every joint from its start "
                f"state (the next one all can is {plan.duration:.9g} s) — limits {limits!r}"
            )
    traj = plan.trajectory(spec.q0, spec.v0, spec.a0)
    motion = SynchronizedMotion(traj, law="double_s", binding=plan.binding, sync="time",
                                min_durations=plan.min_durations, limits=limits)
    if not np.any(plan.brake_time > 0.0):  # a brake-first start is outside the limits by definition
        verify_motion(traj, limits, what="double_s state-to-state motion")
    return motion
