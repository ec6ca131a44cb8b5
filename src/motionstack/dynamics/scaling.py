"""Dynamic scaling of a timed trajectory ([Rocco, pp. 57–62]).

Along ``q(σ(t))`` the torques are ``τ = α(σ)σ̈ + β(σ)σ̇² + γ(σ)``; a linear time scaling
``θ = k·t`` (travel time ``kT``) divides ``σ̇²`` and ``σ̈`` by ``k²`` and leaves the gravity
term ``γ = g`` alone, so

    τ(θ) − g = (τ(t) − g) / k²

and the torques of every candidate ``k`` follow from one evaluation of the dynamics.

- :func:`scale_uniform`: the smallest ``k ≥ 1`` with ``|g + (τ − g)/k²| ≤ U`` everywhere
  (without gravity this is the source's ``k² = max(1, max|τ₁|/U₁, max|τ₂|/U₂)``); at least
  one torque then touches its limit.
- :func:`scale_variable`: slow down only where torque saturates. The trajectory is read
  as a path with parameter ``s`` = its own time; the time-optimal timing of that path
  under the torque limits with the path speed capped at ``ṡ ≤ 1`` is the identity
  (``ṡ = 1``) wherever the original is feasible and slower only around saturation, with
  ``ṡ`` continuous (it changes with bounded ``s̈``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..budget import check_sample_budget, sample_count
from ..errors import InvalidInput, LimitViolation
from ..limits import (
    Constraint,
    ConstraintReport,
    JointLimits,
    JointTorqueConstraint,
    evaluate,
    joint_constraints,
    uniform_torque_scale,
)
from ..trajectory import JointSamples, Trajectory, TrajectoryResult
from ..validation import FloatArray, as_float_array, as_positive_vector, as_scalar
from .optimal_timing import TimeOptimalResult, time_optimal
from .path import JointPath

__all__ = ["StretchedTrajectory", "UniformScaling", "VariableScaling", "scale_uniform", "scale_variable"]


class StretchedTrajectory:
    """``q(t/k)``: a trajectory slowed uniformly by ``k`` (duration ``k·T``)."""

    def __init__(self, trajectory: Trajectory, k: float) -> None:
        self.original = trajectory
        self.k = float(k)

    def __repr__(self) -> str:
        return f"StretchedTrajectory(k={self.k:.6g}, duration={self.duration:.6g} s)"

    @property
    def duration(self) -> float:
        return self.k * float(self.original.duration)

    @property
    def dof(self) -> int:
        return int(self.original.dof)

    def sample(self, t: ArrayLike) -> JointSamples:
        """States at ``t`` (s): the original's at ``t/k``, derivatives divided by ``k, k², k³``."""
        t = np.atleast_1d(as_float_array("t", t)).ravel()
        k = self.k
        s = self.original.sample(t / k)
        return JointSamples(t, s.q, s.qd / k, s.qdd / k ** 2, s.qddd / k ** 3)


@dataclass(frozen=True, slots=True, eq=False)
class UniformScaling(TrajectoryResult):
    """Result of :func:`scale_uniform`: the scaled trajectory itself, and what was computed about it.

    It is a :class:`~motionstack.Trajectory` (``duration = k·T`` in s, ``dof``,
    ``sample(t)``: those of ``trajectory``).

    Attributes
    ----------
    trajectory : StretchedTrajectory or Trajectory
        ``q(t/k)``; the original trajectory itself, unchanged, when ``k = 1``.
    k : float
        The stretch (travel time ``k·T``), ≥ 1.
    t : ndarray, shape (N,)
        The original's sample times, s.
    tau, gravity : ndarray, shape (N, dof)
        Torques and gravity torques of the *original* trajectory at ``t`` (N·m).
    report : ConstraintReport
        The constraints evaluated on the scaled trajectory at ``k·t`` (``report.worst ≤ 1``);
        ``report.binding`` is the limit that sets ``k`` (the one closest to its bound
        when ``k = 1``).
    warnings : tuple of str
        What the caller should know (that nothing needed scaling, when ``k = 1``).
    """

    trajectory: Trajectory
    k: float
    t: FloatArray
    tau: FloatArray
    gravity: FloatArray
    report: ConstraintReport
    warnings: tuple[str, ...] = ()

    def scaled_torques(self) -> FloatArray:
        """``g + (τ − g)/k²``: the scaled trajectory's torques at ``k·t`` (N·m), no dynamics call."""
        return self.gravity + (self.tau - self.gravity) / self.k ** 2


def _torque_limit(robot: Any, torque: ArrayLike | None) -> FloatArray:
    if robot is None or not callable(getattr(robot, "inverse_dynamics", None)):
        raise InvalidInput(f"`robot` must be a Robot with dynamics, got {robot!r}")
    if torque is None:
        lim = getattr(getattr(robot, "limits", None), "torque", None)
        if lim is None:
            raise InvalidInput(f"{getattr(robot, 'name', 'the robot')} has no torque limits — hint: pass `torque=`")
        return np.asarray(lim, dtype=float)
    return as_positive_vector("torque", torque, size=int(robot.dof))


def scale_uniform(robot: Any, traj: Trajectory, *, torque: ArrayLike | None = None,
                  limits: JointLimits | None = None, period: float = 1e-3) -> UniformScaling:
    """The smallest uniform stretch ``k ≥ 1`` that makes the torques (and ``limits``) feasible.

    Parameters
    ----------
    robot : Robot
        With dynamics (inertias).
    traj : Trajectory
        A joint trajectory of ``robot``.
    torque : array_like, shape (dof,), optional
        Torque limits ``U`` (N·m); default ``robot.limits.torque``.
    limits : JointLimits, optional
        Velocity/acceleration/jerk limits to honour as well (their own ``k`` rules).
    period : float
        Sample spacing of the evaluation, s.

    Returns
    -------
    UniformScaling
        The stretched trajectory with its ``k``, torques and ``report``; ``traj`` itself
        (``k = 1``, said in ``warnings``) when it already respects the limits.

    Raises
    ------
    InvalidInput
        No dynamics, no torque limits, malformed arguments.
    LimitViolation
        Gravity alone exceeds a torque limit somewhere (no ``k`` helps): the message names
        the time, the joint and the torques.

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.interpolate import CubicSpline
    >>> from motionstack.robot import load_robot
    >>> from motionstack.dynamics import JointPath, identity_timing
    >>> robot = load_robot("planar2r")                      # horizontal plane: no gravity
    >>> fast = identity_timing(JointPath(CubicSpline([0.0, 0.3], [[0.0, 0.0], [1.5, -1.0]],
    ...                                              bc_type="clamped")))
    >>> res = scale_uniform(robot, fast)
    >>> k2 = np.max(np.abs(res.tau) / robot.limits.torque)   # the source's rule without gravity
    >>> bool(np.isclose(res.k ** 2, k2)), round(float(np.max(np.abs(res.scaled_torques()) / 20.0)), 9)
    (True, 1.0)
    >>> res.report.binding.label, bool(np.isclose(res.duration, res.k * 0.3))
    ('joint 1 torque', True)
    """
    if not isinstance(traj, Trajectory):
        raise InvalidInput(f"`traj` must be a joint Trajectory, got {type(traj).__name__}")
    U = _torque_limit(robot, torque)
    step = as_scalar("period", period)
    if not 0.0 < step <= 0.1:
        raise InvalidInput(f"`period` must be in (0, 0.1] s, got {step!r}")
    T = float(traj.duration)
    check_sample_budget(sample_count(T, step), dof=int(traj.dof), what=f"checking a {T:.4g} s trajectory every {step:g} s",
                        hint="give a larger `period`")
    t = np.union1d(np.arange(0.0, T, step), [T])
    smp = traj.sample(t)
    tau = np.asarray(robot.inverse_dynamics(smp.q, smp.qd, smp.qdd), dtype=float)
    g = np.asarray(robot.gravity(smp.q), dtype=float)
    k = uniform_torque_scale(tau, g, U)
    if not np.isfinite(k):
        over = np.abs(g) > U
        n, j = np.unravel_index(int(np.argmax(over)), over.shape) if over.any() else np.unravel_index(
            int(np.argmax(np.abs(tau) / U)), tau.shape)
        raise LimitViolation(
            f"no uniform stretch makes the torques feasible: at t = {t[n]:.6g} s the gravity torque of joint {j + 1} "
            f"is {abs(g[n, j]):.6g} N·m, at or above its limit {U[j]:.6g} N·m — hint: change the path")
    cons: list[Constraint] = [JointTorqueConstraint(robot, U)]
    if limits is not None:
        cons += list(joint_constraints(limits.broadcast(traj.dof), quantities=("velocity", "acceleration", "jerk")))
        k = max(k, evaluate(cons[1:], smp).time_scale)
    if k == 1.0:
        report = evaluate(cons, smp)
        note = (f"no scaling needed: the trajectory respects the limits (k = 1; {report.binding.describe()}); "
                "returned unchanged")
        return UniformScaling(traj, 1.0, t, tau, g, report, (note,))
    stretched = StretchedTrajectory(traj, k)
    report = evaluate(cons, stretched.sample(t * k))
    return UniformScaling(stretched, k, t, tau, g, report)


@dataclass(frozen=True, slots=True, eq=False)
class VariableScaling(TrajectoryResult):
    """Result of :func:`scale_variable`: the slowed trajectory itself, and what was computed about it.

    It is a :class:`~motionstack.Trajectory` (``duration`` in s, ``dof``, ``sample(t)``:
    those of ``trajectory``).

    Attributes
    ----------
    trajectory : RetimedTrajectory or Trajectory
        ``q(s(t))`` with ``s`` the original time; the original trajectory itself,
        unchanged, where no interval needed slowing (``slowed`` all false).
    original_duration : float
        The original's duration, s.
    slowed : ndarray of bool, shape (N,)
        Grid intervals where the motion is slower than the original (``ṡ < 1``).
    timing : TimeOptimalResult
        The time warp: the time-optimal timing of the original read as a path, under the
        torque limits with ``ṡ ≤ 1`` (its ``binding_spans`` say which torque binds where).
    report : ConstraintReport
        The torque constraint evaluated on the slowed trajectory (``report.worst ≤ 1``).
    warnings : tuple of str
        What the caller should know (that nothing needed slowing, when so).
    """

    trajectory: Trajectory
    original_duration: float
    slowed: np.ndarray
    timing: TimeOptimalResult
    report: ConstraintReport
    warnings: tuple[str, ...] = ()

    @property
    def s(self) -> FloatArray:
        """The grid of the original time, shape (N + 1,), s."""
        return self.timing.s

    @property
    def sd(self) -> FloatArray:
        """The warp's speed ``ṡ`` at the grid nodes, shape (N + 1,) (1 = unchanged)."""
        return self.timing.sd


def scale_variable(robot: Any, traj: Trajectory, *, torque: ArrayLike | None = None, grid: int | None = None,
                   period: float = 1e-3) -> VariableScaling:
    """Slow ``traj`` down only where its torques exceed the limits (a time warp ``s(t)``).

    Parameters
    ----------
    robot : Robot
        With dynamics.
    traj : Trajectory
        A joint trajectory of ``robot``.
    torque : array_like, shape (dof,), optional
        Torque limits (N·m); default ``robot.limits.torque``.
    grid : int, optional
        Grid intervals over the original time; default one per millisecond (at least 200).
    period : float
        Verification sample spacing, s.

    Returns
    -------
    VariableScaling
        ``trajectory`` respects the torque limits at every ``period`` sample; where the
        original already did, ``ṡ = 1`` (the same motion, shifted in time); the original
        itself where nothing needed slowing.

    Raises
    ------
    InvalidInput
        As :func:`scale_uniform`.
    LimitViolation
        Gravity alone exceeds a torque limit (the message names the original time ``s``).

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.interpolate import CubicSpline
    >>> from motionstack.robot import load_robot
    >>> from motionstack.dynamics import JointPath, identity_timing
    >>> robot = load_robot("planar2r")
    >>> fast = identity_timing(JointPath(CubicSpline([0.0, 0.3], [[0.0, 0.0], [1.5, -1.0]],
    ...                                              bc_type="clamped")))
    >>> res = scale_variable(robot, fast)
    >>> bool(0.3 < res.duration < scale_uniform(robot, fast).duration), bool(res.report.worst <= 1 + 1e-9)
    (True, True)
    """
    if not isinstance(traj, Trajectory):
        raise InvalidInput(f"`traj` must be a joint Trajectory, got {type(traj).__name__}")
    U = _torque_limit(robot, torque)
    T = float(traj.duration)
    n = max(200, int(np.ceil(T / 1e-3))) if grid is None else grid
    cons = [JointTorqueConstraint(robot, U)]
    res = time_optimal(JointPath(traj), cons, robot=robot, grid=n, sd0=(0.0, 1.0), sd1=(0.0, 1.0),
                       verify_period=period, sd_max=1.0)
    slowed = (res.sd[:-1] < 1.0 - 1e-9) | (res.sd[1:] < 1.0 - 1e-9)
    if not slowed.any():
        report = evaluate(cons, traj.sample(np.append(np.arange(0.0, T, float(period)), T)))  # checked by time_optimal
        note = "no slowing needed: the torques stay within their limits along the whole motion; returned unchanged"
        return VariableScaling(traj, T, slowed, res, report, (note,))
    return VariableScaling(res.trajectory, T, slowed, res, res.report)
