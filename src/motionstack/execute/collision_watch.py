"""A scene beside a run: every controller sample checked for collision.

``run --scene FILE`` / ``run_program(..., scene=…)``: the obstacles of a
:class:`~motionstack.plan.Scene` are checked against the robot at every 1 ms sample of
the run, chunk by chunk as the run streams, with the plan package's checker
(:func:`motionstack.plan.make_checker`: coal distances between the robot's collision
bodies — URDF collision geometry or capsules around the links — and the workspace
obstacles; exact geometry for a C-space scene, whose obstacles are forbidden regions of
joint values). The first sample whose distance is at most the scene's ``margin`` (0:
touching or penetrating) is a :class:`~motionstack.ProgramError` at the program line of
the motion then active, naming the time, the robot body and the obstacle.

Every sample is decided, none is skipped: for an arm scene the distances are computed at
every :data:`ANCHOR_STRIDE`-th sample (the anchors), and a sample between anchors is free
when the largest displacement of any robot point since its anchor — the checker's
``motion_bound``, a Lipschitz bound of the bodies' positions in ``q`` — is smaller than
the anchor's distance minus the margin; any sample not certified that way gets its exact
distance. The result is the same as computing every sample's distance, at a fraction of
the coal queries where the robot stays clear of the obstacles.

An arm scene must be for the run's robot (same name and joints); the obstacles are then
checked against the run's robot model itself. A scene file that names no robot is for the
run's robot (:func:`read_run_scene`).
"""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import InvalidInput, ProgramError
from ..io import load_scene, read_yaml_file, scene_from_data
from ..plan import Scene, make_checker
from ..program import SourceRef
from ..robot import Robot
from ..validation import FloatArray
from .timeline import Segment, TimelineSamples
from .verification import locate

__all__ = ["ANCHOR_STRIDE", "CHECK_BLOCK", "CollisionWatch", "read_run_scene"]

#: Samples per distance query (a contact early in a chunk stops the check there).
CHECK_BLOCK = 2000
#: For an arm scene, the distances are computed exactly at every ``ANCHOR_STRIDE``-th sample;
#: a sample in between is certified free when the checker's motion bound of its displacement
#: from the anchor stays below the anchor's clearance, and computed exactly otherwise.
ANCHOR_STRIDE = 8


def _same_robot(a: Robot, b: Robot) -> bool:
    return a.name == b.name and tuple(a.joint_names) == tuple(b.joint_names)


def read_run_scene(robot: Robot, path: str | os.PathLike[str], *, robot_name: str | None = None,
                   urdf: str | os.PathLike[str] | None = None, tip: str | None = None) -> Scene:
    """The scene file ``path`` for a run on ``robot`` (see :func:`motionstack.io.load_scene`).

    A file that names no robot (no ``robot:``, ``urdf:`` or ``space:``) is for the run's
    robot: the built-in ``robot_name`` or the ``urdf`` (and ``tip``) it was loaded from;
    ``start`` and ``goal``, which a run does not use, default to the robot's home.

    Raises
    ------
    InvalidInput
        An unreadable or invalid file (named, with the field), or neither ``robot_name``
        nor ``urdf`` for a file that names no robot.
    """
    p = Path(path)
    data = read_yaml_file(p, "scene file").data
    if not isinstance(data, dict):
        return load_scene(p)  # the file's own error, located
    if any(k in data for k in ("robot", "urdf", "space")) and "start" in data and "goal" in data:
        return load_scene(p)
    data = dict(data)
    if not any(k in data for k in ("robot", "urdf", "space")):
        if urdf is not None:
            data["urdf"] = str(Path(urdf).resolve())
            if tip is not None:
                data["tip"] = tip
        elif robot_name is not None:
            data["robot"] = robot_name
        else:
            raise InvalidInput(f"scene file {str(p)!r} names no robot: give `robot:` or `urdf:` in it")
    home = np.asarray(robot.home, dtype=float).tolist()
    data.setdefault("start", {"joints": home})
    data.setdefault("goal", {"joints": home})
    return scene_from_data(data, origin=str(p), base_dir=p.parent)


def _obstacle_text(k: int, ob: Any) -> str:
    kind = type(ob).__name__.lstrip("CW").lower()
    where = ""
    pose = getattr(ob, "pose", None)
    centre = getattr(ob, "center", None)
    if pose is not None:
        centre = np.asarray(pose)[:3, 3]
    if centre is not None:
        where = f" at {np.round(np.asarray(centre, dtype=float), 4).tolist()}"
    return f"obstacle {k + 1} ({kind}{where})"


class CollisionWatch:
    """Checks controller samples against a scene's obstacles; raises at the first contact.

    Parameters
    ----------
    robot : Robot
        The run's robot.
    scene : Scene or path-like
        An arm scene for ``robot`` (the same model) or a C-space scene with ``robot.dof``
        coordinates; a path is read with :func:`motionstack.io.load_scene`.

    Raises
    ------
    InvalidInput
        Not a scene, a scene for another robot, or a C-space scene of another dimension.
    """

    def __init__(self, robot: Robot, scene: Any) -> None:
        if isinstance(scene, str | os.PathLike):
            scene = load_scene(scene)
        if not isinstance(scene, Scene):
            raise InvalidInput(f"`scene` must be a motionstack.plan.Scene or a scene file, got {type(scene).__name__}")
        if scene.is_arm:
            if not _same_robot(scene.robot, robot):
                raise InvalidInput(
                    f"the scene {scene.name!r} is for {scene.robot.name} ({scene.robot.dof} joints), the run's robot is "
                    f"{robot.name} ({robot.dof} joints) — give the run's robot in the scene, or none")
            scene = Scene.arm(robot, scene.obstacles, scene.start, scene.goal, bounds=scene.bounds, urdf=scene.urdf,
                              link_radius=scene.link_radius, margin=scene.margin, name=scene.name)
        elif scene.dof != robot.dof:
            raise InvalidInput(f"the C-space scene {scene.name!r} has {scene.dof} coordinates, {robot.name} has "
                               f"{robot.dof} joints")
        self.scene = scene
        self.checker = make_checker(scene)
        self.margin = float(scene.margin)
        self.checked = 0   # samples decided
        self.queries = 0   # configurations whose distances were computed
        # arm scenes: certify the samples between anchors with the checker's motion bound
        # (motionstack.plan.Checker); a C-space point's exact distance is cheaper than that
        self._bound = self.checker.motion_bound if scene.is_arm else None

    def __repr__(self) -> str:
        return (f"CollisionWatch({self.scene.name!r}, {len(self.scene.obstacles)} obstacle(s), "
                f"{self.checked} samples checked, {self.queries} distance queries)")

    def _distances(self, Q: FloatArray) -> FloatArray:
        self.queries += Q.shape[0]
        return np.asarray(self.checker.distances(Q), dtype=float).min(axis=1)

    def _block(self, Q: FloatArray) -> FloatArray:
        """Each sample's clearance, or ``+inf`` where it is certified free (module docstring)."""
        if self._bound is None or Q.shape[0] <= ANCHOR_STRIDE:
            return self._distances(Q)
        anchors = np.arange(0, Q.shape[0], ANCHOR_STRIDE)
        D = np.asarray(self.checker.distances(Q[anchors]), dtype=float)   # (anchors, bodies)
        self.queries += anchors.shape[0]
        k = np.arange(Q.shape[0]) // ANCHOR_STRIDE
        slack = D[k] - np.asarray(self._bound(Q - Q[anchors][k]), dtype=float)
        out = np.full(Q.shape[0], np.inf)
        out[anchors] = D.min(axis=1)
        doubt = np.flatnonzero(~(slack > self.margin).all(axis=1))
        doubt = doubt[doubt % ANCHOR_STRIDE != 0]
        if doubt.size:
            out[doubt] = self._distances(Q[doubt])
        return out

    def check(self, timeline: TimelineSamples, segments: list[Segment], fallback: SourceRef | None) -> None:
        """Check every sample of ``timeline``; raise at the first contact, located in the program.

        Raises
        ------
        ProgramError
            With the time, the robot body, the obstacle and the distance (m or joint units).
        """
        Q = timeline.samples.q
        for a in range(0, Q.shape[0], CHECK_BLOCK):
            worst = self._block(Q[a:a + CHECK_BLOCK])
            hit = np.flatnonzero(worst <= self.margin)
            if hit.size:
                i = a + int(hit[0])
                raise self._contact(Q[i], float(timeline.samples.t[i]), int(timeline.active[i]), segments, fallback)
            self.checked += worst.shape[0]

    def _contact(self, q: FloatArray, t: float, active: int, segments: list[Segment],
                 fallback: SourceRef | None) -> ProgramError:
        """The located error for a contact at ``q``: which body touches which obstacle."""
        best = (np.inf, 0, 0)
        for k, ob in enumerate(self.scene.obstacles):  # one obstacle at a time: which one is touched
            d = np.asarray(make_checker(replace(self.scene, obstacles=(ob,))).distances(q[None, :]), dtype=float)[0]
            b = int(np.argmin(d))
            if d[b] < best[0]:
                best = (float(d[b]), b, k)
        dist, b, k = best
        names = self.checker.body_names
        body = f"robot body {names[b]!r}" if self.scene.is_arm and names else "the configuration"
        unit = "m" if self.scene.is_arm else "(joint units)"
        if self.scene.is_arm:
            amount = f"penetration {-dist * 1e3:.4g} mm" if dist < 0 else f"distance {dist * 1e3:.4g} mm"
        else:
            amount = f"penetration {-dist:.4g} {unit}" if dist < 0 else f"distance {dist:.4g} {unit}"
        margin = f", margin {self.margin:g} {'m' if self.scene.is_arm else ''}".rstrip() if self.margin > 0 else ""
        message = (f"collision at t = {t:.4g} s: {body} touches {_obstacle_text(k, self.scene.obstacles[k])} of the "
                   f"scene {self.scene.name!r} ({amount}{margin})")
        return locate(message, t, active, segments, fallback)
