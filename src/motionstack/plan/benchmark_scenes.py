"""The three benchmark scenes (``bench/plan.py``, tests, examples).

(a) :func:`narrow_passage_scene` — the unit square, a wall at x ∈ [0.48, 0.52] with a
0.02-wide gap at y ∈ [0.79, 0.81], start (0.1, 0.5), goal (0.9, 0.5);
(b) :func:`hypercube_scene` — the 7-D unit cube with 20 seeded random boxes, start
0.05·1, goal 0.95·1; the boxes are centred near the diagonal so that the straight line
is blocked (re-drawn, seeded, until it is and both ends are free);
(c) :func:`ur5_scene` — a UR5 (capsules of 4 cm) swinging past a post and a ball.
"""

from __future__ import annotations

import numpy as np

from ..robot import load_robot
from .cspace_checker import CSpaceChecker
from .motion import Validity
from .obstacles import CBox, WBox, WSphere, pose_from_xyz_rpy
from .scene import Scene

__all__ = ["hypercube_scene", "narrow_passage_scene", "ur5_scene"]


def narrow_passage_scene() -> Scene:
    """Benchmark (a)."""
    walls = [CBox([0.48, 0.0], [0.52, 0.79]), CBox([0.48, 0.81], [0.52, 1.0])]
    return Scene.cspace([[0, 1], [0, 1]], walls, [0.1, 0.5], [0.9, 0.5], name="narrow_passage")


def hypercube_scene(*, seed: int = 0, count: int = 20, dof: int = 7) -> Scene:
    """Benchmark (b): ``count`` boxes (half-widths 0.08–0.2) centred within 0.15 of the diagonal."""
    rng = np.random.default_rng(seed)
    start, goal = np.full(dof, 0.05), np.full(dof, 0.95)
    while True:
        t = rng.uniform(0.2, 0.8, count)
        centre = t[:, None] + rng.uniform(-0.15, 0.15, (count, dof))
        half = rng.uniform(0.08, 0.2, (count, dof))
        boxes = [CBox(np.clip(c - h, 0.0, 1.0), np.clip(c + h, 0.0, 1.0) + 1e-9) for c, h in zip(centre, half, strict=True)]
        v = Validity(CSpaceChecker(tuple(boxes), dof), np.zeros(dof), np.ones(dof))
        if v.free(np.stack([start, goal])).all() and not v.edge(start, goal).free:
            return Scene.cspace([[0, 1]] * dof, boxes, start, goal, name=f"hypercube{dof}_seed{seed}")


def ur5_scene() -> Scene:
    """Benchmark (c): the built-in UR5 among a post and a ball (the scene of ``ur5_boxes.yaml``)."""
    obstacles = [WBox(pose_from_xyz_rpy("box", [-0.45, 0.0, 0.25]), [0.15, 0.15, 0.5]),
                 WSphere([0.0, 0.6, 0.6], 0.1)]
    start = [0.9, -1.3, 1.6, -1.9, -1.57, 0.0]
    goal = [-0.9, -1.3, 1.6, -1.9, -1.57, 0.0]
    return Scene.arm(load_robot("ur5"), obstacles, start, goal, bounds=np.tile([-np.pi, np.pi], (6, 1)),
                     link_radius=0.04, name="ur5_boxes")
