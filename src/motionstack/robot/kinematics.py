"""Differential kinematics on plain arrays: Jacobians in a frame, task axes, manipulability.

The :class:`~motionstack.robot.Robot` methods ``jacobian``, ``manipulability``,
``condition_index``, ``limit_violations`` and ``reach`` validate their arguments and
call these functions, which work on a :class:`~motionstack.robot.KinematicChain` and
arrays of shape (N, dof). Units: m, rad.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal, get_args

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..limits import JointLimits
from ..validation import FloatArray, check_choice
from .arguments import JointArguments
from .chain import KinematicChain
from .ik_model import IKModel

__all__ = [
    "JACOBIAN_FRAMES",
    "LIMIT_TOL",
    "TASK_AXES",
    "JacobianFrame",
    "KinematicsMethods",
    "axes_indices",
    "condition_index",
    "jacobian_in_frame",
    "limit_violations",
    "manipulability",
    "sampled_reach",
    "violations_summary",
]

#: Names of the rows of a Jacobian / twist, in order: ``[v; ω]``.
TASK_AXES: tuple[str, ...] = ("x", "y", "z", "rx", "ry", "rz")
JacobianFrame = Literal["world", "tool", "base"]
#: The frames :func:`jacobian_in_frame` accepts.
JACOBIAN_FRAMES: tuple[str, ...] = get_args(JacobianFrame)
#: Tolerance (rad or m) of the position-range checks.
LIMIT_TOL = 1e-12
_AXIS_GROUPS = {"pose": TASK_AXES, "position": TASK_AXES[:3], "orientation": TASK_AXES[3:]}


def axes_indices(name: str, axes: Sequence[str] | str) -> tuple[int, ...]:
    """Row indices of the task axes ``axes`` (names from :data:`TASK_AXES`, or a group).

    Parameters
    ----------
    name : str
        Parameter name for messages.
    axes : sequence of str or {'pose', 'position', 'orientation'}
        Distinct axis names, or one of the groups.

    Returns
    -------
    tuple of int
        Indices into ``[v; ω]`` (0–5).

    Raises
    ------
    InvalidInput
        An unknown or repeated axis name, or an empty selection.
    """
    if isinstance(axes, str):
        axes = _AXIS_GROUPS.get(axes, (axes,))
    try:
        items = tuple(axes)
    except TypeError as exc:
        raise InvalidInput(f"`{name}` must be a sequence of axis names from {TASK_AXES}, got {axes!r}") from exc
    out = []
    for a in items:
        if a not in TASK_AXES:
            raise InvalidInput(
                f"unknown axis {a!r} in `{name}`; choose from: {', '.join(TASK_AXES)} "
                "(or 'pose', 'position', 'orientation')"
            )
        out.append(TASK_AXES.index(a))
    if not out or len(set(out)) != len(out):
        raise InvalidInput(f"`{name}` must name distinct task axes, got {axes!r}")
    return tuple(out)


def jacobian_in_frame(chain: KinematicChain, base: FloatArray, Q: FloatArray, frame: JacobianFrame) -> FloatArray:
    """Geometric TCP Jacobians ``[v; ω]`` of configurations ``Q`` in one frame's coordinates.

    Parameters
    ----------
    chain : KinematicChain
        The chain with ``$BASE`` and ``$TOOL`` folded in (world → TCP).
    base : ndarray, shape (4, 4)
        ``T_world_base`` (used for ``frame='base'``).
    Q : ndarray, shape (N, dof)
        Joint positions, rad (m for prismatic joints).
    frame : {'world', 'tool', 'base'}
        Coordinates of both the linear and the angular velocity.

    Returns
    -------
    ndarray, shape (N, 6, dof)
        m/s and rad/s per unit joint rate.
    """
    T, J = chain.fk_and_jacobian(Q)
    if frame == "world":
        return J
    R = T[:, :3, :3] if frame == "tool" else np.broadcast_to(base[:3, :3], (Q.shape[0], 3, 3))
    Rt = np.swapaxes(R, 1, 2)
    return np.concatenate([Rt @ J[:, :3], Rt @ J[:, 3:]], axis=1)


def manipulability(J: FloatArray) -> FloatArray:
    """Yoshikawa's ``W = √det(J Jᵀ)`` of task Jacobians (N, m, n), as the product of σ's.

    Computing it from the singular values keeps full accuracy next to singularities
    (``det(JJᵀ) ~ ε`` there would give ``W ~ √ε``). Zero when m > n.

    Returns
    -------
    ndarray, shape (N,)
        Units mix m and rad as the rows do.
    """
    s = np.linalg.svd(J, compute_uv=False)
    return np.prod(s, axis=1) if J.shape[1] <= J.shape[2] else np.zeros(J.shape[0])


def condition_index(J: FloatArray) -> FloatArray:
    """Condition index ``σmin / σmax`` of task Jacobians (N, m, n), in [0, 1].

    Zero for an all-zero Jacobian and when m > n (rank-deficient by construction).

    Returns
    -------
    ndarray, shape (N,)
    """
    s = np.linalg.svd(J, compute_uv=False)
    ci = np.where(s[:, 0] > 0, s[:, -1] / np.where(s[:, 0] > 0, s[:, 0], 1.0), 0.0)
    if J.shape[1] > J.shape[2]:
        ci = np.zeros_like(ci)
    return ci


def limit_violations(q: FloatArray, limits: JointLimits, joint_names: Sequence[str]) -> list[str]:
    """One line per joint of ``q`` (dof,) outside its range; joints numbered from 1.

    Returns
    -------
    list of str
        E.g. ``"joint 3 (j3) = -0.113 < min 0"`` (rad or m); empty when ``q`` is inside.
    """
    out = []
    lo, hi = limits.position_min, limits.position_max
    for i, v in enumerate(q):
        if lo is not None and v < lo[i] - LIMIT_TOL:
            out.append(f"joint {i + 1} ({joint_names[i]}) = {v:.6g} < min {lo[i]:.6g}")
        if hi is not None and v > hi[i] + LIMIT_TOL:
            out.append(f"joint {i + 1} ({joint_names[i]}) = {v:.6g} > max {hi[i]:.6g}")
    return out


def violations_summary(violations: Sequence[str], *, shown: int = 3) -> str:
    """The first ``shown`` of :func:`limit_violations`'s lines joined, and how many more.

    A message stays one short line however many joints are out of range; each line names
    its joint from 1, with the joint's name.

    Parameters
    ----------
    violations : sequence of str
        The lines of :func:`limit_violations` (or :meth:`Robot.limit_violations
        <motionstack.robot.Robot.limit_violations>`).
    shown : int, optional
        How many lines to quote (default 3).

    Returns
    -------
    str

    Examples
    --------
    >>> violations_summary(["joint 1 (a) = 4 > max 3.14", "joint 2 (b) = 4 > max 3.14",
    ...                     "joint 5 (e) = -4 < min -3.14", "joint 6 (f) = 4 > max 3.14"])
    'joint 1 (a) = 4 > max 3.14; joint 2 (b) = 4 > max 3.14; joint 5 (e) = -4 < min -3.14; and 1 more joint'
    """
    text = "; ".join(violations[:shown])
    rest = len(violations) - shown
    return text + (f"; and {rest} more joint{'s' if rest > 1 else ''}" if rest > 0 else "")


def sampled_reach(chain: KinematicChain, tool: FloatArray, box: FloatArray, samples: int, seed: int) -> float:
    """Largest base-origin-to-TCP distance (m) over ``samples`` uniform draws in ``box``.

    Parameters
    ----------
    chain : KinematicChain
        The bare chain (robot base frame → flange).
    tool : ndarray, shape (4, 4)
        ``T_flange_tcp``.
    box : ndarray, shape (2, dof)
        Lower and upper sampling bounds per joint, rad or m.
    samples : int
        Number of configurations (deterministic for a given ``seed``).
    seed : int
        Seed of the generator.
    """
    Q = np.random.default_rng(seed).uniform(box[0], box[1], (samples, chain.dof))
    tcp = chain.fk(Q) @ tool
    return float(np.max(np.linalg.norm(tcp[:, :3, 3], axis=1)))


class KinematicsMethods(JointArguments):
    """The kinematics methods of :class:`~motionstack.robot.Robot` (FK, Jacobians, limits)."""

    __slots__ = ()
    _eff: KinematicChain
    _chain: KinematicChain
    _base: FloatArray
    _tool: FloatArray
    _limits: JointLimits
    _task_axes: tuple[int, ...] | None
    _ik_model: IKModel
    joint_names: tuple[str, ...]

    def fk(self, q: ArrayLike) -> FloatArray:
        """Forward kinematics: the TCP pose in the world, ``T_world_tcp``.

        Parameters
        ----------
        q : array_like, shape (dof,) or (N, dof)
            Joint positions, rad (m for prismatic joints). Positions outside the limits
            are allowed (it is just geometry); check them with :meth:`within_limits`.

        Returns
        -------
        ndarray, shape (4, 4) or (N, 4, 4)
            Poses, m.

        Raises
        ------
        InvalidInput
            ``q`` has the wrong shape or is not finite.

        Examples
        --------
        >>> from motionstack.robot import load_robot
        >>> T = load_robot("planar2r").fk([0.0, 0.0])
        >>> T[:3, 3].round(12).tolist()
        [0.8, 0.0, 0.0]
        """
        Q, single = self._q("q", q)
        T = self._eff.fk(Q)
        return T[0] if single else T

    def joint_origins(self, q: ArrayLike) -> FloatArray:
        """The arm as a stick model: each joint's origin, then the TCP, in the world.

        Parameters
        ----------
        q : array_like, shape (dof,) or (N, dof)
            Joint positions, rad (m for prismatic joints).

        Returns
        -------
        ndarray, shape (dof + 1, 3) or (N, dof + 1, 3)
            Points, m; the last is the TCP (``fk(q)[..., :3, 3]``).

        Examples
        --------
        >>> from motionstack.robot import load_robot
        >>> load_robot("planar2r").joint_origins([0.0, 0.0]).round(12).tolist()
        [[0.0, 0.0, 0.0], [0.4, 0.0, 0.0], [0.8, 0.0, 0.0]]
        """
        Q, single = self._q("q", q)
        P = self._eff.joint_origins(Q)
        return P[0] if single else P

    def jacobian(self, q: ArrayLike, *, frame: JacobianFrame = "world") -> FloatArray:
        """Geometric Jacobian of the TCP, rows ``[v; ω]`` (m/s and rad/s per joint rate).

        Parameters
        ----------
        q : array_like, shape (dof,) or (N, dof)
            Joint positions, rad (m for prismatic joints).
        frame : {'world', 'base', 'tool'}
            Coordinates of both the linear and the angular velocity: the world frame, the
            robot's base frame, or the TCP frame. ``v`` is always the velocity of the TCP.

        Returns
        -------
        ndarray, shape (6, dof) or (N, 6, dof)

        Raises
        ------
        InvalidInput
            ``q`` has the wrong shape, or ``frame`` is unknown.

        Examples
        --------
        >>> from motionstack.robot import load_robot
        >>> load_robot("planar2r").jacobian([0.0, 0.0])[1].round(12).tolist()   # ∂y/∂q
        [0.8, 0.4]
        """
        check_choice("frame", frame, JACOBIAN_FRAMES)
        Q, single = self._q("q", q)
        J = jacobian_in_frame(self._eff, self._base, Q, frame)
        return J[0] if single else J

    def _task_jacobian(self, q: ArrayLike, axes: Sequence[str] | str | None) -> tuple[FloatArray, bool]:
        if axes is None:
            if self._task_axes is None:
                raise InvalidInput(
                    f"{self._name} has {self.dof} joints and no task space: pass `axes=` "
                    f"(names from {TASK_AXES}), or build the robot with `task_axes=`"
                )
            idx = self._task_axes
        else:
            idx = axes_indices("axes", axes)
        Q, single = self._q("q", q)
        return jacobian_in_frame(self._eff, self._base, Q, "base")[:, list(idx)], single

    def manipulability(self, q: ArrayLike, *, axes: Sequence[str] | str | None = None) -> FloatArray | float:
        """Yoshikawa's manipulability ``W = √det(J Jᵀ)`` of the task Jacobian.

        Parameters
        ----------
        q : array_like, shape (dof,) or (N, dof)
            Joint positions, rad (m).
        axes : sequence of str or {'pose', 'position', 'orientation'}, optional
            Task-space rows (base frame); default the robot's :attr:`task_axes`.

        Returns
        -------
        float or ndarray, shape (N,)
            Zero at singular configurations. Units mix m and rad as the rows do.

        Notes
        -----
        [ZhaChen, §3.3.1, eq. 8]; for a planar 3R arm W = l1·l2·|sin θ2|.
        """
        J, single = self._task_jacobian(q, axes)
        W = manipulability(J)
        return float(W[0]) if single else W

    def condition_index(self, q: ArrayLike, *, axes: Sequence[str] | str | None = None) -> FloatArray | float:
        """Condition index ``σmin / σmax`` of the task Jacobian, in [0, 1].

        A singularity guard: keep it above ε (e.g. 0.001, [ZhaChen, §3.3.1]; Angeles 1992).
        Same arguments as :meth:`manipulability`; a float for one configuration, else (N,).
        """
        J, single = self._task_jacobian(q, axes)
        ci = condition_index(J)
        return float(ci[0]) if single else ci

    def within_limits(self, q: ArrayLike, *, tol: float = LIMIT_TOL) -> bool | np.ndarray:
        """Whether configurations respect the joint position limits (within ``tol``, rad or m).

        Returns a bool for ``q`` of shape (dof,), an (N,) bool array for (N, dof).
        """
        Q, single = self._q("q", q)
        ok = self._limits.within_position(Q, tol=tol).all(axis=1)
        return bool(ok[0]) if single else ok

    def limit_violations(self, q: ArrayLike) -> list[str]:
        """Human-readable list of the joint-limit violations of one configuration (joints from 1)."""
        Q, _ = self._q("q", q)
        return limit_violations(Q[0], self._limits, self.joint_names)

    def reach(self, *, samples: int = 20_000, seed: int = 0) -> float:
        """Estimated reach: the largest distance (m) from the base origin to the TCP.

        Sampled over ``samples`` configurations drawn uniformly within the joint limits
        (±π, or ±1 m for prismatic joints, where a joint is unlimited); deterministic for
        a given ``seed``. A lower bound of the true reach, typically within 1 %.
        """
        if not isinstance(samples, int) or samples < 1:
            raise InvalidInput(f"`samples` must be a positive integer, got {samples!r}")
        return sampled_reach(self._chain, self._tool, self._ik_model.sample_box, samples, seed)
