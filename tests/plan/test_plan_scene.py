"""Scenes from Python and YAML; every error names the file, line and field."""

import numpy as np
import pytest

from motionstack.errors import InvalidInput
from motionstack.io import load_scene
from motionstack.plan import CBox, CPolygon, Scene, WBox, WCylinder, WSphere


def _write(tmp_path, text, name="scene.yaml"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_issue_cspace_example(tmp_path):
    p = _write(tmp_path, """\
space: {bounds: [[0, 1], [0, 1]]}
obstacles:
  - box: {min: [0.48, 0.0], max: [0.52, 0.79]}
  - box: {min: [0.48, 0.81], max: [0.52, 1.0]}
  - polygon: [[0.1, 0.1], [0.2, 0.1], [0.15, 0.2]]
start: [0.1, 0.5]
goal: [0.9, 0.5]
""")
    s = load_scene(p)
    assert s.dof == 2 and not s.is_arm
    assert isinstance(s.obstacles[0], CBox) and isinstance(s.obstacles[2], CPolygon)
    np.testing.assert_allclose(s.obstacles[1].upper, [0.52, 1.0])


def test_issue_arm_example_with_pose_goal(tmp_path):
    p = _write(tmp_path, """\
robot: ur5
obstacles:
  - box: {center: [0.4, 0.0, 0.3], size: [0.1, 0.6, 0.6], rpy: [0, 0, 0.3]}
  - sphere: {center: [0.3, 0.3, 0.5], radius: 0.1}
  - cylinder: {center: [0.0, 0.5, 0.3], radius: 0.05, length: 0.6}
start: {joints: [0, -1.2, 1.2, 0, 1.57, 0]}
goal: {pose: [0.3, -0.3, 0.4, 0, 3.14159, 0]}
""")
    s = load_scene(p)
    assert s.robot.name == "ur5" and s.dof == 6
    assert isinstance(s.obstacles[0], WBox) and isinstance(s.obstacles[1], WSphere) and isinstance(s.obstacles[2], WCylinder)
    np.testing.assert_allclose(s.robot.fk(s.goal)[:3, 3], [0.3, -0.3, 0.4], atol=1e-9)
    assert s.obstacles[0].pose[0, 1] == pytest.approx(-np.sin(0.3))


@pytest.mark.parametrize("text,fragment", [
    ("space: {bounds: [[0, 1], [0, 1]]}\nstart: [0.1, 0.5]\n", "missing key `goal`"),
    ("space: {bounds: [[0, 1], [0, 1]]}\nstart: [0.1, 0.5]\ngoal: [0.9, 0.5]\ncolour: red\n", "line 4: `colour`: unknown key"),
    ("space: {bounds: [[0, 1], [0, 1]]}\nobstacles:\n  - box: {min: [0.5, 0.5], max: [0.4, 0.9]}\nstart: [0.1, 0.5]\ngoal: [0.9, 0.5]\n",
     "line 3: `obstacles[0].box`: `box.max[0]` must be > `box.min[0]`"),
    ("space: {bounds: [[0, 1], [0, 1]]}\nobstacles:\n  - cone: {r: 1}\nstart: [0.1, 0.5]\ngoal: [0.9, 0.5]\n",
     "`obstacles[0].cone`: unknown shape"),
    ("space: {bounds: [[0, 1], [0, 1]]}\nstart: [0.1, 0.5, 3]\ngoal: [0.9, 0.5]\n", "`start`: expected 2 values, got 3"),
    ("space: {bounds: [[0, 1], [0, 1]]}\nstart: [0.1, 1.5]\ngoal: [0.9, 0.5]\n", "`start[1]` = 1.5 lies outside"),
    ("space: {bounds: [[0, 1], [0, 1]]}\nstart: [0.1, 0.5]\ngoal: [0.9, 0.5]\ngoal: [0.9, 0.4]\n", "line 4, column 1: duplicate key 'goal' (first on line 3)"),
    ("robot: r2d2\nstart: [0]\ngoal: [0]\n", "unknown robot 'r2d2'"),
    ("start: [0]\ngoal: [0]\n", "needs `space"),
    ("space: {bounds: [[0, 1], [0, 1]]\n", "not valid YAML"),
    ("robot: ur5\nobstacles:\n  - sphere: {center: [0, 0], radius: 0.1}\nstart: {joints: [0, 0, 0, 0, 0, 0]}\ngoal: {joints: [0, 0, 0, 0, 0, 1]}\n",
     "line 3: `obstacles[0].sphere.center`: expected 3 values"),
    ("robot: ur5\nobstacles:\n  - mesh: {file: nothere.stl}\nstart: {joints: [0, 0, 0, 0, 0, 0]}\ngoal: {joints: [0, 0, 0, 0, 0, 1]}\n",
     "does not exist"),
])
def test_located_errors(tmp_path, text, fragment):
    p = _write(tmp_path, text)
    with pytest.raises(InvalidInput, match=None) as info:
        load_scene(p)
    assert fragment in str(info.value), str(info.value)
    assert str(p) in str(info.value)


def test_python_constructor_checks():
    with pytest.raises(InvalidInput, match="coordinates, the space has 2"):
        Scene.cspace([[0, 1], [0, 1]], [CBox([0, 0, 0], [1, 1, 1])], [0, 0], [1, 1])
    with pytest.raises(InvalidInput, match="workspace obstacles"):
        from motionstack.robot import load_robot
        Scene.arm(load_robot("planar2r"), [CBox([0, 0], [1, 1])], [0, 0], [1, 1])
    with pytest.raises(InvalidInput, match=r"`bounds\[0\]` must have lo < hi"):
        Scene.cspace([[1, 0]], [], [0.5], [0.5])
    with pytest.raises(InvalidInput, match="zero area"):
        CPolygon([[0, 0], [1, 1], [2, 2]])
