"""Closed-form inverse kinematics on plain arrays: solver dispatch, whole-turn fitting, selection.

:meth:`Robot.ik_batch <motionstack.robot.Robot.ik_batch>` and
:meth:`Robot.ik <motionstack.robot.Robot.ik>` validate their arguments and call these
functions. A :class:`~motionstack.robot.ClosedFormSolver` gives every branch of N poses in
the robot's base frame; :func:`fit_turns` moves the revolute joints by whole turns toward
a reference and into the limits; :func:`select_branches` keeps the branches of one pose
that are valid (and on the requested configuration) or says why there are none;
:func:`solution_quality` measures residuals and condition indices with pinocchio.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..limits import JointLimits
from ..spatial import as_pose, pose_inverse, rotation_angle, wrap_angle
from ..validation import FloatArray
from . import numeric_ik
from .arguments import JointArguments, frozen
from .chain import KinematicChain
from .closed_form import ClosedFormSolver, RawIK
from .configuration import Configuration
from .ik_model import IKModel
from .ik_results import IKBatch, IKSolution, IKSolutions, NumericIKBatch, NumericIKResult
from .kinematics import LIMIT_TOL, limit_violations

__all__ = [
    "InverseKinematicsMethods",
    "closed_form_batch",
    "fit_turns",
    "select_branches",
    "solution_quality",
]

_TWO_PI = 2.0 * np.pi


def fit_turns(q: FloatArray, revolute: np.ndarray, limits: JointLimits, near: FloatArray | None) -> FloatArray:
    """Wrap revolute joints to (−π, π], move toward ``near`` by whole turns, then into limits.

    Parameters
    ----------
    q : ndarray, shape (..., dof)
        Joint positions, rad (m for prismatic joints, left unchanged).
    revolute : ndarray of bool, shape (dof,)
        Which joints are revolute.
    limits : JointLimits
        The position range that whole-turn shifts try to reach.
    near : ndarray, broadcastable to ``q``, optional
        Reference configuration (e.g. the previous sample of a path), rad.

    Returns
    -------
    ndarray, shape like ``q``
    """
    if not revolute.any():
        return q
    qr = q[..., revolute]
    qr = wrap_angle(qr)  # canonical (−π, π] before any shift toward `near` or the limits
    if near is not None:
        nr = near[..., revolute]
        qr = qr + _TWO_PI * np.round((nr - qr) / _TWO_PI)
    lo, hi = limits.position_min, limits.position_max
    if lo is not None:
        lo_r = lo[revolute]
        up = np.ceil((lo_r - qr) / _TWO_PI - 1e-12)
        qr = np.where(qr < lo_r - LIMIT_TOL, qr + _TWO_PI * np.maximum(up, 0.0), qr)
    if hi is not None:
        hi_r = hi[revolute]
        dn = np.ceil((qr - hi_r) / _TWO_PI - 1e-12)
        qr = np.where(qr > hi_r + LIMIT_TOL, qr - _TWO_PI * np.maximum(dn, 0.0), qr)
    out = q.copy()
    out[..., revolute] = qr
    return out


def closed_form_batch(
    solver: ClosedFormSolver,
    T_world_tcp: FloatArray,
    base: FloatArray,
    tool: FloatArray,
    limits: JointLimits,
    revolute: np.ndarray,
    near: FloatArray | None,
) -> tuple[IKBatch, RawIK]:
    """Every branch of N validated poses, fitted by whole turns and checked against the limits.

    Parameters
    ----------
    solver : ClosedFormSolver
        The robot family's solver.
    T_world_tcp : ndarray, shape (N, 4, 4)
        Target TCP poses in the world, m.
    base, tool : ndarray, shape (4, 4)
        ``T_world_base`` and ``T_flange_tcp``.
    limits : JointLimits
        The robot's limits.
    revolute : ndarray of bool, shape (dof,)
    near : ndarray, shape (1 or N, 1, dof), optional
        Whole-turn reference per pose (see :func:`fit_turns`); also resolves the joints a
        singular pose leaves free.

    Returns
    -------
    batch : IKBatch
    raw : RawIK
        The solver's unfiltered result (workspace miss and tilt per pose).
    """
    N = T_world_tcp.shape[0]
    hint = None if near is None else np.broadcast_to(near[:, 0, :], (N, revolute.shape[0]))
    raw = solver.solve(pose_inverse(base) @ T_world_tcp, np.asarray(tool), near=hint)
    q = fit_turns(raw.q, revolute, limits, near)
    within = limits.within_position(q, tol=LIMIT_TOL).all(axis=-1)
    batch = IKBatch(q=q, configs=solver.configs, reachable=raw.reachable, within_limits=within,
                    singular=raw.singular & raw.reachable)
    return batch, raw


def select_branches(
    batch: IKBatch,
    raw: RawIK,
    want: Configuration | None,
    *,
    robot_name: str,
    family: str,
    position: FloatArray,
    limits: JointLimits,
    joint_names: Sequence[str],
) -> tuple[list[int], str | None]:
    """Branches of the single pose of ``batch`` that are valid and match ``want``, or why none.

    Parameters
    ----------
    batch, raw : IKBatch, RawIK
        From :func:`closed_form_batch` for one pose.
    want : Configuration, optional
        Keep only branches matching these flags.
    robot_name, family : str
        For messages.
    position : ndarray, shape (3,)
        The target TCP position in the world, m (for messages).
    limits : JointLimits
    joint_names : sequence of str

    Returns
    -------
    branches : list of int
        Columns of ``batch`` to return, in the solver's order.
    reason : str or None
        Why ``branches`` is empty (unreachable pose, configuration not available, every
        solution out of the joint limits — with the violations); None when it is not.
    """
    raw_ok = batch.reachable[0]
    if not raw_ok.any():
        if raw.tilt[0] > 0:
            return [], (
                f"pose is unreachable for {robot_name}: it departs by {raw.tilt[0]:.3g} "
                f"(rad or m) from the poses a {family} arm can take — keep the "
                "target in the arm's plane / with its tool axis along the base z"
            )
        return [], (
            f"pose is unreachable for {robot_name}: it lies {raw.miss[0]:.6g} m outside "
            f"the workspace (position {np.round(position, 6).tolist()} m in the world)"
        )
    cols = [b for b, c in enumerate(batch.configs) if want is None or want.matches(c)]
    keep = [b for b in cols if batch.valid[0, b]]
    if keep:
        return keep, None
    cand = [b for b in cols if raw_ok[b]]
    if not cand:
        return [], (
            f"pose is not reachable in configuration '{want}' by {robot_name}; reachable "
            "configurations: " + ", ".join(f"'{batch.configs[b]}'" for b in np.flatnonzero(raw_ok))
        )
    details = "; ".join(
        f"'{batch.configs[b]}': " + ", ".join(limit_violations(batch.q[0, b], limits, joint_names)) for b in cand
    )
    return [], (
        f"pose is reachable by {robot_name} but every solution"
        + ("" if want is None else f" in configuration '{want}'")
        + f" violates the joint limits — {details}"
    )


def solution_quality(
    model: pin.Model,
    data: pin.Data,
    tcp_frame_id: int,
    Q: FloatArray,
    T_world_tcp: FloatArray,
    *,
    full_pose: bool,
    base: FloatArray,
    task_axes: tuple[int, ...] | None,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Position and orientation residuals and condition indices of K solutions of one pose.

    pinocchio's kinematics, one configuration at a time (a handful of C++ calls beats the
    vectorised chain's per-joint numpy passes for at most eight rows); the model carries
    ``$BASE`` and ``$TOOL`` like the chain does.

    Parameters
    ----------
    model, data, tcp_frame_id
        The robot's pinocchio model, workspace and TCP frame.
    Q : ndarray, shape (K, dof)
        Solutions, rad (m).
    T_world_tcp : ndarray, shape (4, 4)
        The target.
    full_pose : bool
        Whether the orientation residual is meaningful (False: reported as 0).
    base : ndarray, shape (4, 4)
        ``T_world_base`` (the task Jacobian is in base coordinates).
    task_axes : tuple of int, optional
        Rows of the task Jacobian; None (no task space): the condition index is NaN.

    Returns
    -------
    position_error : ndarray, shape (K,)
        m.
    orientation_error : ndarray, shape (K,)
        rad.
    condition_index : ndarray, shape (K,)
        σmin/σmax of the task Jacobian (NaN when the robot has no task space).
    """
    M = data.oMf[tcp_frame_id]
    world = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    K, n = Q.shape
    P = np.empty((K, 3))
    R = np.empty((K, 3, 3))
    J = np.empty((K, 6, n))
    for k in range(K):
        J[k] = pin.computeFrameJacobian(model, data, Q[k], tcp_frame_id, world)
        P[k] = M.translation
        R[k] = M.rotation
    d = np.linalg.norm(P - T_world_tcp[:3, 3], axis=1)
    ang = rotation_angle(R, T_world_tcp[:3, :3]) if full_pose else np.zeros(K)
    if task_axes is not None:
        Rb = base[:3, :3].T
        Jb = np.concatenate([Rb @ J[:, :3], Rb @ J[:, 3:]], axis=1)[:, list(task_axes)]
        sv = np.linalg.svd(Jb, compute_uv=False)
        ci = np.where(sv[:, 0] > 0, sv[:, -1] / np.where(sv[:, 0] > 0, sv[:, 0], 1.0), 0.0)
    else:
        ci = np.full(K, np.nan)
    return d, ang, ci


class InverseKinematicsMethods(JointArguments):
    """The inverse-kinematics methods of :class:`~motionstack.robot.Robot`."""

    __slots__ = ()
    _solver: ClosedFormSolver | None
    _chain: KinematicChain
    _base: FloatArray
    _tool: FloatArray
    _limits: JointLimits
    _task_axes: tuple[int, ...] | None
    _model: pin.Model
    _data: pin.Data
    _tcp: int
    joint_names: tuple[str, ...]

    def _require_solver(self) -> ClosedFormSolver:
        if self._solver is None:
            raise InvalidInput(
                f"{self._name} has no closed-form inverse kinematics — use "
                "`robot.ik_numeric(T, q_seed)` (or build it with `closed_form=`)"
            )
        return self._solver

    def configuration(self, q: ArrayLike) -> Configuration | list[Configuration]:
        """The configuration flags (branch) of ``q``: one, or a list for shape (N, dof)."""
        solver = self._require_solver()
        Q, single = self._q("q", q)
        idx = solver.classify(Q, self._tool)
        cfgs = [solver.configs[i] for i in idx]
        return cfgs[0] if single else cfgs

    def _near(self, near: ArrayLike | None, N: int) -> FloatArray | None:
        if near is None:
            return None
        near_arr, _ = self._q("near", near)
        if near_arr.shape[0] not in (1, N):
            raise InvalidInput(f"wrong argument size: `near` has {near_arr.shape[0]} rows for {N} poses")
        return near_arr[:, None, :]

    def ik_batch(self, T: ArrayLike, *, near: ArrayLike | None = None) -> IKBatch:
        """Closed-form IK of N poses, every configuration at once (vectorised).

        Parameters
        ----------
        T : array_like, shape (N, 4, 4) or (4, 4)
            Target TCP poses in the world (``T_world_tcp``), m.
        near : array_like, shape (dof,) or (N, dof), optional
            Revolute joints are shifted by whole turns to be as close as possible to
            ``near`` (e.g. the previous sample of a path) while staying in the limits;
            without it angles are wrapped to (−π, π] and shifted only to fit the limits.
            At a singular pose it also fixes the joints the pose leaves free (UR: q6 at
            q5 = 0; otherwise q6 = 0 there).

        Returns
        -------
        IKBatch
            Every branch of every pose, with ``reachable`` / ``within_limits`` /
            ``singular`` masks; never raises for unreachable poses.

        Raises
        ------
        InvalidInput
            ``T`` is not a pose or a stack of poses, ``near`` has the wrong shape, or the
            robot has no closed form.

        Examples
        --------
        >>> import numpy as np
        >>> from motionstack.robot import load_robot
        >>> puma = load_robot("puma560")
        >>> batch = puma.ik_batch(puma.fk(np.zeros((5, 6)) + [0.1, 0.7, -2.0, 0.3, 0.5, -0.2]))
        >>> batch.q.shape
        (5, 8, 6)
        """
        solver = self._require_solver()
        Tw = as_pose("T", T)
        if Tw.ndim == 2:
            Tw = Tw[None]
        if Tw.ndim != 3:
            raise InvalidInput(f"`T` must have shape (4, 4) or (N, 4, 4), got {Tw.shape}")
        near_arr = self._near(near, Tw.shape[0])
        return closed_form_batch(solver, Tw, self._base, self._tool, self._limits, self._chain.revolute, near_arr)[0]

    def ik(self, T: ArrayLike, *, config: str | Configuration | None = None,
           near: ArrayLike | None = None) -> IKSolutions:
        """Closed-form inverse kinematics: every solution of one pose within the limits.

        One rule, with or without ``config``: the solutions that exist are returned,
        possibly none, and an empty result says why (``.reason``); nothing is raised for
        a pose without solutions. ``ik(T, ...).unwrap()`` is the single-answer form: the
        first solution's ``q``, or :class:`~motionstack.Unreachable` with the reason.

        Parameters
        ----------
        T : array_like, shape (4, 4)
            Target TCP pose in the world, ``T_world_tcp``, m.
        config : str or Configuration, optional
            Keep only solutions on this branch, e.g. ``'S E W'`` or ``'left down'``
            (see :class:`~motionstack.robot.Configuration`).
        near : array_like, shape (dof,), optional
            Choose, among whole-turn equivalents, the angles nearest to ``near``, rad.

        Returns
        -------
        IKSolutions
            An immutable sequence of :class:`IKSolution` (no truth value) in the order of the solver's configurations
            (right/left × up/down × noflip/flip); out-of-limit solutions are dropped;
            solutions at a singularity are kept and flagged ``singular=True``. When it is
            empty, ``reason`` says whether the pose is outside the workspace (and by how
            much), not reachable on the requested branch (and which branches reach it), or
            reachable only outside the joint limits (and which joints).

        Raises
        ------
        InvalidInput
            ``T`` is not a pose, ``config`` is malformed, or the robot has no closed form.

        Examples
        --------
        >>> from motionstack.robot import load_robot
        >>> puma = load_robot("puma560")
        >>> T = puma.fk([0.1, 0.7, -2.0, 0.3, 0.5, -0.2])
        >>> [str(s.config) for s in puma.ik(T, config="E")]
        ['right down noflip']
        >>> none = puma.ik(T, config="S")                 # left shoulder: out of joint 1's range
        >>> len(none), none.reason.split(" — ")[0]
        (0, "pose is reachable by puma560 but every solution in configuration 'left up noflip' violates the joint limits")
        >>> puma.ik(T, config="E")[0].config.pdl2
        'E'
        >>> puma.ik(T).unwrap().round(6).tolist()     # the single answer: the first solution's q
        [0.1, 0.7, -2.0, 0.3, 0.5, -0.2]
        """
        solver = self._require_solver()
        Tw = self._one_pose(T)
        want = None if config is None else Configuration.parse(config)
        batch, raw = closed_form_batch(solver, Tw[None], self._base, self._tool, self._limits,
                                       self._chain.revolute, self._near(near, 1))
        keep, reason = select_branches(batch, raw, want, robot_name=self._name, family=solver.family,
                                       position=Tw[:3, 3], limits=self._limits, joint_names=self.joint_names)
        if reason is not None:
            return IKSolutions((), reason)
        Q = batch.q[0, keep]
        d, ang, ci = solution_quality(self._model, self._data, self._tcp, Q, Tw, full_pose=solver.full_pose,
                                      base=self._base, task_axes=self._task_axes)
        return IKSolutions(
            IKSolution(q=frozen(Q[k]), config=batch.configs[b], singular=bool(batch.singular[0, b]),
                       position_error=float(d[k]), orientation_error=float(ang[k]),
                       condition_index=float(ci[k]))
            for k, b in enumerate(keep)
        )

    # --- numeric inverse kinematics: every call from Robot into .numeric_ik is here -----
    # Robot builds its IKModel once (IKModel.from_robot: public attributes only); the
    # numeric solvers take that model, never the Robot.

    _ik_model: IKModel

    @staticmethod
    def _one_pose(T: ArrayLike) -> FloatArray:
        return numeric_ik.as_one_pose(T, hint=" — use `ik_batch` for many")

    def ik_numeric(self, T: ArrayLike, q_seed: ArrayLike, **options: Any) -> NumericIKResult:
        """Numeric inverse kinematics (damped least squares / CLIK) of one pose.

        Parameters
        ----------
        T : array_like, shape (4, 4)
            Target TCP pose in the world, m.
        q_seed : array_like, shape (dof,)
            Starting configuration, rad (m).
        **options
            Keyword-only: ``mode`` ('pose' | 'position'), ``tol_position`` (m),
            ``tol_orientation`` (rad), ``max_iterations``, ``restarts``, ``seed``,
            ``secondary`` ('none' | 'joint_limits' | 'manipulability'),
            ``secondary_gain``; see :func:`motionstack.robot.numeric_ik.solve`.

        Returns
        -------
        NumericIKResult
            ``status`` says whether it converged; ``unwrap()`` raises if not.

        Raises
        ------
        InvalidInput
            A malformed pose, seed or option.
        """
        return numeric_ik.solve(self._ik_model, T, q_seed, **options)

    def ik_numeric_batch(self, T: ArrayLike, q_seed: ArrayLike, **options: Any) -> NumericIKBatch:
        """Numeric IK of N poses (N, 4, 4) from seeds (N, dof); see :func:`.numeric_ik.solve_batch`."""
        return numeric_ik.solve_batch(self._ik_model, T, q_seed, **options)
