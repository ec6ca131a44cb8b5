"""Helpers shared by the robot tests (a uniquely named module, not a conftest import)."""

from __future__ import annotations

import importlib.metadata
from pathlib import Path

import numpy as np
import pytest

MODELS_WITH_CLOSED_FORM = ("puma560", "ur5", "planar2r", "planar3r", "scara")


def random_q(robot, n: int, seed: int) -> np.ndarray:
    """n configurations uniformly within the joint limits (seeded)."""
    rng = np.random.default_rng(seed)
    lim = robot.limits
    return rng.uniform(lim.position_min, lim.position_max, (n, robot.dof))


def erd_urdf(relative: str) -> Path:
    """Path of a URDF of the example-robot-data package (a test dependency); skips without it."""
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        pytest.skip("example-robot-data is not installed")
    for f in dist.files or ():
        if str(f).endswith(relative):
            return Path(dist.locate_file(f))
    pytest.skip(f"example-robot-data has no {relative}")
