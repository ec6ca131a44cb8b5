"""Verifying a whole program run at every controller sample, located in the program.

Joint position, velocity, acceleration and (with a dynamic model) torque limits are
evaluated through the constraint layer (:mod:`motionstack.limits`) on the
1 ms samples of the superposed timeline; the first violation in time becomes a
:class:`~motionstack.ProgramError` at the program line of the motion active then (or, while
the robot holds still, of the motion that brought it there).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..errors import LimitViolation, MotionError, ProgramError
from ..limits import Constraint, ConstraintReport, JointLimits, evaluate, joint_constraints
from ..program import SourceRef
from ..robot import Robot
from .targets import program_error
from .timeline import Segment, TimelineSamples

__all__ = ["CHECK_TORQUE_HINT", "RETIME_TORQUE_HINT", "check_samples", "joint_units", "locate", "missing_limits_message", "run_constraints", "verify_run"]


def joint_units(robot: Robot) -> tuple[str, ...]:
    """Each joint's SI position unit: ``'rad'`` (revolute) or ``'m'`` (prismatic)."""
    return tuple("rad" if t == "revolute" else "m" for t in robot.joint_types)


def missing_limits_message(robot: Robot) -> str:
    """The one-line message for a robot without the limits motions are timed with."""
    lim = robot.limits
    missing = [f for f in ("velocity", "acceleration") if getattr(lim, f) is None]
    fields = " and ".join(f"`{f}`" for f in missing)
    return (f"{robot.name} has no joint {fields} limits (JointLimits.{missing[0]} is None) to time motions with — "
            f"give them with `robot.with_limits(...)` or the CLI's `--limits FILE` "
            f"(YAML {{{', '.join(f'{f}: [...]' for f in missing)}}}, one value per joint, SI)")


def locate(message: str, t: float, active: int, segments: list[Segment], fallback: SourceRef | None, *,
           category: Callable[[str], MotionError] = ProgramError) -> MotionError:
    """A ``category`` error for something found at time ``t`` (s), at a program line.

    Parameters
    ----------
    message : str
        What went wrong (one line).
    t : float
        When, s on the program clock.
    active : int
        Index of the segment active at ``t`` (``-1`` while holding still).
    segments : list of Segment
    fallback : SourceRef or None
        Where to point when no motion precedes ``t`` (the first motion of the program).
    category : callable
        Makes the error from the message: a :class:`~motionstack.MotionError` class
        (:class:`~motionstack.LimitViolation` for a limit), :class:`ProgramError` by default.

    Returns
    -------
    MotionError
        Of ``category`` and also a :class:`ProgramError` with the line and column of the
        motion active at ``t``; while the robot holds still, of the last motion that ended
        before ``t`` (else ``fallback``). A motion from no program (a path run by
        :func:`~motionstack.execute.execute_path`) gives no location.
    """
    if active >= 0:
        return program_error(message, segments[active].source, category=category)
    before = [s for s in segments if s.t1 <= t + 1e-9]
    where = f" (at t = {t:.4g} s, while holding still"
    if before:
        return program_error(message + where + " after this motion)", before[-1].source, category=category)
    if fallback is not None:
        return program_error(message + where + " before this motion)", fallback, category=category)
    return category(message + where + ")")


def verify_run(robot: Robot, timeline: TimelineSamples, segments: list[Segment], limits: JointLimits, *,
               fallback: SourceRef | None = None) -> ConstraintReport:
    """Check every controller sample against the joint limits (and torques with dynamics).

    Parameters
    ----------
    robot : Robot
        Gives the torque constraint when it has a dynamic model, and joint units.
    timeline : TimelineSamples
        The 1 ms samples and the active segment per sample.
    segments : list of Segment
    limits : JointLimits
        The robot's limits (before any override).
    fallback : SourceRef, optional
        The program location used when a violation precedes every motion.

    Returns
    -------
    ConstraintReport
        Ratios to every limit (for peak fractions).

    Raises
    ------
    ProgramError
        At the program line of the first violation in time (joint numbered from 1).
    """
    return check_samples(run_constraints(robot, limits), timeline, segments, fallback=fallback)


def run_constraints(robot: Robot, limits: JointLimits, *, torque: bool = True) -> tuple[Constraint, ...]:
    """Joint position, velocity, acceleration and (with a dynamic model, unless ``torque``
    is False) torque constraints."""
    quantities = ("position", "velocity", "acceleration", "torque") if torque else ("position", "velocity", "acceleration")
    return joint_constraints(limits, quantities=quantities, robot=robot if robot.has_dynamics else None,
                             units=joint_units(robot))


#: The hint of a torque violation under ``dynamics='check'``.
CHECK_TORQUE_HINT = (" — lower the speed/acceleration override of that motion, or let the run slow it down "
                     "(dynamics='retime', `motionstack run --dynamics retime`)")
#: The hint of a torque violation that retiming did not prevent (an over-fly's superposition).
RETIME_TORQUE_HINT = " — lower the speed/acceleration override of that motion, or end the over-fly (MOVE instead of MOVEFLY)"


def check_samples(constraints: tuple[Constraint, ...], timeline: TimelineSamples, segments: list[Segment], *,
                  fallback: SourceRef | None = None, torque_hint: str = CHECK_TORQUE_HINT,
                  unchecked: tuple[str, ...] = ()) -> ConstraintReport:
    """:func:`verify_run` with the constraints built once (a streamed run checks chunk by chunk).

    The constraints of the ``unchecked`` quantities (e.g. ``("torque",)`` under
    ``dynamics='off'``) are evaluated for the report but raise nothing.
    """
    samples, active = timeline.samples, timeline.active
    report = evaluate(constraints, samples)
    found = [v for e in report.evaluations if e.constraint.quantity not in unchecked
             for v in (e.violation(),) if v is not None]
    v = min(found, key=lambda x: x.time) if found else None
    if v is not None:
        k = min(int(np.searchsorted(samples.t, v.time)), len(active) - 1)
        hint = torque_hint if v.quantity == "torque" else ""
        raise locate(v.describe() + hint, float(v.time), int(active[k]), segments, fallback, category=LimitViolation)
    return report
