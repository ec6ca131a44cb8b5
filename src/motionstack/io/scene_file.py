"""Scene files (YAML): schema, reading, and errors located by file, line and field.

C-space scene (no robot; joint units)::

    space: {bounds: [[0, 1], [0, 1]]}
    obstacles:
      - box: {min: [0.48, 0.0], max: [0.52, 0.79]}
      - sphere: {center: [0.2, 0.2], radius: 0.05}
      - polygon: [[0.6, 0.1], [0.8, 0.1], [0.7, 0.3]]        # 2-D spaces only
    start: [0.1, 0.5]
    goal: [0.9, 0.5]

Arm scene (m, rad; obstacles in the world frame)::

    robot: ur5                     # or  urdf: FILE  (tip: LINK); paths relative to this file
    link_radius: 0.05              # m, capsules around the links (robots without URDF collision)
    space: {bounds: [[-3.2, 3.2], …]}   # optional: default the joint position range
    margin: 0.01                   # optional required clearance, m
    obstacles:
      - box: {center: [0.4, 0.0, 0.3], size: [0.1, 0.6, 0.6], rpy: [0, 0, 0]}
      - sphere: {center: [0.3, 0.3, 0.5], radius: 0.1}
      - cylinder: {center: [0, 0.5, 0.3], radius: 0.05, length: 0.6, rpy: [0, 0, 0]}
      - mesh: {file: part.stl, pose: [x, y, z, r, p, y], scale: [1, 1, 1]}
    start: {joints: [0, -1.2, 1.2, 0, 1.57, 0]}
    goal: {pose: [0.4, 0.3, 0.4, 0, 3.14159, 0], config: "S E"}   # x, y, z m; ZYZ A, B, C rad

The file is read with the one safe YAML loader (:mod:`motionstack.io.yaml_loader`): aliases, duplicate keys and deep nesting are refused.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import InvalidInput, MotionError, Unreachable
from ..plan import (
    DEFAULT_LINK_RADIUS,
    CBall,
    CBox,
    CPolygon,
    Scene,
    WBox,
    WCylinder,
    WMesh,
    WSphere,
    pose_from_xyz_rpy,
)
from ..quoting import short_repr
from ..robot import ROBOT_NAMES, Robot, load_robot
from ..spatial import position_to_pose
from .text_file import read_text_file
from .yaml_loader import YamlDocument, load_yaml_document

__all__ = ["load_scene", "scene_from_data"]

_TOP = ("name", "space", "robot", "urdf", "tip", "link_radius", "margin", "obstacles", "start", "goal")
_SHAPES_C = ("box", "sphere", "polygon")
_SHAPES_W = ("box", "sphere", "cylinder", "mesh")


class _Locator:
    """Line numbers of the fields of a composed YAML document (1-based)."""

    def __init__(self, origin: str, doc: YamlDocument | None) -> None:
        self.origin = origin
        self.marks = doc.marks if doc is not None else {}

    def line(self, path: tuple[Any, ...]) -> int | None:
        for n in range(len(path), -1, -1):   # the value at `path`, or its nearest located ancestor
            if tuple(path[:n]) in self.marks:
                return self.marks[tuple(path[:n])][0]
        return None

    def fail(self, path: tuple[Any, ...], message: str) -> InvalidInput:
        line = self.line(path)
        where = self.origin + (f", line {line}" if line is not None else "")
        field = "".join(f"[{p}]" if isinstance(p, int) else (f".{p}" if i else str(p)) for i, p in enumerate(path))
        return InvalidInput(f"{where}: `{field}`: {message}" if field else f"{where}: {message}")


def load_scene(path: str | os.PathLike[str]) -> Scene:
    """Read and validate a scene file (see module docstring)."""
    p = Path(os.fspath(path))
    return _from_text(read_text_file(p, "scene file"), origin=str(p), base_dir=p.parent)


def _from_text(text: str, *, origin: str, base_dir: Path) -> Scene:
    doc = load_yaml_document(text, origin)
    return _build(doc.data, _Locator(origin, doc), base_dir)


def scene_from_data(data: Any, *, origin: str = "<scene>", base_dir: Path | None = None) -> Scene:
    """Validate a scene given as the mapping a file holds (no line numbers)."""
    return _build(data, _Locator(origin, None), base_dir or Path.cwd())


def _numbers(loc: _Locator, path: tuple[Any, ...], value: Any, size: int | None = None, *, ndim: int = 1) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise loc.fail(path, f"must be {'a list of numbers' if ndim == 1 else 'a list of lists of numbers'}, got {short_repr(value)}") from None
    if a.ndim != ndim:
        raise loc.fail(path, f"must be {'a list of numbers' if ndim == 1 else 'a list of [x, y] pairs'}, got {short_repr(value)}")
    if not np.all(np.isfinite(a)):
        raise loc.fail(path, f"must be finite numbers, got {short_repr(value)}")
    if size is not None and a.shape[0] != size:
        raise loc.fail(path, f"expected {size} values, got {a.shape[0]}")
    return a


def _mapping(loc: _Locator, path: tuple[Any, ...], value: Any, allowed: tuple[str, ...], required: tuple[str, ...]) -> dict:
    if not isinstance(value, dict):
        raise loc.fail(path, f"must be a mapping with keys {', '.join(allowed)}, got {short_repr(value)}")
    unknown = [k for k in value if k not in allowed]
    if unknown:
        raise loc.fail(path + (unknown[0],), f"unknown key; valid keys: {', '.join(allowed)}")
    missing = [k for k in required if k not in value]
    if missing:
        raise loc.fail(path, f"missing key `{missing[0]}` (required: {', '.join(required)})")
    return value


def _build(data: Any, loc: _Locator, base_dir: Path) -> Scene:
    top = _mapping(loc, (), data, _TOP, ("start", "goal"))
    robot: Robot | None = None
    urdf: Path | None = None
    if "robot" in top and "urdf" in top:
        raise loc.fail(("urdf",), "give `robot` (a built-in name) or `urdf` (a file), not both")
    if "robot" in top:
        name = top["robot"]
        if not isinstance(name, str) or name not in ROBOT_NAMES:
            raise loc.fail(("robot",), f"unknown robot {short_repr(name)}; built-in models: {', '.join(ROBOT_NAMES)}")
        robot = load_robot(name)
    elif "urdf" in top:
        if not isinstance(top["urdf"], str):
            raise loc.fail(("urdf",), f"must be a file name, got {short_repr(top['urdf'])}")
        urdf = (base_dir / top["urdf"]).resolve()
        tip = top.get("tip")
        if tip is not None and not isinstance(tip, str):
            raise loc.fail(("tip",), f"must be a link name, got {short_repr(tip)}")
        try:
            robot = Robot.from_urdf(urdf, tip=tip)
        except MotionError as exc:
            raise loc.fail(("urdf",), str(exc)) from exc
    elif "tip" in top:
        raise loc.fail(("tip",), "`tip` applies to a `urdf` robot")
    for key in ("link_radius", "margin"):
        if key in top and not isinstance(top[key], int | float):
            raise loc.fail((key,), f"must be a number, got {short_repr(top[key])}")

    bounds = None
    if "space" in top:
        space = _mapping(loc, ("space",), top["space"], ("bounds",), ("bounds",))
        bounds = _numbers(loc, ("space", "bounds"), space["bounds"], ndim=2)
        if bounds.shape[1] != 2:
            raise loc.fail(("space", "bounds"), f"must be [[lo, hi], …] (one pair per coordinate), got shape {bounds.shape}")
        if robot is not None and bounds.shape[0] != robot.dof:
            raise loc.fail(("space", "bounds"), f"expected {robot.dof} pairs (one per joint of {robot.name}), got {bounds.shape[0]}")
    elif robot is None:
        raise loc.fail((), "a scene needs `space: {bounds: …}` (C-space) or `robot:`/`urdf:` (arm)")
    dof = robot.dof if robot is not None else bounds.shape[0]

    obstacles_raw = top.get("obstacles", [])
    if obstacles_raw is None:
        obstacles_raw = []
    if not isinstance(obstacles_raw, list):
        raise loc.fail(("obstacles",), f"must be a list of shapes, got {short_repr(obstacles_raw)}")
    obstacles = [_obstacle(loc, k, item, robot is not None, base_dir) for k, item in enumerate(obstacles_raw)]
    start = _endpoint(loc, "start", top["start"], dof, robot)
    goal = _endpoint(loc, "goal", top["goal"], dof, robot, near=start)
    name = str(top.get("name", Path(loc.origin).stem))
    try:
        if robot is None:
            return Scene.cspace(bounds, obstacles, start, goal, margin=float(top.get("margin", 0.0)), name=name)
        return Scene.arm(robot, obstacles, start, goal, bounds=bounds, urdf=urdf, name=name,
                         link_radius=float(top.get("link_radius", DEFAULT_LINK_RADIUS)),
                         margin=float(top.get("margin", 0.0)))
    except InvalidInput as exc:
        field = str(exc).split("`")[1] if "`" in str(exc) else ""
        path = {"start": ("start",), "goal": ("goal",), "bounds": ("space", "bounds")}.get(field.split("[")[0], ())
        raise loc.fail(path, str(exc)) from exc


def _obstacle(loc: _Locator, k: int, item: Any, arm: bool, base_dir: Path) -> Any:
    shapes = _SHAPES_W if arm else _SHAPES_C
    path: tuple[Any, ...] = ("obstacles", k)
    if not isinstance(item, dict) or len(item) != 1:
        raise loc.fail(path, f"must be a one-key mapping — one of {', '.join(shapes)} — got {short_repr(item)}")
    kind, spec = next(iter(item.items()))
    if kind not in shapes:
        what = "an arm scene" if arm else "a C-space scene"
        raise loc.fail(path + (kind,), f"unknown shape in {what}; choose one of: {', '.join(shapes)}")
    path = path + (kind,)
    try:
        if not arm:
            if kind == "box":
                m = _mapping(loc, path, spec, ("min", "max"), ("min", "max"))
                return CBox(_numbers(loc, path + ("min",), m["min"]), _numbers(loc, path + ("max",), m["max"]))
            if kind == "sphere":
                m = _mapping(loc, path, spec, ("center", "radius"), ("center", "radius"))
                return CBall(_numbers(loc, path + ("center",), m["center"]), m["radius"])
            return CPolygon(_numbers(loc, path, spec, ndim=2))
        if kind == "box":
            m = _mapping(loc, path, spec, ("center", "size", "rpy"), ("center", "size"))
            return WBox(pose_from_xyz_rpy("box", _numbers(loc, path + ("center",), m["center"], 3), rpy=m.get("rpy")),
                        _numbers(loc, path + ("size",), m["size"], 3))
        if kind == "sphere":
            m = _mapping(loc, path, spec, ("center", "radius"), ("center", "radius"))
            return WSphere(_numbers(loc, path + ("center",), m["center"], 3), m["radius"])
        if kind == "cylinder":
            m = _mapping(loc, path, spec, ("center", "radius", "length", "rpy"), ("center", "radius", "length"))
            return WCylinder(pose_from_xyz_rpy("cylinder", _numbers(loc, path + ("center",), m["center"], 3), rpy=m.get("rpy")),
                             m["radius"], m["length"])
        m = _mapping(loc, path, spec, ("file", "pose", "scale"), ("file",))
        if not isinstance(m["file"], str):
            raise loc.fail(path + ("file",), f"must be a file name, got {short_repr(m['file'])}")
        pose = _numbers(loc, path + ("pose",), m.get("pose", [0, 0, 0, 0, 0, 0]), 6)
        scale = _numbers(loc, path + ("scale",), m.get("scale", [1, 1, 1]), 3)
        return WMesh(base_dir / m["file"], pose_from_xyz_rpy("mesh", pose[:3], rpy=pose[3:]), scale)
    except InvalidInput as exc:
        if str(exc).startswith(loc.origin):
            raise
        raise loc.fail(path, str(exc)) from exc


def _endpoint(loc: _Locator, label: str, value: Any, dof: int, robot: Robot | None,
              near: np.ndarray | None = None) -> np.ndarray:
    if isinstance(value, list):
        return _numbers(loc, (label,), value, dof)
    if not isinstance(value, dict):
        raise loc.fail((label,), f"must be a list of {dof} values or {{joints: […]}}, got {short_repr(value)}")
    if "joints" in value:
        _mapping(loc, (label,), value, ("joints",), ("joints",))
        return _numbers(loc, (label, "joints"), value["joints"], dof)
    if robot is None:
        raise loc.fail((label,), "a C-space scene takes a list of values or {joints: […]}")
    m = _mapping(loc, (label,), value, ("pose", "config"), ("pose",))
    x = _numbers(loc, (label, "pose"), m["pose"], 6)
    config = m.get("config")
    if config is not None and not isinstance(config, str):
        raise loc.fail((label, "config"), f"must be a configuration string such as 'S E W', got {short_repr(config)}")
    try:
        sols = robot.ik(position_to_pose(x), config=config, near=near)
    except (Unreachable, InvalidInput) as exc:
        raise loc.fail((label, "pose"), str(exc)) from exc
    if len(sols) == 0:
        raise loc.fail((label, "pose"), f"no inverse-kinematics solution within the joint limits of {robot.name}")
    if near is None:
        return np.asarray(sols[0].q, dtype=float)
    dist = [float(np.abs(np.asarray(s.q) - near).sum()) for s in sols]
    return np.asarray(sols[int(np.argmin(dist))].q, dtype=float)
