"""Reading a serial arm from a URDF file.

Supported: ``revolute``, ``continuous`` and ``prismatic`` joints with any axis, ``fixed``
joints (folded into the neighbouring transforms; the inertia of fixed-attached links is
merged into the moving body they ride on), ``<inertial>`` blocks and ``<limit>``. The path
from the root link to the tip link is the arm; the links off that path (tools past the tip,
``<mimic>`` fingers, side branches) ride on the arm with their joints held still, their
inertias merged into the arm's bodies (:mod:`.urdf_attachments`); meshes are never opened.
``continuous`` joints get the range ±2π (:data:`CONTINUOUS_RANGE`;
change it with :meth:`Robot.with_limits`). The parser is our own (ElementTree) so that every malformed element is reported with
its tag and name; pinocchio's own URDF reader gives the same model (tested).
"""

from __future__ import annotations

import fnmatch
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from ..errors import InvalidInput
from ..limits import JointLimits
from .chain import KinematicChain
from .inertia import LinkInertia
from .urdf_attachments import LockedValues, attached_bodies

__all__ = ["CONTINUOUS_RANGE", "TOOL_FRAME_PATTERNS", "UrdfSpec", "bundled_urdf", "read_urdf"]

_MOVING = ("revolute", "continuous", "prismatic")
_SUPPORTED = (*_MOVING, "fixed")
#: Position range (rad, ±) given to URDF ``continuous`` joints: one full turn each way.
CONTINUOUS_RANGE = 2.0 * np.pi


@dataclass(frozen=True, slots=True, eq=False)
class UrdfSpec:
    """What :func:`read_urdf` extracts: name, chain, limits, inertias (None: massless)."""

    name: str
    chain: KinematicChain
    limits: JointLimits
    inertias: tuple[LinkInertia | None, ...] | None
    held: tuple[tuple[str, float], ...] = ()


def bundled_urdf(filename: str) -> Path:
    """Path of a URDF shipped in ``motionstack/robot/data``."""
    path = resources.files("motionstack.robot") / "data" / filename
    if not path.is_file():
        raise InvalidInput(f"no bundled URDF {filename!r} in motionstack/robot/data")
    return Path(str(path))


def _floats(where: str, attr: str, text: str | None, count: int, default: tuple[float, ...] | None) -> np.ndarray:
    if text is None:
        if default is None:
            raise InvalidInput(f"URDF {where}: missing attribute `{attr}`")
        return np.array(default, dtype=float)
    try:
        vals = [float(t) for t in text.split()]
    except ValueError as exc:
        raise InvalidInput(f"URDF {where}: `{attr}` must be {count} numbers, got {text!r}") from exc
    if len(vals) != count or not np.all(np.isfinite(vals)):
        raise InvalidInput(f"URDF {where}: `{attr}` must be {count} finite numbers, got {text!r}")
    return np.array(vals)


def _rpy(rpy: np.ndarray) -> np.ndarray:
    """URDF fixed-axis roll–pitch–yaw: R = Rz(yaw)·Ry(pitch)·Rx(roll)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


def _origin(where: str, elem: ET.Element | None) -> np.ndarray:
    T = np.eye(4)
    if elem is not None:
        T[:3, 3] = _floats(f"{where} <origin>", "xyz", elem.get("xyz"), 3, (0.0, 0.0, 0.0))
        T[:3, :3] = _rpy(_floats(f"{where} <origin>", "rpy", elem.get("rpy"), 3, (0.0, 0.0, 0.0)))
    return T


def _align_z(axis: np.ndarray) -> np.ndarray:
    """A rotation (4×4) taking the z axis onto the unit vector ``axis``."""
    z = np.array([0.0, 0.0, 1.0])
    v = np.cross(z, axis)
    s, c = np.linalg.norm(v), float(z @ axis)
    T = np.eye(4)
    if s < 1e-12:
        T[:3, :3] = np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
        return T
    K = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]]) / s
    ang = np.arctan2(s, c)
    T[:3, :3] = np.eye(3) + np.sin(ang) * K + (1 - np.cos(ang)) * (K @ K)
    return T


def _inertial(link: ET.Element) -> tuple[float, np.ndarray, np.ndarray] | None:
    name = link.get("name")
    where = f"<link name={name!r}> <inertial>"
    el = link.find("inertial")
    if el is None:
        return None
    T = _origin(where, el.find("origin"))
    mass_el = el.find("mass")
    if mass_el is None:
        raise InvalidInput(f"URDF {where}: missing <mass value=...>")
    m = float(_floats(f"{where} <mass>", "value", mass_el.get("value"), 1, None)[0])
    if m < 0:
        raise InvalidInput(f"URDF {where}: <mass value> must be ≥ 0, got {m!r}")
    ie = el.find("inertia")
    if ie is None:
        raise InvalidInput(f"URDF {where}: missing <inertia ixx=... iyy=... izz=...>")
    v = {k: float(_floats(f"{where} <inertia>", k, ie.get(k), 1, (0.0,) if k in ("ixy", "ixz", "iyz") else None)[0])
         for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
    I_local = np.array([[v["ixx"], v["ixy"], v["ixz"]], [v["ixy"], v["iyy"], v["iyz"]], [v["ixz"], v["iyz"], v["izz"]]])
    R = T[:3, :3]
    return m, T[:3, 3], R @ I_local @ R.T


#: Link names taken as the tool flange when ``tip`` is omitted, in order of preference
#: (ROS-Industrial ``tool0`` and ``flange``, Franka ``*_link8``, older ``ee_link``); a
#: pattern that matches several links is skipped. ``fnmatch`` patterns.
TOOL_FRAME_PATTERNS: tuple[str, ...] = ("tool0", "*_tool0", "flange", "*_flange", "*_link8", "ee_link", "*_ee_link")


def _choose_tip(where: str, links: dict[str, ET.Element], children: dict[str, list[str]],
                parent_of: dict[str, str]) -> str:
    """The obvious tool frame of a tree: a :data:`TOOL_FRAME_PATTERNS` link, else the deepest leaf."""
    for pattern in TOOL_FRAME_PATTERNS:
        hits = [ln for ln in links if fnmatch.fnmatchcase(ln, pattern)]
        if len(hits) == 1:
            return hits[0]
    leaves = [ln for ln in links if ln not in children]
    if len(leaves) == 1:
        return leaves[0]

    def depth(ln: str) -> int:
        d = 0
        while ln in parent_of:
            ln, d = parent_of[ln], d + 1
        return d

    depths = {ln: depth(ln) for ln in leaves}
    deepest = [ln for ln in leaves if depths[ln] == max(depths.values())]
    if len(deepest) == 1:
        return deepest[0]
    raise InvalidInput(
        f"URDF {where} is a tree with leaves {leaves!r}: pass `tip=` to choose the flange link "
        f"(no link named like {', '.join(TOOL_FRAME_PATTERNS)} and no single deepest leaf)"
    )


def _moving_joint(where: str, el: ET.Element, jtype: str) -> dict:
    """Axis (unit) and (lower, upper, velocity, effort) of a revolute/continuous/prismatic joint."""
    ax = el.find("axis")
    axis = _floats(f"{where} <axis>", "xyz", None if ax is None else ax.get("xyz"), 3, (1.0, 0.0, 0.0))
    nrm = np.linalg.norm(axis)
    if nrm < 1e-12:
        raise InvalidInput(f"URDF {where} <axis>: `xyz` must be non-zero, got {axis.tolist()!r}")
    lim = el.find("limit")
    if lim is None and jtype != "continuous":
        raise InvalidInput(f"URDF {where}: a {jtype} joint needs <limit lower upper effort velocity>")
    get = (lambda k: None) if lim is None else lim.get
    lo = float(_floats(f"{where} <limit>", "lower", get("lower"), 1, (0.0,))[0])
    hi = float(_floats(f"{where} <limit>", "upper", get("upper"), 1, (0.0,))[0])
    if jtype == "continuous" or (lo == 0.0 and hi == 0.0 and get("lower") is None):
        # JointLimits holds finite ranges: a continuous joint gets one turn each way.
        lo, hi = -CONTINUOUS_RANGE, CONTINUOUS_RANGE
    if not lo < hi:
        raise InvalidInput(f"URDF {where} <limit>: `lower` {lo!r} must be < `upper` {hi!r}")
    return {"axis": axis / nrm,
            "limits": (lo, hi,
                       float(_floats(f"{where} <limit>", "velocity", get("velocity"), 1, (0.0,))[0]),
                       float(_floats(f"{where} <limit>", "effort", get("effort"), 1, (0.0,))[0]))}


def read_urdf(path: str | os.PathLike[str], *, tip: str | None = None,
              locked: LockedValues | None = None) -> UrdfSpec:
    """Parse a URDF file into a :class:`UrdfSpec` (see the module docstring).

    The joints on the chain from the root link to ``tip`` are the arm. Every other link —
    past the tip (flange, gripper, sensors), on fingers or side branches — rides rigidly on
    the chain body it hangs from, with the joints off the chain held still
    (:mod:`.urdf_attachments`): its inertia is part of that body's, so the dynamics are the
    whole robot's. ``<visual>``/``<collision>`` meshes (``package://`` URIs) are never opened.

    Parameters
    ----------
    path : path-like
        The URDF file.
    tip : str, optional
        The flange link. Default: the one link named like :data:`TOOL_FRAME_PATTERNS`
        (``tool0``, ``flange``, ``*_link8``, ``ee_link``, …), else the single deepest leaf.
    locked : mapping of str to float, optional
        Values at which joints off the chain are held, rad or m (default: 0 clipped into
        each joint's range; a ``<mimic>`` joint follows its leader).

    Returns
    -------
    UrdfSpec

    Raises
    ------
    InvalidInput
        Unreadable or malformed file, a chain joint of unsupported type or with
        ``<mimic>``, a tree without an obvious tool frame (the message lists the leaves;
        pass ``tip``), an unknown ``tip``, a malformed element (named in the message), or
        a ``locked`` joint that is unknown, on the chain, or held outside its range.
    """
    p = Path(os.fspath(path))
    try:
        root = ET.parse(p).getroot()
    except FileNotFoundError as exc:
        raise InvalidInput(f"URDF file not found: {str(p)!r}") from exc
    except ET.ParseError as exc:
        line, col = exc.position
        raise InvalidInput(f"URDF {str(p)!r} is not well-formed XML: {exc.msg if hasattr(exc, 'msg') else exc} (line {line}, column {col})") from exc
    if root.tag != "robot":
        raise InvalidInput(f"URDF {str(p)!r}: root element must be <robot>, got <{root.tag}>")
    links = {}
    for el in root.findall("link"):
        name = el.get("name")
        if not name:
            raise InvalidInput("URDF <link>: missing attribute `name`")
        links[name] = el
    # Topology of the whole tree; the joints' contents are read only on the chain.
    joints: dict[str, tuple[ET.Element, str, str]] = {}
    child_of: dict[str, str] = {}
    for el in root.findall("joint"):
        name = el.get("name")
        where = f"<joint name={name!r}>"
        if not name:
            raise InvalidInput("URDF <joint>: missing attribute `name`")
        par, chi = el.find("parent"), el.find("child")
        if par is None or chi is None or not par.get("link") or not chi.get("link"):
            raise InvalidInput(f"URDF {where}: needs <parent link=...> and <child link=...>")
        parent, child = par.get("link"), chi.get("link")
        for ln in (parent, child):
            if ln not in links:
                raise InvalidInput(f"URDF {where}: refers to undefined link {ln!r}")
        if child in child_of:
            raise InvalidInput(f"URDF {where}: link {child!r} already has parent joint {child_of[child]!r}")
        joints[name] = (el, parent, child)
        child_of[child] = name
    roots = [ln for ln in links if ln not in child_of]
    if len(roots) != 1:
        raise InvalidInput(f"URDF {str(p)!r}: expected one root link, found {roots!r}")
    children: dict[str, list[str]] = {}
    for _, parent, child in joints.values():
        children.setdefault(parent, []).append(child)
    parent_of = {child: parent for _, parent, child in joints.values()}
    if tip is None:
        tip = _choose_tip(repr(str(p)), links, children, parent_of)
    if tip not in links:
        raise InvalidInput(f"unknown `tip` link {tip!r}; links: {', '.join(links)}")
    path_joints: list[dict] = []
    ln = tip
    while ln in child_of:
        jname = child_of[ln]
        el, parent, child = joints[jname]
        where = f"<joint name={jname!r}>"
        jtype = el.get("type")
        if jtype not in _SUPPORTED:
            raise InvalidInput(f"URDF {where}: unsupported `type` {jtype!r}; supported: {', '.join(_SUPPORTED)}")
        if el.find("mimic") is not None:
            raise InvalidInput(f"URDF {where}: <mimic> joints are not supported on the chain to `tip` {tip!r}")
        info = {"name": jname, "type": jtype, "parent": parent, "child": child,
                "origin": _origin(where, el.find("origin"))}
        if jtype in _MOVING:
            info.update(_moving_joint(where, el, jtype))
        path_joints.append(info)
        ln = parent
    path_joints.reverse()
    moving = [j for j in path_joints if j["type"] in _MOVING]
    if not moving:
        raise InvalidInput(f"URDF {str(p)!r}: no moving joint between {roots[0]!r} and {tip!r}")

    n = len(moving)
    between = np.empty((n + 1, 4, 4))
    link_frames = np.empty((n, 4, 4))
    inertias_of: list[LinkInertia | None] = [None] * n   # the composite body of each chain link
    acc = np.eye(4)            # from the current body's link frame to the next joint's parent link
    k = -1                     # index of the moving body we are on (−1: the fixed base)
    carried: dict[str, tuple[int, np.ndarray]] = {roots[0]: (-1, np.eye(4))}   # link -> (body, pose on it)
    for j in path_joints:
        T_origin = acc @ j["origin"]
        if j["type"] in _MOVING:
            A = _align_z(j["axis"])
            k += 1
            pre = T_origin @ A
            between[k] = pre if k == 0 else link_frames[k - 1] @ pre
            link_frames[k] = A.T
            acc = np.eye(4)
        else:
            acc = T_origin
        carried[j["child"]] = (k, acc.copy())
    between[n] = link_frames[n - 1] @ acc
    off_chain, held = attached_bodies(repr(str(p)), joints, carried, locked=locked, origin=_origin,
                                      moving_joint=_moving_joint,
                                      has_mass=lambda ln: (_inertial(links[ln]) or (0.0,))[0] > 0.0)
    for body, link, T in [(*carried[j["child"]][:1], j["child"], carried[j["child"]][1]) for j in path_joints] + off_chain:
        inert = _inertial(links[link]) if body >= 0 else None
        if inert is not None and (inert[0] > 0 or np.any(inert[2])):
            part = LinkInertia(mass=inert[0], com=inert[1], inertia=inert[2]).moved(T)
            inertias_of[body] = part if inertias_of[body] is None else inertias_of[body].combined(part)
    # Inertias were collected in the moving body's link frame (acc is relative to it).
    inertias = tuple(inertias_of)
    has_mass = any(li is not None and li.mass > 0 for li in inertias)
    lims = np.array([j["limits"] for j in moving])
    vel = lims[:, 2] if np.all(lims[:, 2] > 0) else None
    eff = lims[:, 3] if np.all(lims[:, 3] > 0) else None
    limits = JointLimits(position_min=lims[:, 0], position_max=lims[:, 1], velocity=vel, torque=eff)
    types = tuple("prismatic" if j["type"] == "prismatic" else "revolute" for j in moving)
    chain = KinematicChain(between, link_frames, types, tuple(j["name"] for j in moving))
    return UrdfSpec(name=root.get("name") or p.stem, chain=chain, limits=limits,
                    inertias=inertias if has_mass else None, held=tuple(sorted(held.items())))
