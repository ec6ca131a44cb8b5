"""The bodies a URDF attaches off the arm's chain: tools past the tip, fingers, side branches.

The arm is the chain of joints from the root link to the tip (:func:`.urdf.read_urdf`).
Every other link rides rigidly on a body of that chain once the joints off the chain are
locked: fixed joints, and revolute, continuous or prismatic joints held at a value —
``locked={joint_name: value}``, by default 0 clipped into the joint's range; a ``<mimic>``
joint follows its leader (``multiplier · leader + offset``). Their inertias are merged into
the chain body they ride on, so gravity, inverse and forward dynamics and the mass matrix
are those of the whole robot (the composite rigid body of each chain link), not of the
bare chain.

Not carried: what hangs below a ``floating`` or ``planar`` joint (a free body, e.g. a
simulated object, attached to nothing rigidly), and a massless subtree below a ``<mimic>``
joint that follows a joint of the chain. A subtree *with* mass below such a mimic joint
moves with the arm in a way no rigid body can represent, and is refused.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Callable, Mapping

import numpy as np

from ..errors import InvalidInput
from ..quoting import short_repr

__all__ = ["LockedValues", "attached_bodies"]

#: The value of every joint off the chain, rad or m, by joint name.
LockedValues = Mapping[str, float]

_LIMIT_TOL = 1e-9
_MOVING = ("revolute", "continuous", "prismatic")


def _axis_rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rotation matrix of ``angle`` about the unit ``axis`` (Rodrigues)."""
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + math.sin(angle) * K + (1.0 - math.cos(angle)) * (K @ K)


def _joint_motion(jtype: str, axis: np.ndarray, value: float) -> np.ndarray:
    """The 4×4 motion of a joint at ``value`` (rotation about, or translation along, ``axis``)."""
    T = np.eye(4)
    if jtype == "prismatic":
        T[:3, 3] = axis * value
    else:
        T[:3, :3] = _axis_rotation(axis, value)
    return T


def attached_bodies(
    where: str,
    joints: Mapping[str, tuple[ET.Element, str, str]],
    carried: dict[str, tuple[int, np.ndarray]],
    *,
    locked: LockedValues | None,
    origin: Callable[[str, ET.Element | None], np.ndarray],
    moving_joint: Callable[[str, ET.Element, str], dict],
    has_mass: Callable[[str], bool],
) -> tuple[list[tuple[int, str, np.ndarray]], dict[str, float]]:
    """Every link off the chain with the chain body it rides on and its pose on that body.

    Parameters
    ----------
    where : str
        The file, for messages.
    joints : mapping
        Every joint of the URDF: name → (element, parent link, child link).
    carried : dict
        The chain's links: link → (index of the chain body it rides on, −1 for the fixed
        base; the 4×4 pose of the link in that body's URDF link frame). Extended in place
        with the links found here.
    locked : mapping of str to float, optional
        Values of joints off the chain (rad or m); the others are 0 clipped into their range.
    origin, moving_joint, has_mass : callable
        The URDF element readers of :mod:`.urdf` (``<origin>``; axis and limits; whether a
        link has an ``<inertial>`` with mass).

    Returns
    -------
    bodies : list of (int, str, ndarray)
        (chain body, link name, pose of the link in that body's link frame) per link off
        the chain, parents before children.
    values : dict
        The value every moving joint off the chain is held at.

    Raises
    ------
    InvalidInput
        A ``locked`` name that is not a joint off the chain, a value that is not finite or
        lies outside the joint's range, or a mimic joint that follows a joint of the chain
        and carries mass.
    """
    chain_joints = {name for name, (_, _, child) in joints.items() if child in carried}
    locked = dict(locked or {})
    for name, value in locked.items():
        if name not in joints:
            off = sorted(n for n in joints if n not in chain_joints)
            raise InvalidInput(f"`locked`: {short_repr(name)} is not a joint of {where}; "
                               f"joints off the chain: {', '.join(off) or 'none'}")
        if name in chain_joints:
            raise InvalidInput(f"`locked`: {name!r} is a joint of the arm's chain, not one to lock")
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise InvalidInput(f"`locked[{name!r}]` must be a finite number (rad or m), got {short_repr(value)}")

    children: dict[str, list[str]] = {}
    for name, (_, parent, _) in joints.items():
        children.setdefault(parent, []).append(name)
    info: dict[str, dict] = {}

    def read(name: str) -> dict:
        if name not in info:
            el, _, _ = joints[name]
            jw = f"{where} <joint name={name!r}>"
            jtype = el.get("type")
            if jtype in _MOVING:
                # a joint off the chain may omit <limit>: it is then held anywhere (±2π, as continuous)
                kind = jtype if el.find("limit") is not None else "continuous"
                info[name] = {"type": jtype, **moving_joint(jw, el, kind), "mimic": el.find("mimic")}
            else:
                info[name] = {"type": jtype}   # fixed; floating and planar carry nothing
        return info[name]

    def subtree_mass(link: str) -> bool:
        todo = [link]
        while todo:
            ln = todo.pop()
            if has_mass(ln):
                return True
            todo.extend(joints[n][2] for n in children.get(ln, ()))
        return False

    def follows_chain(name: str) -> str | None:
        """The chain joint a mimic joint follows (through other mimic joints), if any."""
        seen: set[str] = set()
        while name not in seen:
            seen.add(name)
            m = joints[name][0].find("mimic")
            leader = None if m is None else m.get("joint")
            if leader is None or leader not in joints:
                return None
            if leader in chain_joints:
                return leader
            name = leader
        return None

    values: dict[str, float] = {}

    def value_of(name: str, seen: tuple[str, ...] = ()) -> float:
        if name in values:
            return values[name]
        j = read(name)
        if j["type"] not in _MOVING:
            raise InvalidInput(f"`locked`: {name!r} is a {j['type']} joint of {where}; it has no value to hold")
        lo, hi = j["limits"][:2]
        if name in locked:
            v = float(locked[name])
            if not lo - _LIMIT_TOL <= v <= hi + _LIMIT_TOL:
                raise InvalidInput(f"`locked[{name!r}]` = {v:g} lies outside the joint's range [{lo:g}, {hi:g}]")
        elif j["mimic"] is not None:
            leader = j["mimic"].get("joint")
            if leader not in joints:
                raise InvalidInput(f"URDF {where} <joint name={name!r}> <mimic>: unknown joint {short_repr(leader)}")
            if leader in seen:
                raise InvalidInput(f"URDF {where}: the <mimic> joints {', '.join((*seen, name))} form a loop")
            mult = float(j["mimic"].get("multiplier", 1.0))
            offset = float(j["mimic"].get("offset", 0.0))
            v = mult * value_of(leader, (*seen, name)) + offset
        else:
            v = min(max(0.0, lo), hi)
        values[name] = v
        return v

    found: list[tuple[int, str, np.ndarray]] = []
    queue = [link for link in carried]
    while queue:
        parent = queue.pop(0)
        k, T_parent = carried[parent]
        for name in children.get(parent, ()):
            el, _, child = joints[name]
            if child in carried:
                continue
            j = read(name)
            if j["type"] in ("floating", "planar"):
                continue                      # a free body: not carried by the arm
            if j["type"] != "fixed" and name not in locked and (leader := follows_chain(name)) is not None:
                if k >= 0 and subtree_mass(child):
                    raise InvalidInput(f"URDF {where} <joint name={name!r}>: it mimics {leader!r}, a joint "
                                       "of the arm's chain, so the bodies below it do not ride rigidly on the "
                                       "arm; lock it (`locked`) or choose another `tip`")
                continue                      # massless: nothing for the dynamics to carry
            T = T_parent @ origin(f"{where} <joint name={name!r}>", el.find("origin"))
            if j["type"] != "fixed":
                T = T @ _joint_motion(j["type"], j["axis"], value_of(name))
            carried[child] = (k, T)
            found.append((k, child, T))
            queue.append(child)
    for name in locked:
        if name not in values:  # a locked joint below a free (floating) body: still checked against its range
            value_of(name)
    return found, values
