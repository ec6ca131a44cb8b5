"""Shared scenes for the planning tests."""


import pytest
from plan_scenes import SCENES

from motionstack.io import load_scene
from motionstack.plan import CBox, Scene


@pytest.fixture(scope="session")
def narrow() -> Scene:
    """Benchmark (a): a wall with a 0.02-wide gap at y ∈ [0.79, 0.81]."""
    return load_scene(SCENES / "narrow_passage.yaml")


@pytest.fixture(scope="session")
def closed() -> Scene:
    """The same wall without a gap: start and goal are not connected."""
    return Scene.cspace([[0, 1], [0, 1]], [CBox([0.48, 0.0], [0.52, 1.0])], [0.1, 0.5], [0.9, 0.5])


@pytest.fixture(scope="session")
def hypercube() -> Scene:
    """Benchmark (b): 7-D unit cube, 20 seeded boxes around the diagonal."""
    from motionstack.plan.benchmark_scenes import hypercube_scene

    return hypercube_scene(seed=7)
