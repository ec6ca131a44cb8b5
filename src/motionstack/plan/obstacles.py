"""Obstacle specifications: C-space shapes (boxes, balls, polygons) and workspace solids.

C-space obstacles live in the configuration space itself (a point robot in a box of
joint values, units of the joints); workspace obstacles are solids in the world frame of
an arm (m, rad) checked against the robot's collision geometry with coal.

Every spec is a frozen dataclass validated on construction; the error names the field.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike
from scipy.spatial.transform import Rotation

from ..errors import InvalidInput
from ..validation import FloatArray, as_float_array, as_positive_scalar, as_vector

__all__ = [
    "CBall",
    "CBox",
    "CPolygon",
    "CSpaceObstacle",
    "WorkspaceObstacle",
    "WBox",
    "WCylinder",
    "WMesh",
    "WSphere",
    "pose_from_xyz_rpy",
]


def _frozen(a: FloatArray) -> FloatArray:
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


def pose_from_xyz_rpy(name: str, xyz: ArrayLike, *, rpy: ArrayLike | None = None) -> FloatArray:
    """A 4×4 pose from a position (m) and roll-pitch-yaw (rad, URDF: R = Rz(y)·Ry(p)·Rx(r)).

    ``name`` is the obstacle's name in messages (``box.center``, ``box.rpy``); no ``rpy``:
    no rotation.
    """
    T = np.eye(4)
    T[:3, 3] = as_vector(f"{name}.center", xyz, size=3)
    if rpy is not None:
        T[:3, :3] = Rotation.from_euler("xyz", as_vector(f"{name}.rpy", rpy, size=3)).as_matrix()
    return T


# --- configuration space ------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class CBox:
    """An axis-aligned box in C-space, ``lower ≤ q ≤ upper`` (joint units)."""

    lower: FloatArray
    upper: FloatArray

    def __post_init__(self) -> None:
        lo = as_vector("box.min", self.lower)
        hi = as_vector("box.max", self.upper, size=lo.shape[0])
        bad = np.flatnonzero(hi <= lo)
        if bad.size:
            i = int(bad[0])
            raise InvalidInput(f"`box.max[{i}]` must be > `box.min[{i}]`, got {float(hi[i])!r} ≤ {float(lo[i])!r}")
        object.__setattr__(self, "lower", _frozen(lo))
        object.__setattr__(self, "upper", _frozen(hi))

    @property
    def dof(self) -> int:
        return int(self.lower.shape[0])


@dataclass(frozen=True, slots=True, eq=False)
class CBall:
    """A ball in C-space, ``|q − center| ≤ radius`` (joint units)."""

    center: FloatArray
    radius: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "center", _frozen(as_vector("sphere.center", self.center)))
        object.__setattr__(self, "radius", as_positive_scalar("sphere.radius", self.radius))

    @property
    def dof(self) -> int:
        return int(self.center.shape[0])


@dataclass(frozen=True, slots=True, eq=False)
class CPolygon:
    """A simple polygon in a 2-D C-space (vertices in order, either orientation)."""

    vertices: FloatArray

    def __post_init__(self) -> None:
        v = as_float_array("polygon", self.vertices, ndim=2)
        if v.shape[1] != 2 or v.shape[0] < 3:
            raise InvalidInput(f"`polygon` needs at least 3 vertices [x, y], got shape {v.shape}")
        area = 0.5 * float(np.sum(v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1]))
        if abs(area) < 1e-15:
            raise InvalidInput(f"`polygon` has zero area (collinear vertices): {v.tolist()!r}")
        object.__setattr__(self, "vertices", _frozen(v))

    @property
    def dof(self) -> int:
        return 2


CSpaceObstacle = CBox | CBall | CPolygon


# --- workspace ----------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class WBox:
    """A box in the world: ``pose`` (4×4, its centre and axes) and edge lengths ``size`` (m)."""

    pose: FloatArray
    size: FloatArray

    def __post_init__(self) -> None:
        object.__setattr__(self, "pose", _frozen(_pose("box.pose", self.pose)))
        object.__setattr__(self, "size", _frozen(_positive3("box.size", self.size)))


@dataclass(frozen=True, slots=True, eq=False)
class WSphere:
    """A sphere in the world: ``center`` (m) and ``radius`` (m)."""

    center: FloatArray
    radius: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "center", _frozen(as_vector("sphere.center", self.center, size=3)))
        object.__setattr__(self, "radius", as_positive_scalar("sphere.radius", self.radius))

    @property
    def pose(self) -> FloatArray:
        T = np.eye(4)
        T[:3, 3] = self.center
        return T


@dataclass(frozen=True, slots=True, eq=False)
class WCylinder:
    """A cylinder in the world: ``pose`` (axis = local z, centred), ``radius``, ``length`` (m)."""

    pose: FloatArray
    radius: float
    length: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "pose", _frozen(_pose("cylinder.pose", self.pose)))
        object.__setattr__(self, "radius", as_positive_scalar("cylinder.radius", self.radius))
        object.__setattr__(self, "length", as_positive_scalar("cylinder.length", self.length))


@dataclass(frozen=True, slots=True, eq=False)
class WMesh:
    """A triangle mesh (STL, OBJ, DAE… as coal's loader reads them) at ``pose``, scaled."""

    file: Path
    pose: FloatArray
    scale: FloatArray = field(default_factory=lambda: np.ones(3))

    def __post_init__(self) -> None:
        path = Path(os.fspath(self.file))
        if not path.is_file():
            raise InvalidInput(f"`mesh.file` {str(path)!r} does not exist — hint: paths are relative to the scene file")
        object.__setattr__(self, "file", path)
        object.__setattr__(self, "pose", _frozen(_pose("mesh.pose", self.pose)))
        object.__setattr__(self, "scale", _frozen(_positive3("mesh.scale", self.scale)))


WorkspaceObstacle = WBox | WSphere | WCylinder | WMesh


def _pose(name: str, T: ArrayLike) -> FloatArray:
    M = as_float_array(name, T)
    if M.shape != (4, 4):
        raise InvalidInput(f"`{name}` must be a 4×4 pose, got shape {M.shape}")
    R = M[:3, :3]
    if not (np.allclose(R.T @ R, np.eye(3), atol=1e-9) and np.linalg.det(R) > 0):
        raise InvalidInput(f"`{name}` has a rotation block that is not a rotation matrix")
    return M


def _positive3(name: str, v: ArrayLike) -> FloatArray:
    a = as_vector(name, v, size=3)
    bad = np.flatnonzero(a <= 0.0)
    if bad.size:
        i = int(bad[0])
        raise InvalidInput(f"`{name}[{i}]` must be > 0 m, got {float(a[i])!r}")
    return a
