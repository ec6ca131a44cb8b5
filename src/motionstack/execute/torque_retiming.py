"""Torque limits in program execution: retiming a motion where its torques saturate.

Program motions are planned kinematically (joint laws within the velocity, acceleration
and jerk limits; Cartesian paths inverted and re-timed within the joint velocity and
acceleration limits). With ``ExecutionSettings.dynamics = 'retime'`` (the default) each
planned motion's torques are then checked *before it is placed on the program clock*; a
motion whose torque would exceed a limit is slowed down only where it saturates — the
time-optimal timing (:func:`motionstack.dynamics.time_optimal`, TOPP-RA) of the motion's
own joint path ``q(s)`` (``s`` = its original time) under the torque limits and the joint
velocity and acceleration limits, with the path speed capped at ``ṡ ≤ 1``. That is the
variable dynamic scaling of :func:`motionstack.dynamics.scale_variable` with the
kinematic limits kept as well: the identity (``ṡ = 1``, the same motion) wherever the
original was feasible, slower only around saturation, the path unchanged. Later motions
start later by the time added, and the I/O the program reads sees the retimed clock.

Thresholds (documented figures, not tuning knobs):

- The check first samples the motion at the generator period (10 ms); only when a torque
  there reaches :data:`COARSE_TRIGGER` of its limit are the 1 ms samples examined (the
  torques of a jerk-limited motion move by far less than 10 % of a limit in 5 ms; the run's
  own 1 ms verification stays the final judge).
- A motion is retimed when a torque at its 1 ms samples exceeds :data:`RETIME_TRIGGER` of
  its limit, and the retimed motion aims at :data:`RETIME_TARGET` of each limit, so that the
  program clock's 1 ms samples — offset from the motion's own — also stay within the limits.

``'check'`` keeps the torque check of the verification (a located
:class:`~motionstack.ProgramError`); ``'off'`` checks no torques. A robot without a dynamic
model or without torque limits has no torques to retime for: ``'retime'`` then behaves as
``'check'`` (which checks nothing there either).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from ..dynamics import time_optimal
from ..errors import InvalidInput, LimitViolation
from ..limits import (
    Constraint,
    ConstraintReport,
    JointDerivativeConstraint,
    JointLimits,
    JointTorqueConstraint,
    evaluate,
)
from ..robot import Robot
from ..trajectory import Trajectory, TrajectoryResult
from ..validation import FloatArray, as_positive_scalar
from .modes import DynamicsMode

if TYPE_CHECKING:
    from .settings import ExecutionSettings
    from .timeline import Segment

__all__ = [
    "COARSE_TRIGGER",
    "RETIME_TARGET",
    "RETIME_TRIGGER",
    "TorqueRetiming",
    "effective_dynamics",
    "retime_for_torque",
    "retime_segment",
    "torque_constraint",
]


#: Fraction of a torque limit at the generator-period samples above which the 1 ms samples are checked.
COARSE_TRIGGER = 0.9
#: Fraction of a torque limit at the 1 ms samples above which a motion is retimed.
RETIME_TRIGGER = 0.999
#: Fraction of each torque limit a retimed motion aims at.
RETIME_TARGET = 0.995


def effective_dynamics(robot: Robot, mode: DynamicsMode) -> DynamicsMode:
    """The mode that applies to ``robot``: ``'retime'`` needs a dynamic model and torque limits."""
    if mode == "retime" and not (robot.has_dynamics and robot.limits.torque is not None):
        return "check"
    return mode


def torque_constraint(robot: Robot, *, fraction: float = 1.0) -> JointTorqueConstraint | None:
    """``|τ| ≤ fraction · U`` for ``robot`` (``None`` without dynamics or torque limits)."""
    if not robot.has_dynamics or robot.limits.torque is None:
        return None
    return JointTorqueConstraint(robot, fraction * np.asarray(robot.limits.torque, dtype=float))


@dataclass(frozen=True, slots=True, eq=False, repr=False)
class TorqueRetiming(TrajectoryResult):
    """A motion checked against the torque limits, and slowed down where its torques saturated.

    A trajectory: ``duration``, ``dof`` and ``sample(t)`` are those of ``trajectory``. When
    the torques stay within :data:`RETIME_TRIGGER` of their limits nothing is retimed:
    ``retimed`` is False, ``trajectory`` is the motion itself and ``factor`` is 1.

    Attributes
    ----------
    trajectory : Trajectory
        The retimed motion ``q(s(t))`` (the same path, same ends), or the motion itself.
    original_duration : float
        The motion's duration before retiming, s.
    torque_ratio : float
        The largest ``|τ|/U`` of the original motion (> 1 where it violated a limit).
    joint : int
        The joint of that torque, numbered from 1.
    s_nodes, t_nodes : ndarray
        The time warp at the grid nodes: original time ``s`` → retimed time ``t`` (s)
        (``[0, T]`` → ``[0, T]`` when nothing was retimed).
    report : ConstraintReport
        The torque limits (and the joint velocity and acceleration limits) evaluated on
        ``trajectory``: every controller period on a retimed motion; on a motion that
        needed no retiming, at the samples of its last check (every generator period, or
        every controller period when a torque came near its limit).
    retimed : bool
        Whether the motion was slowed down.
    warnings : tuple of str
    """

    trajectory: Trajectory
    original_duration: float
    torque_ratio: float
    joint: int
    s_nodes: FloatArray
    t_nodes: FloatArray
    report: ConstraintReport
    retimed: bool
    warnings: tuple[str, ...] = ()

    @property
    def factor(self) -> float:
        """``duration / original_duration`` (≥ 1; 1 when nothing was retimed)."""
        return self.duration / self.original_duration if self.original_duration > 0 else 1.0

    @property
    def seconds_added(self) -> float:
        """``duration − original_duration``, s."""
        return self.duration - self.original_duration

    def time_of(self, t_original: ArrayLike) -> FloatArray:
        """Retimed time of the original motion's time ``t_original`` (s)."""
        return np.interp(t_original, self.s_nodes, self.t_nodes)

    def event_detail(self) -> dict[str, float | int]:
        """The JSON-ready detail of the run's ``retime`` event (joint numbered from 1)."""
        return {"factor": round(self.factor, 6), "seconds_added": round(self.seconds_added, 6),
                "original_duration": round(self.original_duration, 6), "duration": round(self.duration, 6),
                "joint": self.joint, "torque_ratio": round(self.torque_ratio, 6)}

    def __repr__(self) -> str:
        what = f"retimed ×{self.factor:.6g} (+{self.seconds_added:.4g} s)" if self.retimed else "not retimed"
        return (f"TorqueRetiming({what}, duration={self.duration:.6g} s, peak torque ratio "
                f"{self.torque_ratio:.4g} on joint {self.joint})")


def _check(robot: Robot, traj: Trajectory, cons: tuple[Constraint, ...], period: float) -> ConstraintReport:
    """The constraints (the torque one first) on ``traj`` every ``period`` s and at its end."""
    T = float(traj.duration)
    return evaluate(cons, traj.sample(np.append(np.arange(0.0, T, period), T)))


def _worst(report: ConstraintReport) -> tuple[float, int]:
    """The largest torque ratio of ``report`` (its first evaluation) and its joint, from 1."""
    ratio = report.evaluations[0].ratio
    n, j = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
    return float(ratio[n, j]), int(j) + 1


def retime_for_torque(robot: Robot, traj: Trajectory, limits: JointLimits, *, period: float = 0.01,
                      micro_period: float = 0.001) -> TorqueRetiming:
    """The motion ``traj`` slowed where its torques exceed ``robot.limits.torque``.

    Parameters
    ----------
    robot : Robot
        With a dynamic model and torque limits.
    traj : Trajectory
        A planned joint motion of ``robot`` (at rest or not at its ends).
    limits : JointLimits
        The joint velocity and acceleration limits the motion was planned with (they keep
        holding on the retimed motion).
    period, micro_period : float
        The generator period (the first, coarse check) and the controller period (the
        1 ms check and the verification of the retimed motion), s.

    Returns
    -------
    TorqueRetiming
        A trajectory with its ``report``; ``retimed`` is False (and ``factor`` 1, the
        trajectory ``traj`` itself) when the torques stay within :data:`RETIME_TRIGGER`
        of the limits.

    Raises
    ------
    InvalidInput
        A robot without a dynamic model or torque limits, or a non-positive period.
    LimitViolation
        No timing of the path respects the torque limits (gravity alone exceeds one
        somewhere): the message names the motion's time, the joint and the torques.

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack import JointLimits
    >>> from motionstack.joint import point_to_point
    >>> from motionstack.robot import load_robot
    >>> arm = load_robot("planar2r")                                   # no gravity
    >>> fast = point_to_point([0.0, 0.0], [1.5, -1.0], limits=arm.limits, law="trapezoidal")
    >>> weak = arm.with_limits(JointLimits(torque=[2.0, 1.0]))   # N·m; the motion needs 3.5 on joint 1
    >>> res = retime_for_torque(weak, fast, arm.limits)
    >>> res.retimed, res.factor > 1.0, res.joint, round(float(res.report.peak_fractions()["torque"][0]), 3)
    (True, True, 1, 0.995)
    >>> retime_for_torque(arm, fast, arm.limits).factor         # within the real limits: unchanged
    1.0
    """
    period = as_positive_scalar("period", period)
    micro_period = as_positive_scalar("micro_period", micro_period)
    torque = torque_constraint(robot)
    if torque is None:
        raise InvalidInput(f"{robot.name} has no {'torque limits' if robot.has_dynamics else 'dynamic model'} to "
                           "retime for: give `robot.with_limits(JointLimits(torque=...))` a robot with dynamics")
    U = torque.limit
    kinematic = tuple(JointDerivativeConstraint(name, value) for name in ("velocity", "acceleration")
                      if (value := getattr(limits, name)) is not None)
    T = float(traj.duration)
    cons = (torque, *kinematic)
    report = _check(robot, traj, cons, period)
    ratio, joint = _worst(report)
    if ratio >= COARSE_TRIGGER and micro_period < period:
        report = _check(robot, traj, cons, micro_period)
        ratio, joint = _worst(report)
    if ratio <= RETIME_TRIGGER:
        nodes = np.array([0.0, T])
        return TorqueRetiming(traj, T, ratio, joint, nodes, nodes.copy(), report, False)
    target: list[Constraint] = [JointTorqueConstraint(robot, RETIME_TARGET * U), *kinematic]
    grid = max(200, int(np.ceil(T / micro_period)))
    try:
        res = time_optimal(traj, target, robot=robot, grid=grid, sd0=(0.0, 1.0), sd1=(0.0, 1.0),
                           verify_period=micro_period, sd_max=1.0)
    except LimitViolation as exc:  # "at s = …": the motion's own time
        text = str(exc).replace(" at s = ", " at t = ").replace("[s = ", "[t = ")
        raise LimitViolation(f"this motion cannot be slowed to respect the torque limits: {text} (t counted from "
                             "the start of the motion, in s)") from None
    # the report against the real limits (the timing aimed a little inside them), every controller period
    done = _check(robot, res.trajectory, cons, micro_period)
    return TorqueRetiming(res.trajectory, T, ratio, joint, np.asarray(res.s, dtype=float),
                          np.asarray(res.trajectory.knot_times, dtype=float), done, True, tuple(res.warnings))


def retime_segment(robot: Robot, seg: Segment, limits: JointLimits, settings: ExecutionSettings) -> bool:
    """Retime the planned motion ``seg`` in place where its torques saturate; whether it was.

    When it is, ``seg.traj`` becomes the retimed motion and ``seg.retimed`` the
    :class:`TorqueRetiming` (factor, seconds added, the joint); a Cartesian segment then
    keeps no pose trajectory (a following over-fly superposes the joint motions instead
    of re-following the poses). Nothing changes (False) unless the run retimes
    (:func:`effective_dynamics`), the motion takes time and its torques exceed the limits.
    """
    if effective_dynamics(robot, settings.dynamics) != "retime" or seg.duration <= 0.0:
        return False
    res = retime_for_torque(robot, seg.traj, limits, period=settings.period, micro_period=settings.micro_period)
    if res.retimed:
        seg.traj, seg.retimed, seg.pose = res.trajectory, res, None
    return res.retimed
