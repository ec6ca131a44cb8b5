"""The shared model of numeric IK: a serial chain, its limits and restart box, as plain arrays.

:class:`IKModel` is what the numeric solvers (:mod:`.numeric_ik`, compiled in
:mod:`.compiled_kinematics`) need of an arm and nothing else: built once from a
:class:`~motionstack.robot.Robot` (its public pinocchio model) or from any pinocchio model,
frozen, and shared by every solve.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from ..errors import InvalidInput
from ..validation import FloatArray
from .chain import KinematicChain

if TYPE_CHECKING:
    from .robot import Robot

__all__ = ["IKModel"]

#: Pinocchio's stand-in for "no limit" (a |bound| this large means unlimited).
_PIN_UNLIMITED = 1e30


def _read_only(a: np.ndarray) -> np.ndarray:
    a = np.ascontiguousarray(a, dtype=float).copy()
    a.setflags(write=False)
    return a


@dataclass(frozen=True, slots=True, eq=False)
class IKModel:
    """What numeric IK needs of a serial arm, as plain arrays (shared by every solve).

    Attributes
    ----------
    between : ndarray, shape (n + 1, 4, 4)
        The chain in normal form (:mod:`.chain`) from the world to the TCP:
        ``T_world_tcp(q) = C[0]·M_1(q_1)·C[1]·…·M_n(q_n)·C[n]`` with ``M_i = Rz(q_i)`` or
        ``Tz(q_i)``. Metres.
    joint_types : tuple of {'revolute', 'prismatic'}
    lower, upper : ndarray, shape (n,)
        Position limits, rad or m (``±inf`` where a joint is unlimited).
    joint_names : tuple of str
    name : str
        The robot's name (for messages).

    Derived: ``revolute`` (n,) bool; the restart box ``sample_low``/``sample_high`` (the
    limits, or one turn — 1 m for prismatic joints — where unlimited); ``mid`` and
    ``inv_range2`` (range centres and 1/half-range², zero where unlimited) for the
    joint-limit objective; ``bounds`` (4, n), the rows ``lower, upper, sample_low,
    sample_high`` as the compiled kernels take them. All arrays are read-only.

    Examples
    --------
    >>> from motionstack.robot import load_robot
    >>> model = IKModel.from_robot(load_robot("ur5"))
    >>> model.dof, model.between.shape
    (6, (7, 4, 4))
    """

    between: FloatArray
    joint_types: tuple[str, ...]
    lower: FloatArray
    upper: FloatArray
    joint_names: tuple[str, ...] = ()
    name: str = "robot"
    revolute: np.ndarray = field(init=False)
    sample_low: FloatArray = field(init=False)
    sample_high: FloatArray = field(init=False)
    mid: FloatArray = field(init=False)
    inv_range2: FloatArray = field(init=False)
    bounds: FloatArray = field(init=False)

    def __post_init__(self) -> None:
        n = len(self.joint_types)
        names = self.joint_names or tuple(f"joint{i + 1}" for i in range(n))
        between = _read_only(self.between)
        if between.shape != (n + 1, 4, 4) or not np.all(np.isfinite(between)):
            raise InvalidInput(f"IKModel: `between` must be {n + 1} finite 4×4 transforms for {n} joints, "
                               f"got shape {between.shape}")
        lo = np.asarray(self.lower, float).reshape(-1)
        hi = np.asarray(self.upper, float).reshape(-1)
        if lo.shape != (n,) or hi.shape != (n,) or len(names) != n:
            raise InvalidInput(f"IKModel: `lower`, `upper` and `joint_names` need {n} entries, got "
                               f"{lo.shape}, {hi.shape} and {len(names)}")
        bad = np.isnan(lo) | np.isnan(hi) | (lo > hi)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise InvalidInput(f"IKModel: joint {i + 1} ({names[i]}) limits [{lo[i]}, {hi[i]}] are not an interval")
        chain = KinematicChain(between, np.broadcast_to(np.eye(4), (n, 4, 4)).copy(),
                               tuple(self.joint_types), names)   # validates the joint types
        finite = np.isfinite(lo) & np.isfinite(hi)
        span = np.where(chain.revolute, np.pi, 1.0)
        s_lo = np.where(np.isfinite(lo), lo, np.where(np.isfinite(hi), hi - 2 * span, -span))
        s_hi = np.where(np.isfinite(hi), hi, s_lo + 2 * span)
        lo_f, hi_f = np.where(finite, lo, 0.0), np.where(finite, hi, 1.0)
        with np.errstate(divide="ignore"):
            inv_range2 = np.where(finite & (hi_f > lo_f), 4.0 / (hi_f - lo_f) ** 2, 0.0)
        for key, value in (("between", between), ("joint_names", names),
                           ("revolute", np.array(chain.revolute)), ("lower", lo), ("upper", hi),
                           ("sample_low", s_lo), ("sample_high", s_hi),
                           ("mid", np.where(finite, (lo_f + hi_f) / 2.0, 0.0)), ("inv_range2", inv_range2),
                           ("bounds", np.stack([lo, hi, s_lo, s_hi]))):
            if isinstance(value, np.ndarray):
                value = np.ascontiguousarray(value)
                value.setflags(write=False)
            object.__setattr__(self, key, value)

    @property
    def dof(self) -> int:
        """Number of joints."""
        return len(self.joint_types)

    @property
    def sample_box(self) -> FloatArray:
        """``[sample_low, sample_high]``, shape (2, n): where restarts are drawn."""
        return np.stack([self.sample_low, self.sample_high])

    @property
    def chain(self) -> KinematicChain:
        """The numpy :class:`KinematicChain` of the same kinematics (the reference)."""
        n = self.dof
        return KinematicChain(self.between, np.broadcast_to(np.eye(4), (n, 4, 4)).copy(),
                              self.joint_types, self.joint_names)

    @classmethod
    def from_robot(cls, robot: Robot) -> IKModel:
        """The model of a :class:`~motionstack.robot.Robot` (its TCP, ``$BASE`` and ``$TOOL``)."""
        return cls.from_pinocchio(robot.pinocchio_model, "tcp", name=robot.name)

    @classmethod
    def from_pinocchio(cls, model: pin.Model, frame: str, *, name: str | None = None) -> IKModel:
        """The serial chain from the world to ``frame`` of a pinocchio model.

        Joints off that chain are ignored (the model's configuration is then longer than
        the IK model's). Revolute and prismatic joints about any fixed axis are brought to
        the normal form (a joint about axis ``a`` is ``P·Rz(q)·Pᵀ`` with ``P·e_z = a``);
        limits of magnitude ≥ 1e30 (pinocchio's "none") count as unlimited.

        Raises
        ------
        InvalidInput
            ``frame`` is not in the model, or a joint on the chain is not a one-degree-of-
            freedom revolute or prismatic joint (e.g. continuous ``RUBZ`` or a free flyer).
        """
        if not model.existFrame(frame):
            raise InvalidInput(f"`frame` {frame!r} is not a frame of pinocchio model {model.name!r}")
        f = model.frames[model.getFrameId(frame)]
        chain_joints = []
        j = int(f.parentJoint)
        while j > 0:
            chain_joints.append(j)
            j = int(model.parents[j])
        chain_joints.reverse()
        between = [np.eye(4) for _ in range(len(chain_joints) + 1)]
        types, lo, hi = [], [], []
        q0 = pin.neutral(model)
        for k, jid in enumerate(chain_joints):
            jm = model.joints[jid]
            kind = jm.shortname()
            axis, prismatic = None, False
            if jm.nq == 1 and jm.nv == 1:
                jd = jm.createData()
                jm.calc(jd, q0)
                S = np.asarray(jd.S, float).reshape(6)       # motion subspace [v; ω]
                v, w = np.linalg.norm(S[:3]), np.linalg.norm(S[3:])
                if w == 0.0 and v > 0.0:
                    axis, prismatic = S[:3] / v, True
                elif v == 0.0 and w > 0.0:
                    axis = S[3:] / w
            if axis is None:
                raise InvalidInput(f"joint {k + 1} ({model.names[jid]}) of the chain to {frame!r} is a "
                                   f"{kind}; numeric IK needs 1-DOF revolute or prismatic joints")
            types.append("prismatic" if prismatic else "revolute")
            between[k] = between[k] @ model.jointPlacements[jid].homogeneous
            if not (axis[0] == 0.0 and axis[1] == 0.0 and axis[2] > 0.0):
                P = np.eye(4)
                P[:3, :3] = _frame_with_z(axis)
                between[k] = between[k] @ P
                between[k + 1] = P.T @ between[k + 1]
            lo.append(float(model.lowerPositionLimit[jm.idx_q]))
            hi.append(float(model.upperPositionLimit[jm.idx_q]))
        between[-1] = between[-1] @ f.placement.homogeneous
        lo_a, hi_a = np.array(lo), np.array(hi)
        lo_a[lo_a <= -_PIN_UNLIMITED] = -np.inf
        hi_a[hi_a >= _PIN_UNLIMITED] = np.inf
        return cls(np.array(between), tuple(types), lo_a, hi_a,
                   tuple(model.names[j] for j in chain_joints), name or model.name)


def _frame_with_z(axis: np.ndarray) -> np.ndarray:
    """A rotation whose third column is the unit vector along ``axis``."""
    a = axis / np.linalg.norm(axis)
    t = np.array([0.0, 0.0, 1.0]) if abs(a[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    x = np.cross(t, a)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(a, x), a])
