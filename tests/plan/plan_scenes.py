"""The planning tests' shared scene folder and clearance measure (imported by name, not
through ``conftest``, whose module name every test folder shares)."""

from pathlib import Path

import numpy as np

from motionstack.plan import Problem, Scene, dense_min_distance

SCENES = Path(__file__).resolve().parents[2] / "examples" / "scenes"


def dense_clearance(scene: Scene, path: np.ndarray, step: float) -> float:
    """The smallest distance to the obstacles along ``path``, sampled every ``step``."""
    return dense_min_distance(Problem(scene, seed=0, time_limit=1.0).validity, path, step)
