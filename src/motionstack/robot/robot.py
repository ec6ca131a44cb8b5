"""The :class:`Robot`: one kinematic and dynamic model of a serial arm, built on pinocchio.

This module holds construction and properties. The methods come in three groups, each
with the functions on plain arrays it delegates to: :class:`.kinematics.KinematicsMethods`
(FK, Jacobians, manipulability, limits), :class:`.inverse_kinematics.InverseKinematicsMethods`
(closed-form dispatch, whole-turn fitting, ``ik``/``ik_batch``, and the only calls into
:mod:`.numeric_ik`) and :class:`.dynamics.DynamicsMethods` (pinocchio RNEA/ABA/CRBA).
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Mapping, Sequence
from typing import Any, Literal

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from ..errors import AssumedLimitsWarning, InvalidInput
from ..limits import JointLimits
from ..spatial import as_pose
from ..validation import FloatArray, as_vector, check_choice
from .arguments import frozen
from .assumed_limits import JERK_PER_ACCELERATION, assume_missing_limits, worst_case_inertia
from .chain import KinematicChain
from .closed_form import ClosedFormSolver
from .dh import DH_CONVENTIONS, DHRow, chain_from_dh, parse_rows
from .dynamics import DynamicsMethods
from .ik_model import IKModel
from .inertia import LinkInertia
from .inverse_kinematics import InverseKinematicsMethods
from .kinematics import (
    TASK_AXES,
    KinematicsMethods,
    axes_indices,
    limit_violations,
    violations_summary,
)
from .pinocchio_model import build_pinocchio_model
from .units import joint_units
from .urdf import read_urdf

__all__ = ["Robot"]

_LIMIT_FIELDS = ("position_min", "position_max", "velocity", "acceleration", "jerk", "torque")


class Robot(KinematicsMethods, InverseKinematicsMethods, DynamicsMethods):
    """A serial robot arm: kinematics (vectorised numpy) and dynamics (pinocchio).

    Build one with :meth:`from_dh`, :meth:`from_urdf` or :func:`motionstack.robot.load_robot`
    (a built-in name or a URDF path).
    A robot is immutable: :meth:`with_base`, :meth:`with_tool` and :meth:`with_limits`
    return new robots.

    Frames: ``world`` ← ``$BASE`` ← chain base ← joints ← flange ← ``$TOOL`` ← TCP.
    :meth:`fk` returns ``T_world_tcp``; :meth:`ik` takes it. Units: m, rad, kg, N·m;
    gravity is 9.80665 m/s² along −z of the world (so a rotated ``$BASE`` — a wall or
    ceiling mount — changes the gravity torques, as it should).

    Parameters
    ----------
    chain : KinematicChain
        The arm in normal form (robot base frame → flange).
    name : str
        Model name (used in messages).
    limits : JointLimits, optional
        Joint limits, one value per joint (default: unlimited).
    inertias : sequence of LinkInertia or None, optional
        Inertial parameters per link (in the chain's link frames); needed for dynamics.
    armature : array_like, shape (dof,), optional
        Reflected rotor inertia G²·Jm added to the mass-matrix diagonal, kg·m² (≥ 0).
    base : array_like, shape (4, 4), optional
        ``T_world_base``, m (default identity).
    tool : array_like, shape (4, 4), optional
        ``T_flange_tcp``, m (default identity).
    solver : ClosedFormSolver, optional
        Closed-form inverse kinematics of the arm's family.
    task_axes : sequence of str, optional
        Task-space rows (default all six for dof ≥ 6), see :meth:`manipulability`.
    dh : tuple, optional
        The DH table and convention the chain came from.
    description : str
        One line for listings.
    home : array_like, shape (dof,), optional
        The start ("home", "ready") configuration, rad (m), within the limits. Default:
        zeros, clipped into the position range.
    assumed_limits : sequence of str
        Names of the ``limits`` fields that are assumed defaults, not data (see
        :mod:`.assumed_limits`).

    Raises
    ------
    InvalidInput
        Limits, inertias, armature, base, tool or home of the wrong type, size or value.

    Notes
    -----
    A robot owns one pinocchio ``Data`` workspace for its dynamics and numeric IK, so one
    robot must not be used from several threads at once (make one robot per thread).

    Examples
    --------
    >>> from motionstack.robot import DHRow, Robot
    >>> arm = Robot.from_dh([DHRow(a=0.5), DHRow(a=0.3)], name="two-link")
    >>> arm.dof, float(arm.fk([0.0, 0.0])[0, 3])
    (2, 0.8)
    """

    __slots__ = (
        "_name", "_chain", "_base", "_tool", "_limits", "_inertias", "_armature", "_solver",
        "_task_axes", "_dh", "_description", "_eff", "_model", "_data", "_tcp",
        "_ik_model", "_home", "_home_given", "_assumed", "_payload",
    )

    def __init__(
        self,
        chain: KinematicChain,
        *,
        name: str = "robot",
        limits: JointLimits | None = None,
        inertias: Sequence[LinkInertia | None] | None = None,
        armature: ArrayLike | None = None,
        base: ArrayLike | None = None,
        tool: ArrayLike | None = None,
        solver: ClosedFormSolver | None = None,
        task_axes: Sequence[str] | None = None,
        dh: tuple[tuple[DHRow, ...], str] | None = None,
        description: str = "",
        home: ArrayLike | None = None,
        assumed_limits: Sequence[str] = (),
        payload: LinkInertia | None = None,
    ) -> None:
        if not isinstance(chain, KinematicChain):
            raise InvalidInput(f"`chain` must be a KinematicChain, got {type(chain).__name__}")
        n = chain.dof
        self._name = str(name)
        self._chain = chain
        self._base = frozen(np.eye(4) if base is None else as_pose("base", base))
        self._tool = frozen(np.eye(4) if tool is None else as_pose("tool", tool))
        if limits is None:
            limits = JointLimits()
        if not isinstance(limits, JointLimits):
            raise InvalidInput(f"`limits` must be a JointLimits, got {type(limits).__name__}")
        self._limits = limits.broadcast(n)
        self._inertias = self._check_inertias(inertias, n)
        self._armature = None if armature is None else frozen(as_vector("armature", armature, size=n))
        if self._armature is not None and np.any(self._armature < 0):
            i = int(np.flatnonzero(self._armature < 0)[0])
            raise InvalidInput(f"`armature` of joint {i + 1} ({chain.joint_names[i]}) must be ≥ 0 kg·m², "
                               f"got {float(self._armature[i])!r}")
        self._solver = solver
        if task_axes is None:
            task_axes = TASK_AXES if n >= 6 else None
        self._task_axes = None if task_axes is None else axes_indices("task_axes", task_axes)
        self._dh = dh
        self._description = str(description)
        self._eff = chain.with_ends(self._base, self._tool)
        self._payload = self._check_payload(payload)
        self._model, self._tcp = build_pinocchio_model(self._name, self._eff, self._limits,
                                                       self._carried_inertias(), self._armature)
        self._data = self._model.createData()
        self._ik_model = IKModel.from_robot(self)
        self._home_given = home is not None
        self._home = self._check_home(home)
        assumed = tuple(assumed_limits)
        for f in assumed:
            if f not in _LIMIT_FIELDS or getattr(self._limits, f) is None:
                raise InvalidInput(f"`assumed_limits` names {f!r}, which is not a given JointLimits field")
        self._assumed = assumed

    def _check_home(self, home: ArrayLike | None) -> FloatArray:
        lim = self._limits
        if home is None:
            q = np.zeros(self.dof)
            if lim.position_min is not None:
                q = np.maximum(q, lim.position_min)
            if lim.position_max is not None:
                q = np.minimum(q, lim.position_max)
            return frozen(q)
        q = as_vector("home", home, size=self.dof)
        bad = limit_violations(q, lim, self.joint_names)
        if bad:
            raise InvalidInput(f"`home` of {self._name} is outside the joint limits: {violations_summary(bad)}")
        return frozen(q)

    def _check_payload(self, payload: LinkInertia | None) -> LinkInertia | None:
        if payload is None:
            return None
        if not isinstance(payload, LinkInertia):
            raise InvalidInput(f"`payload` must be a LinkInertia, got {type(payload).__name__}")
        if payload.mass > 0.0 and self._inertias is None:
            raise InvalidInput(f"{self._name} has no inertial model, so a payload's torques cannot be "
                               "computed; give the links' inertias (a URDF with <inertial>, or `inertias=`)")
        return payload

    def _carried_inertias(self) -> tuple[LinkInertia | None, ...] | None:
        """The links' inertias with the payload (held at the TCP) added to the last link's."""
        if self._payload is None or self._payload.mass <= 0.0 or self._inertias is None:
            return self._inertias
        T_link_tcp = np.linalg.inv(self._eff.link_frames[-1]) @ self._eff.between[-1]
        held = self._payload.moved(T_link_tcp)
        last = self._inertias[-1]
        return (*self._inertias[:-1], held if last is None else last.combined(held))

    @staticmethod
    def _check_inertias(inertias: Sequence[LinkInertia | None] | None, n: int) -> tuple[LinkInertia | None, ...] | None:
        if inertias is None:
            return None
        inertias = tuple(inertias)
        if len(inertias) != n:
            raise InvalidInput(
                f"wrong argument size: `inertias` expected {n} entries (one per link), got {len(inertias)}"
            )
        for i, li in enumerate(inertias):
            if li is not None and not isinstance(li, LinkInertia):
                raise InvalidInput(f"`inertias` of link {i + 1} must be a LinkInertia or None, got {li!r}")
        if all(li is None or (li.mass == 0.0 and not np.any(li.inertia)) for li in inertias):
            return None
        return inertias

    # --- construction -------------------------------------------------------------------

    @classmethod
    def from_dh(
        cls,
        rows: Sequence[DHRow | dict[str, Any]],
        *,
        convention: Literal["standard", "modified"] = "standard",
        limits: JointLimits | None = None,
        inertias: Sequence[LinkInertia | None] | None = None,
        armature: ArrayLike | None = None,
        name: str = "robot",
        task_axes: Sequence[str] | None = None,
        closed_form: type[ClosedFormSolver] | None = None,
        description: str = "",
        home: ArrayLike | None = None,
    ) -> Robot:
        """A robot from a Denavit–Hartenberg table.

        Parameters
        ----------
        rows : sequence of DHRow or mapping
            One row per joint (keys ``a`` m, ``alpha`` rad, ``d`` m, ``theta`` rad,
            ``joint`` 'revolute'|'prismatic', ``name``).
        convention : {'standard', 'modified'}
            Standard (distal) or modified (proximal, Craig) DH; see :mod:`.dh`.
        limits : JointLimits, optional
            Joint limits (default: unlimited).
        inertias : sequence of LinkInertia or None, optional
            Inertial parameters per link, in the DH link frame i. Required for dynamics.
        armature : array_like, shape (dof,), optional
            Reflected rotor inertia G²·Jm added to the mass-matrix diagonal, kg·m².
        name : str
            Model name.
        task_axes : sequence of str, optional
            The rows of the Jacobian that make up the robot's task space (names from
            ``('x', 'y', 'z', 'rx', 'ry', 'rz')``, in the base frame); default all six for
            dof ≥ 6. Used by :meth:`manipulability` and :meth:`condition_index`.
        closed_form : ClosedFormSolver subclass, optional
            A solver family from :mod:`motionstack.robot.closed_form` (``Puma``,
            ``UniversalRobot``, ``Scara``, ``PlanarTwoLink``, ``PlanarThreeLink``); its
            ``from_dh`` checks that the table has the structure it needs.
        description : str
            One line for listings.
        home : array_like, shape (dof,), optional
            Start configuration, rad (m); default zeros clipped into the range.

        Returns
        -------
        Robot

        Raises
        ------
        InvalidInput
            A malformed row (the message names the row and field), bad limits or
            inertias, or a table that does not fit ``closed_form``.

        Examples
        --------
        >>> from motionstack.robot import DHRow, PlanarTwoLink, Robot
        >>> arm = Robot.from_dh([DHRow(a=0.4), DHRow(a=0.4)], closed_form=PlanarTwoLink)
        >>> len(arm.ik(arm.fk([0.3, 0.9])))          # elbow up and elbow down
        2
        """
        check_choice("convention", convention, DH_CONVENTIONS)
        table = parse_rows(rows)
        chain = chain_from_dh(table, convention=convention)
        solver = None
        if closed_form is not None:
            if convention != "standard":
                raise InvalidInput("closed-form solvers are defined on standard DH tables; got `convention` 'modified'")
            solver = closed_form.from_dh(table)  # type: ignore[attr-defined]
        return cls(chain, name=name, limits=limits, inertias=inertias, armature=armature,
                   solver=solver, task_axes=task_axes, dh=(table, convention), description=description,
                   home=home)

    @classmethod
    def from_urdf(cls, path: str | os.PathLike[str], *, tip: str | None = None, name: str | None = None,
                  locked: Mapping[str, float] | None = None, task_axes: Sequence[str] | None = None,
                  home: ArrayLike | None = None, assume_limits: bool = True) -> Robot:
        """A robot from a URDF file: the chain of joints from the root link to ``tip``, carrying
        every other body (tools past the tip, fingers, side branches) in its dynamics.

        Parameters
        ----------
        path : path-like
            The URDF file.
        tip : str, optional
            Name of the link that is the flange; default: the single leaf of the tree.
        name : str, optional
            Default: the URDF ``<robot name>``.
        locked : mapping of str to float, optional
            Values, rad or m, at which joints off the chain (grippers, a torso, the other
            arm) are held; by default 0 clipped into each joint's range, and a ``<mimic>``
            joint follows its leader. The bodies they carry ride rigidly on the chain link
            they hang from, so gravity, inverse and forward dynamics and the mass matrix are
            those of the whole robot.
        task_axes : sequence of str, optional
            As in :meth:`from_dh`; default all six for six or more joints, else the first
            ``dof`` axes the joints move (:func:`motionstack.robot.task_space.infer_task_axes`:
            ``x, y`` for a planar 2R arm).
        home : array_like, shape (dof,), optional
            Start configuration, rad (m); default zeros clipped into the URDF ranges.
        assume_limits : bool
            Fill in the acceleration and jerk limits a URDF does not carry by the rules
            of :mod:`motionstack.robot.assumed_limits` (effort / worst-case joint inertia;
            jerk = 10/s × acceleration), with a :class:`~motionstack.errors.AssumedLimitsWarning` saying
            what was assumed; recorded in :attr:`assumed_limits`.

        Returns
        -------
        Robot
            Without closed-form IK (use :meth:`ik_numeric`).

        Raises
        ------
        InvalidInput
            The file cannot be read or parsed, or an element is malformed (the message
            names the element), or the tree is not a serial chain to ``tip``.

        Examples
        --------
        >>> from motionstack.robot import Robot
        >>> from motionstack.robot.urdf import bundled_urdf
        >>> Robot.from_urdf(bundled_urdf("arm7.urdf")).dof
        7
        """
        spec = read_urdf(path, tip=tip, locked=locked)
        robot = cls(spec.chain, name=name or spec.name, limits=spec.limits, inertias=spec.inertias,
                    task_axes=task_axes, description=f"URDF {os.fspath(path)}", home=home)
        if task_axes is None and robot.dof < 6:  # the axes its joints move (robot.task_space)
            from .task_space import infer_task_axes

            robot = robot._replace(task_axes=infer_task_axes(robot))
        return robot._with_assumed_limits() if assume_limits else robot

    def _with_assumed_limits(self) -> Robot:
        """A copy whose missing acceleration/jerk limits are filled in (and warned about)."""
        def inertia() -> FloatArray:
            return worst_case_inertia(self.mass_matrix, self._ik_model.sample_box, self._home)

        limits, fields, notes = assume_missing_limits(self._limits, inertia if self.has_dynamics else None)
        if not fields:
            return self
        warnings.warn(f"{self._name}: assumed joint limits (not in the model): " + "; ".join(notes)
                      + " — give real values with `with_limits` or `--limits FILE`", AssumedLimitsWarning, stacklevel=3)
        return self._replace(limits=limits, assumed_limits=tuple(dict.fromkeys((*self._assumed, *fields))))

    def _replace(self, **changes: Any) -> Robot:
        kw: dict[str, Any] = dict(
            name=self._name, limits=self._limits, inertias=self._inertias, armature=self._armature,
            base=self._base, tool=self._tool, solver=self._solver, task_axes=self.task_axes,
            dh=self._dh, description=self._description,
            home=self._home if self._home_given else None, assumed_limits=self._assumed,
            payload=self._payload,
        )
        kw.update(changes)
        return Robot(self._chain, **kw)

    def with_base(self, T_world_base: ArrayLike) -> Robot:
        """A copy mounted at ``T_world_base`` (the PDL2 ``$BASE``), 4×4, m."""
        return self._replace(base=as_pose("T_world_base", T_world_base))

    def with_tool(self, T_flange_tcp: ArrayLike) -> Robot:
        """A copy with the tool centre point at ``T_flange_tcp`` (the PDL2 ``$TOOL``), 4×4, m.

        The tool is a frame only (no mass); FK, Jacobians and IK refer to its TCP.
        """
        return self._replace(tool=as_pose("T_flange_tcp", T_flange_tcp))

    def with_payload(self, mass: float, *, com: ArrayLike = (0.0, 0.0, 0.0),
                     inertia: ArrayLike | None = None) -> Robot:
        """A copy carrying a payload at its TCP: its dynamics are those of that body appended there.

        Parameters
        ----------
        mass : float
            kg, ≥ 0 (0 removes the payload).
        com : array_like, shape (3,)
            Centre of mass in the TCP frame, m.
        inertia : array_like, shape (3, 3) or (6,), optional
            About the centre of mass, in TCP axes, kg·m² (symmetric positive semi-definite);
            None: a point mass.

        Returns
        -------
        Robot
            Gravity, inverse and forward dynamics, the mass matrix and every torque check
            carry the payload. It stays at the TCP: a later :meth:`with_tool` moves it with
            the TCP (as a controller's tool mass and centre follow its tool frame).

        Raises
        ------
        InvalidInput
            A negative or non-finite mass, a ``com`` that is not three finite values, a
            non-symmetric or non-positive inertia, or a robot without an inertial model.

        Examples
        --------
        >>> from motionstack.robot import load_robot
        >>> arm = load_robot("puma560")
        >>> q = arm.home
        >>> bool(abs(arm.with_payload(5.0).gravity(q)[1]) > abs(arm.gravity(q)[1]))
        True
        """
        body = LinkInertia(mass=mass, com=com, inertia=np.zeros((3, 3)) if inertia is None else inertia)
        return self._replace(payload=body if body.mass > 0.0 else None)

    @property
    def payload(self) -> LinkInertia | None:
        """The payload held at the TCP (:meth:`with_payload`; in the TCP frame), or None."""
        return self._payload

    def with_home(self, q: ArrayLike) -> Robot:
        """A copy whose :attr:`home` is ``q`` (shape (dof,), rad or m, within the limits).

        Raises
        ------
        InvalidInput
            Wrong size, not finite, or outside the joint limits (the joints are named).
        """
        return self._replace(home=q)

    def with_limits(self, limits: JointLimits) -> Robot:
        """A copy whose limits are replaced in the fields ``limits`` gives (others kept).

        Parameters
        ----------
        limits : JointLimits
            For :attr:`dof` joints (or one joint, broadcast); fields left None keep the
            current values. Given fields are no longer :attr:`assumed_limits`; a jerk limit
            that was assumed from the acceleration follows a new acceleration limit. Any
            form of a velocity or acceleration bound (symmetric or signed, e.g.
            ``velocity_min``) replaces every form of it.

        Returns
        -------
        Robot

        Raises
        ------
        InvalidInput
            ``limits`` is not a JointLimits for this robot.
        """
        if not isinstance(limits, JointLimits):
            raise InvalidInput(f"`limits` must be a JointLimits, got {type(limits).__name__}")
        new = limits.broadcast(self.dof)
        given = new.given_fields()  # signed bounds (velocity_min, ...) replace a quantity's every form
        merged = self._limits.updated(**given)
        quantities = {f.removesuffix("_min").removesuffix("_max") if not f.startswith("position") else f for f in given}
        assumed = tuple(f for f in self._assumed if f not in quantities)
        if "jerk" in assumed and "acceleration" in quantities:
            merged = merged.updated(jerk=JERK_PER_ACCELERATION * merged.acceleration)
        return self._replace(limits=merged, assumed_limits=assumed)

    # --- properties ---------------------------------------------------------------------

    @property
    def name(self) -> str:
        """Model name."""
        return self._name

    @property
    def dof(self) -> int:
        """Number of joints."""
        return self._chain.dof

    @property
    def joint_names(self) -> tuple[str, ...]:
        """Joint names, from joint 1 to joint :attr:`dof`."""
        return self._chain.joint_names

    @property
    def joint_types(self) -> tuple[str, ...]:
        """``'revolute'`` or ``'prismatic'`` per joint."""
        return self._chain.joint_types

    @property
    def joint_units(self) -> tuple[str, ...]:
        """SI unit of each joint's position: ``'rad'`` (revolute) or ``'m'`` (prismatic).

        For display in degrees and millimetres see :func:`motionstack.robot.display_scale`.
        """
        return joint_units(self._chain.joint_types)

    @property
    def limits(self) -> JointLimits:
        """The joint limits (rad or m based SI units)."""
        return self._limits

    @property
    def assumed_limits(self) -> tuple[str, ...]:
        """Names of the :attr:`limits` fields that are assumed defaults, e.g. ``('acceleration', 'jerk')``."""
        return self._assumed

    @property
    def home(self) -> FloatArray:
        """The start configuration, shape (dof,), rad (m for prismatic joints), read-only.

        Built-in models document theirs (a ready pose inside the limits, away from
        singularities); other robots default to zeros clipped into the range.
        """
        return self._home

    @property
    def base(self) -> FloatArray:
        """``T_world_base`` (4×4, m, read-only)."""
        return self._base

    @property
    def tool(self) -> FloatArray:
        """``T_flange_tcp`` (4×4, m, read-only)."""
        return self._tool

    @property
    def inertias(self) -> tuple[LinkInertia | None, ...] | None:
        """Inertial parameters per link, or None (no dynamics)."""
        return self._inertias

    @property
    def armature(self) -> FloatArray | None:
        """Reflected rotor inertia per joint, kg·m² (read-only), or None."""
        return self._armature

    @property
    def has_dynamics(self) -> bool:
        """True when inertial parameters were given (dynamics methods need them)."""
        return self._inertias is not None

    @property
    def closed_form(self) -> ClosedFormSolver | None:
        """The closed-form IK solver, or None (use :meth:`ik_numeric`)."""
        return self._solver

    @property
    def task_axes(self) -> tuple[str, ...] | None:
        """Names of the task-space rows of the Jacobian, or None (no task space)."""
        return None if self._task_axes is None else tuple(TASK_AXES[i] for i in self._task_axes)

    @property
    def dh(self) -> tuple[tuple[DHRow, ...], str] | None:
        """The DH table and convention the robot was built from (None for URDF robots)."""
        return self._dh

    @property
    def description(self) -> str:
        """One-line description (source of the model)."""
        return self._description

    @property
    def kinematic_chain(self) -> KinematicChain:
        """The chain world → TCP, with ``$BASE`` before joint 1 and ``$TOOL`` after the flange."""
        return self._eff

    @property
    def tcp_frame_id(self) -> int:
        """Index of the TCP frame (named ``'tcp'``) in :attr:`pinocchio_model`."""
        return self._tcp

    @property
    def pinocchio_model(self) -> pin.Model:
        """A copy of the pinocchio model (world frame, frame ``'tcp'`` at the TCP)."""
        return self._model.copy()

    def __repr__(self) -> str:
        return f"Robot({self._name!r}, dof={self.dof}, joints={self.joint_types})"
