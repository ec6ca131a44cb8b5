"""Following a Cartesian pose trajectory with a robot: the lower half of the controller chain.

[Rocco, pp. 95–97]: the generator samples the pose trajectory at its period (default 10 ms), each
sample is inverted (closed form, keeping the start's configuration branch, nearest by
whole turns to the previous sample; numeric DLS seeded with the previous sample when the
robot has no closed form), the joint points are micro-interpolated to the controller period
(default 1 ms), and the result is verified: singularities (condition index below ε),
branch flips and joint-limit crossings raise with the time; joint speeds above the limits
slow the timing down (kinematic scaling, reported) or raise when ``strict``. Finally the
largest Cartesian deviation between the micro-interpolated motion and the true path is
measured (FK of the controller samples against the path at the same instants).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, get_args

import numpy as np
from numpy.typing import ArrayLike

from ..budget import check_sample_budget, sample_count
from ..cartesian import PoseTrajectory, TimedPosePath, TimeScaledPose, TimeWarpedPose
from ..dynamics import time_optimal
from ..errors import InvalidInput, LimitViolation, Singularity, Unreachable
from ..limits import ConstraintReport, JointDerivativeConstraint, evaluate, joint_constraints
from ..robot import IKStatus, Robot
from ..spatial import Configuration, pose_distance, pose_to_position
from ..timing import Extrema, extrema
from ..trajectory import JointSamples, TrajectoryResult
from ..validation import FloatArray, as_positive_scalar, check_choice
from .micro_interpolation import JointSpline, micro_interpolate

__all__ = ["FollowResult", "follow", "SINGULARITY_EPS"]

SINGULARITY_EPS = 1e-3  # condition index below which a sample counts as singular ([ZhaChen, §3.3.1])
_MAX_RESCALES = 4
_RETIME_GRID = 400  # grid intervals of the time-optimal re-timing along the path
_RETIME_MARGIN = 0.97  # its velocity limits ×0.97, accelerations ×0.97² (a 3 % time margin)

Retime = Literal["optimal", "uniform"]
RETIME_METHODS: tuple[str, ...] = get_args(Retime)


@dataclass(frozen=True, slots=True, eq=False, repr=False)
class FollowResult(TrajectoryResult):
    """Joint motion that follows a pose trajectory: itself a trajectory (that of ``trajectory``).

    ``duration``, ``dof`` and ``sample(t)`` are those of the micro-interpolating spline.

    Attributes
    ----------
    trajectory : JointSpline
        The micro-interpolating spline through the generator points (a Trajectory).
    t_generator, q_generator : (N,), (N, dof)
        Generator-period times (s) and inverted joint points (rad).
    samples : JointSamples
        Controller-period joint samples.
    time_scale : float
        Slow-down applied to the pose timing to respect the joint limits (1 = none).
    max_path_deviation : float
        Largest distance between FK of the controller samples and the path, m.
    max_orientation_deviation : float
        Largest rotation angle between them, rad.
    report : ConstraintReport
        The joint velocity and acceleration limits evaluated on ``trajectory`` at the
        controller samples and at the exact extrema of its pieces, so
        ``report.peak_values()`` and ``report.peak_fractions()`` are the exact peaks per
        joint; ``report.binding`` names the joint (from 1) closest to its limit.
    config : str or None
        The configuration branch followed (``None`` with numeric IK).
    warnings : tuple of str
    """

    trajectory: JointSpline
    t_generator: FloatArray
    q_generator: FloatArray
    samples: JointSamples
    time_scale: float
    max_path_deviation: float
    max_orientation_deviation: float
    report: ConstraintReport
    config: str | None
    warnings: tuple[str, ...] = ()

    def __repr__(self) -> str:
        b = self.report.binding
        return (f"FollowResult(duration={self.duration:.6g} s, {len(self.samples)} samples, "
                f"config={self.config!r}, time_scale={self.time_scale:.6g}, "
                f"max_path_deviation={self.max_path_deviation:.3g} m, "
                f"binding: {'—' if b is None else b.describe()}, {len(self.warnings)} warning(s))")


def _exact_report(robot: Robot, spline: JointSpline, found: dict[int, Extrema]) -> ConstraintReport:
    """The joint velocity and acceleration limits at the spline's exact extrema of q̇ and q̈.

    ``found`` holds the extrema already computed per derivative order (the rest are computed
    here). The extrema bound every sample of the spline, so the peaks, fractions and binding
    are those of the whole motion, at a cost independent of its length.
    """
    cons = joint_constraints(robot.limits, quantities=("velocity", "acceleration"),
                             units=tuple("rad" if j == "revolute" else "m" for j in robot.joint_types))
    at = [np.concatenate([e.t_low, e.t_high]) for order in (1, 2)
          for e in (found[order] if order in found else extrema(spline, order),)]
    t_ext = np.unique(np.clip(np.concatenate(at), 0.0, spline.duration))
    return evaluate(cons, spline.sample(t_ext))


def _pose_text(T: FloatArray) -> str:
    x = pose_to_position(T)
    return f"(x, y, z) = {np.round(x[:3] * 1000, 3).tolist()} mm, (A, B, C) = {np.round(np.degrees(x[3:]), 3).tolist()}°"


def _invert(robot: Robot, poses: FloatArray, t: FloatArray, q0: FloatArray | None,
            config: str | None) -> tuple[FloatArray, str | None]:
    """Joint points for ``poses`` on one configuration branch, continuous in turns."""
    rev = np.array([jt == "revolute" for jt in robot.joint_types])
    solver = robot.closed_form
    if solver is None:
        return _invert_numeric(robot, poses, t, q0), None
    if q0 is None:
        robot.ik(poses[0], config=config).unwrap()  # fails fast, saying how far outside the workspace the start is
    batch = robot.ik_batch(poses, near=q0)
    if q0 is not None:
        cfg = robot.configuration(q0)
        want = cfg if config is None else config
    else:
        asked = None if config is None else Configuration.parse(config)
        first = [b for b, c in enumerate(batch.configs) if batch.valid[0, b] and (asked is None or asked.matches(c))]
        if not first:
            robot.ik(poses[0], config=config).unwrap()  # raises Unreachable saying how far outside the workspace
            raise Unreachable(f"the start pose {_pose_text(poses[0])} has no solution within the joint limits"
                              + ("" if config is None else f" in configuration '{config}'"))
        want = batch.configs[first[0]]
    wanted = Configuration.parse(want)
    cols = [b for b, c in enumerate(batch.configs) if wanted.matches(c)]
    if not cols:
        raise InvalidInput(f"configuration {want!r} matches none of {[str(c) for c in batch.configs]}")
    if q0 is not None:
        # the branch the start configuration lies on, among matching ones: the nearest at t=0
        d0 = [np.linalg.norm(batch.q[0, b] - q0) if batch.reachable[0, b] else np.inf for b in cols]
        b = cols[int(np.argmin(d0))]
    else:
        b = next(c for c in cols if batch.valid[0, c])
    q = batch.q[:, b].copy()
    lost = ~batch.reachable[:, b]
    if np.any(lost):
        i = int(np.argmax(lost))
        others = [str(batch.configs[c]) for c in range(len(batch.configs)) if batch.reachable[i, c]]
        if others:
            raise LimitViolation(
                f"configuration '{batch.configs[b]}' cannot reach the path at t = {t[i]:.4g} s "
                f"({_pose_text(poses[i])}): it would need a branch flip to {others} — re-teach the "
                "points in one configuration or split the motion with a joint move"
            )
        raise Unreachable(f"the path leaves the workspace at t = {t[i]:.4g} s ({_pose_text(poses[i])})")
    # keep revolute joints continuous: whole-turn unwrap along time
    if np.any(rev):
        q[:, rev] = np.unwrap(q[:, rev], axis=0)
    return q, str(batch.configs[b])


def _check_singularity(robot: Robot, q: FloatArray, t: FloatArray, poses: FloatArray, eps: float) -> None:
    """Raise :class:`Singularity` at the first sample whose condition index is below ``eps``."""
    if robot.task_axes is None:
        return
    ci = np.asarray(robot.condition_index(q))
    bad = ci < eps  # a dip between samples shows as a branch flip (see _check_joint_path)
    if np.any(bad):
        i = int(np.argmax(bad))
        raise Singularity(
            f"the path passes (near) a singularity at t = {t[i]:.4g} s: condition index "
            f"{ci[i]:.3g} < {eps:g} at {_pose_text(poses[i])} — move the path away from it "
            "or use a joint move there"
        )


def _check_joint_path(robot: Robot, q: FloatArray, t: FloatArray, poses: FloatArray) -> None:
    """Branch flips (a joint jumping by more than 90° between samples) and range crossings."""
    jump = np.abs(np.diff(q, axis=0)) > 0.5 * np.pi
    if np.any(jump):
        i, j = (int(x) for x in np.argwhere(jump)[0])
        raise LimitViolation(
            f"joint {j + 1} jumps by {np.degrees(q[i + 1, j] - q[i, j]):.4g}° between t = {t[i]:.4g} s "
            f"and {t[i + 1]:.4g} s: the inverse kinematics flips branch near {_pose_text(poses[i + 1])} "
            "— the path crosses a singularity; avoid it or use a joint move"
        )
    lim = robot.limits
    ok = lim.within_position(q, tol=1e-9)
    if not np.all(ok):
        i, j = (int(x) for x in np.argwhere(~ok)[0])
        raise LimitViolation(
            f"joint {j + 1} leaves its range at t = {t[i]:.4g} s (q{j + 1} = {np.degrees(q[i, j]):.4g}° "
            f"outside [{np.degrees(lim.position_min[j]):.4g}°, {np.degrees(lim.position_max[j]):.4g}°]) "
            f"following {_pose_text(poses[i])}"
        )


def _invert_numeric(robot: Robot, poses: FloatArray, t: FloatArray, q0: FloatArray | None) -> FloatArray:
    """Sequential damped-least-squares IK, each sample seeded with the previous one (the
    first with ``q0``, with random restarts if that seed does not converge).

    An arm whose task axes are positions only (a planar 2R arm: ``x, y``) cannot follow
    the orientation too: it is solved for the TCP position (``mode='position'``)."""
    if q0 is None:
        raise InvalidInput(f"{robot.name} has no closed-form IK: give `q0` to seed the numeric solver")
    axes = robot.task_axes
    mode = "position" if axes is not None and set(axes) <= {"x", "y", "z"} else "pose"
    q = np.empty((poses.shape[0], robot.dof))
    prev = np.asarray(q0, dtype=float)
    for i in range(poses.shape[0]):  # sequential by nature: each solve seeds the next
        res = robot.ik_numeric(poses[i], prev, restarts=0, mode=mode)
        if i == 0 and res.status is not IKStatus.CONVERGED:
            res = robot.ik_numeric(poses[i], prev, mode=mode)
        if res.status is not IKStatus.CONVERGED:
            raise Unreachable(f"numeric IK failed at t = {t[i]:.4g} s ({_pose_text(poses[i])}): "
                              f"residual {res.position_error:.3g} m")
        q[i] = prev = res.q
    return q


def follow(
    robot: Robot,
    pose_trajectory: PoseTrajectory,
    *,
    period: float = 0.01,
    micro_period: float = 0.001,
    q0: ArrayLike | None = None,
    config: str | None = None,
    singularity_eps: float = SINGULARITY_EPS,
    strict: bool = False,
    retime: Retime = "optimal",
) -> FollowResult:
    """Invert a pose trajectory every generator ``period`` and micro-interpolate to ``micro_period``.

    Parameters
    ----------
    robot : Robot
        The arm (its TCP poses are matched to the trajectory's poses, world frame).
    pose_trajectory : PoseTrajectory
        Any :class:`~motionstack.cartesian.PoseTrajectory`, e.g. from
        :func:`motionstack.cartesian.plan_pose_trajectory`.
    period, micro_period : float
        Generator and controller periods, s (``micro_period`` ≤ ``period``).
    q0 : array_like, shape (dof,), optional
        The configuration at the start (its branch is kept); default: the first solution
        of the start pose (in ``config`` if given).
    config : str, optional
        Configuration flags (PDL2 style, e.g. ``'S E W'`` or ``'left up noflip'``).
    singularity_eps : float
        Raise :class:`Singularity` where the condition index falls below this.
    strict : bool
        Raise :class:`LimitViolation` instead of slowing down when joint speeds exceed the limits.
    retime : {'optimal', 'uniform'}
        How to slow down where the joint velocity or acceleration limits would be exceeded
        (path curvature, orientation method, a singular neighbourhood): ``'optimal'``
        re-times the path speed along the path with :func:`motionstack.dynamics.time_optimal`
        (never faster than the Cartesian timing, so the TCP speed limit holds; the geometry
        is unchanged), ``'uniform'`` stretches the whole motion by one factor. Both are
        followed by a small uniform stretch if the micro-interpolated spline still exceeds a
        limit by rounding.

    Returns
    -------
    FollowResult
        A trajectory (the 1 ms spline) with the generator points, the controller samples,
        the slow-down applied, the deviation from the path and the ``report`` of the joint
        limits (exact peaks).

    Raises
    ------
    InvalidInput
        Bad periods, ``q0`` of the wrong size, no seed for numeric IK, not a pose trajectory.
    Unreachable
        The path leaves the workspace (or numeric IK fails), with the time and pose.
    Singularity
        The condition index falls below ``singularity_eps``.
    LimitViolation
        A branch flip, a joint leaving its range, or (``strict``) joint speeds over the limits.

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.cartesian import Line, SlerpInterpolation, plan_pose_trajectory
    >>> from motionstack.limits import CartesianLimits
    >>> from motionstack.robot import load_robot
    >>> puma = load_robot("puma560")
    >>> q0 = np.array([0.1, -0.6, 0.3, 0.2, 0.9, 0.1])
    >>> T0 = puma.fk(q0)
    >>> line = Line(T0[:3, 3], T0[:3, 3] + [0.1, 0.15, -0.1])
    >>> lim = CartesianLimits(linear_velocity=0.25, linear_acceleration=1.0, linear_jerk=10.0)
    >>> res = follow(puma, plan_pose_trajectory(line, SlerpInterpolation(T0[:3, :3], T0[:3, :3]), lim), q0=q0)
    >>> res.max_path_deviation < 1e-6, res.config, res.sample([0.0, res.duration]).q.shape
    (True, 'right down noflip', (2, 6))
    """
    if not isinstance(pose_trajectory, PoseTrajectory):
        raise InvalidInput(f"`pose_trajectory` must be a pose trajectory (duration, sample), "
                           f"got {type(pose_trajectory).__name__}")
    period = as_positive_scalar("period", period)
    micro_period = as_positive_scalar("micro_period", micro_period)
    check_choice("retime", retime, RETIME_METHODS)
    if micro_period > period:
        raise InvalidInput(f"`micro_period` = {micro_period!r} s must not exceed the generator `period` = {period!r} s")
    qs = None if q0 is None else np.asarray(q0, dtype=float)
    if qs is not None and qs.shape != (robot.dof,):
        raise InvalidInput(f"wrong argument size: `q0` expected {robot.dof} values, got {qs.shape}")
    traj = pose_trajectory
    warnings: list[str] = []
    total_scale = 1.0
    kinematic = [c for c in joint_constraints(robot.limits, quantities=("velocity", "acceleration"))
                 if isinstance(c, JointDerivativeConstraint)]
    for _ in range(_MAX_RESCALES + 1):
        duration = traj.duration
        for name, step in (("period", period), ("micro_period", micro_period)):  # before anything is allocated
            check_sample_budget(sample_count(duration, step), dof=robot.dof,
                                what=f"`{name}` = {step:.3g} s over the {duration:.4g} s motion",
                                hint=f"use a longer `{name}`")
        # a fixed generator period; the last interval ends exactly at the end of the motion
        t = np.arange(int(np.floor(duration / period + 1e-9)) + 1) * period
        if duration - t[-1] > 1e-9 or t.shape[0] < 2:
            t = np.append(t, duration)
        ps = traj.sample(t)
        poses = ps.poses
        q, cfg = _invert(robot, poses, t, qs, config)
        _check_singularity(robot, q, t, poses, singularity_eps)
        _check_joint_path(robot, q, t, poses)
        J0 = robot.jacobian(q[[0, -1]])
        twist = np.concatenate([ps.velocity[[0, -1]], ps.angular_velocity[[0, -1]]], axis=1)
        qd_ends = np.einsum("nij,nj->ni", np.linalg.pinv(J0), twist)
        micro_res = micro_interpolate(t, q, period=micro_period, v0=qd_ends[0], v1=qd_ends[1])
        spline, samples = micro_res.trajectory, micro_res.samples
        # exact peaks of the spline's pieces, as ratios to the limits and the stretch they need
        found = {c.order: extrema(spline, c.order) for c in kinematic}
        ratios = {c.quantity: float(np.max(c.ratio_of_extrema(found[c.order].low, found[c.order].high)))
                  for c in kinematic}  # signed bounds: per side
        k = max((c.scale_for_ratio(ratios[c.quantity]) for c in kinematic), default=1.0)
        if k <= 1.0 + 1e-9:
            break
        if strict:
            raise LimitViolation(
                f"joint speeds/accelerations reach {k:.4g}× what the limits allow (in time-scaling "
                "terms) along this Cartesian motion — lower the speed or pass strict=False"
            )
        if retime == "optimal" and traj is pose_trajectory:
            before = traj.duration
            # a little inside the limits: the 1 ms spline through the re-timed generator
            # points rounds the corners of the optimal s̈ steps and would overshoot them
            margin = joint_constraints(robot.limits.scaled(velocity=_RETIME_MARGIN, acceleration=_RETIME_MARGIN**2),
                                       quantities=("velocity", "acceleration"))
            warp = time_optimal(spline, margin, grid=_RETIME_GRID, sd0=(0.0, 1.0), sd1=(0.0, 1.0), sd_max=1.0)
            traj = TimeWarpedPose(pose_trajectory, warp.trajectory)
            total_scale = traj.duration / before
            warnings.append(f"re-timed the path speed along the path ({before:.4g} s → {traj.duration:.4g} s, "
                            f"a uniform stretch would take {k * before:.4g} s) to keep joint speeds and "
                            "accelerations within limits")
            continue
        step = k * 1.001
        total_scale *= step
        if isinstance(traj, TimedPosePath):
            traj = traj.rescaled(traj.time_scale * step)
        else:
            traj = TimeScaledPose(traj, step)
        warnings.append(f"slowed the Cartesian timing by {step:.4g}× to keep joint speeds and accelerations within limits")
    else:
        raise LimitViolation("could not bring the joint motion within its limits by slowing down")
    # deviation of the micro-interpolated motion from the true path
    T_fk = robot.fk(samples.q)
    T_path = traj.sample(samples.t).poses
    d, ang = pose_distance(T_fk, T_path)
    return FollowResult(trajectory=spline, t_generator=t, q_generator=q, samples=samples, time_scale=total_scale,
                        max_path_deviation=float(np.max(d)), max_orientation_deviation=float(np.max(ang)),
                        report=_exact_report(robot, spline, found), config=cfg, warnings=tuple(warnings))
