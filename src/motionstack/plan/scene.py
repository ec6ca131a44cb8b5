"""The planning :class:`Scene`: a configuration space, its obstacles, a start and a goal.

Two kinds of scene share one type:

* a **C-space scene** — a point in a box of joint values (``bounds``) among C-space
  obstacles (:class:`CBox`, :class:`CBall`, 2-D :class:`CPolygon`); distances are in joint
  units;
* an **arm scene** — a :class:`~motionstack.robot.Robot` among workspace solids
  (:class:`WBox`, :class:`WSphere`, :class:`WCylinder`, :class:`WMesh`); its C-space is the
  robot's joint range (or ``bounds``), distances are in metres.

Build one in Python (:meth:`Scene.cspace`, :meth:`Scene.arm`) or read a scene file with
:func:`motionstack.io.load_scene` (the file format is io's, like every other file's).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..robot import Robot
from ..validation import FloatArray, as_float_array, as_scalar, as_vector
from .obstacles import CBall, CBox, CPolygon, WBox, WCylinder, WMesh, WSphere

__all__ = ["DEFAULT_LINK_RADIUS", "Scene"]

#: Radius (m) of the capsules put around the links of a robot without collision geometry.
DEFAULT_LINK_RADIUS = 0.05
_CSPACE = (CBox, CBall, CPolygon)
_WORKSPACE = (WBox, WSphere, WCylinder, WMesh)


def _frozen(a: FloatArray) -> FloatArray:
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, slots=True, kw_only=True, eq=False)
class Scene:
    """A planning problem: C-space bounds, obstacles, start and goal (see module docstring).

    Attributes
    ----------
    bounds : ndarray, shape (dof, 2)
        Lower and upper value of each coordinate (joint units: rad or m).
    obstacles : tuple
        C-space obstacles (no robot) or workspace obstacles (with ``robot``).
    start, goal : ndarray, shape (dof,)
    robot : Robot or None
    urdf : Path or None
        The URDF whose ``<collision>`` geometry the robot carries (None: capsules).
    link_radius : float
        Radius of the link capsules, m (robots without URDF collision geometry).
    margin : float
        Required clearance, (joint units or m): a configuration is free when its distance
        to every obstacle exceeds it.
    name : str
    """

    bounds: FloatArray
    obstacles: tuple[Any, ...]
    start: FloatArray
    goal: FloatArray
    robot: Robot | None = None
    urdf: Path | None = None
    link_radius: float = DEFAULT_LINK_RADIUS
    margin: float = 0.0
    name: str = "scene"

    def __post_init__(self) -> None:
        b = as_float_array("bounds", self.bounds, ndim=2)
        if b.shape[1] != 2 or b.shape[0] < 1:
            raise InvalidInput(f"`bounds` must have shape (dof, 2) — [[lo, hi], …] — got {b.shape}")
        bad = np.flatnonzero(b[:, 1] <= b[:, 0])
        if bad.size:
            i = int(bad[0])
            raise InvalidInput(f"`bounds[{i}]` must have lo < hi, got {b[i].tolist()!r} (coordinate {i + 1})")
        dof = b.shape[0]
        object.__setattr__(self, "bounds", _frozen(b))
        for label in ("start", "goal"):
            q = as_vector(label, getattr(self, label), size=dof)
            out = np.flatnonzero((q < b[:, 0]) | (q > b[:, 1]))
            if out.size:
                i = int(out[0])
                raise InvalidInput(
                    f"`{label}[{i}]` = {float(q[i])!r} lies outside the bounds {b[i].tolist()!r} of coordinate {i + 1}"
                )
            object.__setattr__(self, label, _frozen(q))
        obstacles = tuple(self.obstacles)
        kinds = _WORKSPACE if self.robot is not None else _CSPACE
        for k, ob in enumerate(obstacles):
            if not isinstance(ob, kinds):
                what = "an arm scene takes workspace obstacles (WBox, WSphere, WCylinder, WMesh)" if self.robot is not None \
                    else "a C-space scene takes C-space obstacles (CBox, CBall, CPolygon)"
                raise InvalidInput(f"`obstacles[{k}]` is a {type(ob).__name__}: {what}")
            if self.robot is None and ob.dof != dof:
                raise InvalidInput(
                    f"`obstacles[{k}]` ({type(ob).__name__}) has {ob.dof} coordinates, the space has {dof}"
                )
        object.__setattr__(self, "obstacles", obstacles)
        if self.robot is not None:
            if not isinstance(self.robot, Robot):
                raise InvalidInput(f"`robot` must be a motionstack Robot, got {type(self.robot).__name__}")
            if self.robot.dof != dof:
                raise InvalidInput(f"`bounds` has {dof} rows, the robot {self.robot.name} has {self.robot.dof} joints")
        r = as_scalar("link_radius", self.link_radius)
        if r < 0.0:
            raise InvalidInput(f"`link_radius` must be ≥ 0 m, got {r!r}")
        object.__setattr__(self, "link_radius", r)
        m = as_scalar("margin", self.margin)
        if m < 0.0:
            raise InvalidInput(f"`margin` must be ≥ 0, got {m!r}")
        object.__setattr__(self, "margin", m)
        if self.urdf is not None:
            object.__setattr__(self, "urdf", Path(os.fspath(self.urdf)))

    # --- construction ---------------------------------------------------------------------

    @classmethod
    def cspace(cls, bounds: ArrayLike, obstacles: Sequence[Any], start: ArrayLike, goal: ArrayLike, *,
               margin: float = 0.0, name: str = "cspace") -> Scene:
        """A point in the box ``bounds`` among C-space obstacles.

        Examples
        --------
        >>> from motionstack.plan import CBox, Scene
        >>> s = Scene.cspace([[0, 1], [0, 1]], [CBox([0.4, 0.0], [0.6, 0.7])], [0.1, 0.5], [0.9, 0.5])
        >>> s.dof, s.is_arm
        (2, False)
        """
        return cls(bounds=bounds, obstacles=tuple(obstacles), start=start, goal=goal, margin=margin, name=name)

    @classmethod
    def arm(cls, robot: Robot, obstacles: Sequence[Any], start: ArrayLike, goal: ArrayLike, *,
            bounds: ArrayLike | None = None, link_radius: float = DEFAULT_LINK_RADIUS,
            urdf: str | os.PathLike[str] | None = None, margin: float = 0.0, name: str | None = None) -> Scene:
        """A robot among workspace obstacles; C-space = the joint range unless ``bounds``.

        Raises
        ------
        InvalidInput
            No ``bounds`` and a joint without a position range, or any field invalid.
        """
        if not isinstance(robot, Robot):
            raise InvalidInput(f"`robot` must be a motionstack Robot, got {type(robot).__name__}")
        if bounds is None:
            lim = robot.limits
            if lim.position_min is None or lim.position_max is None:
                raise InvalidInput(
                    f"robot {robot.name} has no joint position range: give `bounds` [[lo, hi], …] per joint"
                )
            bounds = np.column_stack([lim.position_min, lim.position_max])
        return cls(bounds=bounds, obstacles=tuple(obstacles), start=start, goal=goal, robot=robot,
                   urdf=urdf, link_radius=link_radius, margin=margin, name=name or robot.name)

    # --- properties -------------------------------------------------------------------------

    @property
    def dof(self) -> int:
        return int(self.bounds.shape[0])

    @property
    def is_arm(self) -> bool:
        return self.robot is not None

    @property
    def lower(self) -> FloatArray:
        return self.bounds[:, 0]

    @property
    def upper(self) -> FloatArray:
        return self.bounds[:, 1]

    def with_endpoints(self, start: ArrayLike, goal: ArrayLike) -> Scene:
        """The same scene with another start and goal."""
        return Scene(bounds=self.bounds, obstacles=self.obstacles, start=start, goal=goal, robot=self.robot,
                     urdf=self.urdf, link_radius=self.link_radius, margin=self.margin, name=self.name)

    def __repr__(self) -> str:
        kind = f"robot={self.robot.name!r}" if self.robot is not None else "cspace"
        return (f"Scene({self.name!r}, {kind}, dof={self.dof}, obstacles={len(self.obstacles)}, "
                f"start={self.start.tolist()}, goal={self.goal.tolist()})")
