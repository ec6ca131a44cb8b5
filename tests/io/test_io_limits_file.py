"""The limits file (issue 10 #4): one SI value per joint, any field optional, located one-line errors."""

import time

import numpy as np
import pytest
from test_io_yaml_loader import BOMB_SECONDS, MAX_MESSAGE, alias_bomb

from motionstack.errors import InvalidInput
from motionstack.io import LimitsFile, load_limits

UR5 = """\
velocity:     [3.15, 3.15, 3.15, 3.2, 3.2, 3.2]
acceleration: [8, 8, 8, 12, 12, 12]
jerk:         [8e1, 80, 80, 1.2e2, 120, 120]
torque:       [150, 150, 150, 28, 28, 28]
position_min: [-6.28, -6.28, -3.14, -6.28, -6.28, -6.28]
position_max: [6.28, 6.28, 3.14, 6.28, 6.28, 6.28]
"""


def write(tmp_path, text):
    f = tmp_path / "limits.yaml"
    f.write_text(text, encoding="utf-8")
    return f


def error_of(path, dof=6) -> str:
    with pytest.raises(InvalidInput) as info:
        load_limits(path, dof)
    text = str(info.value)
    assert "\n" not in text and len(text) < MAX_MESSAGE, text
    return text


def test_every_field_is_read_in_si(tmp_path):
    lim = load_limits(write(tmp_path, UR5), 6)
    assert lim.dof == 6
    np.testing.assert_array_equal(lim.velocity, [3.15, 3.15, 3.15, 3.2, 3.2, 3.2])
    np.testing.assert_array_equal(lim.acceleration, [8, 8, 8, 12, 12, 12])
    np.testing.assert_array_equal(lim.jerk, [80, 80, 80, 120, 120, 120])      # 8e1 is a YAML 1.2 float
    np.testing.assert_array_equal(lim.torque, [150, 150, 150, 28, 28, 28])
    np.testing.assert_array_equal(lim.position_min, [-6.28, -6.28, -3.14, -6.28, -6.28, -6.28])
    np.testing.assert_array_equal(lim.position_max, [6.28, 6.28, 3.14, 6.28, 6.28, 6.28])


def test_any_field_is_optional(tmp_path):
    lim = load_limits(write(tmp_path, "acceleration: [5, 6]\n"), 2)
    np.testing.assert_array_equal(lim.acceleration, [5.0, 6.0])
    assert lim.velocity is None and lim.jerk is None and lim.torque is None and lim.position_min is None
    empty = load_limits(write(tmp_path, "# nothing limited\n"), 3)
    assert empty.velocity is None and empty.acceleration is None


@pytest.mark.parametrize(("text", "fragment"), [
    ("velocity: [1, 2, 3]\n", "line 1, column 11: `velocity` needs 6 values (rad/s or m/s), one per joint, got 3"),
    ("velocity: [1, 1, 1, 1, 1, 1]\njerk: [5, 5, 0, 5, 5, 5]\n", "line 2, column 14: `jerk`, joint 3: must be > 0, got 0"),
    ("torque: [1, 1, 1, 1, 1, -2.5]\n", "line 1, column 25: `torque`, joint 6: must be > 0, got -2.5"),
    ("velocity: [1, 1, .nan, 1, 1, 1]\n", "`velocity`, joint 3: must be finite, got nan"),
    ("velocity: [1, 1, 1e400, 1, 1, 1]\n", "`velocity`, joint 3: must be finite, got inf"),
    ("velocity: [1, true, 1, 1, 1, 1]\n", "`velocity`, joint 2: must be a number, got True"),
    ("velocity: [1, '2', 1, 1, 1, 1]\n", "`velocity`, joint 2: must be a number, got '2'"),
    ("velocity: 2\n", "line 1, column 11: `velocity`: must be a list, got 2"),
    ("velocity: []\n", "`velocity`: must not be empty"),
    ("speed: [1, 1, 1, 1, 1, 1]\n", "line 1, column 1: unknown field `speed`; valid fields: position_min, position_max, "
                                    "velocity, acceleration, jerk, torque"),
    ("- 1\n- 2\n", "must be a mapping such as {velocity: [...]"),
    ("position_min: [0, 0, 0, 0, 0, 0]\nposition_max: [1, 1, 0, 1, 1, 1]\n",
     "line 1, column 22: `position_min`, joint 3: must be < `position_max` (0), got 0"),
    ("velocity: [1, 1, 1, 1, 1, 1]\nvelocity: [2, 2, 2, 2, 2, 2]\n", "line 2, column 1: duplicate key 'velocity'"),
])
def test_bad_limits_files_are_located_one_line_errors(tmp_path, text, fragment):
    msg = error_of(write(tmp_path, text))
    assert fragment in msg and "limits file" in msg and "limits.yaml" in msg, msg


def test_hostile_limits_files(tmp_path):
    start = time.perf_counter()
    assert "aliases are not allowed" in error_of(write(tmp_path, alias_bomb()))
    assert time.perf_counter() - start < BOMB_SECONDS
    assert "is a directory" in error_of(tmp_path)
    assert "`dof` must be an integer ≥ 1" in error_of(write(tmp_path, UR5), dof=0)
    assert "x" * 81 not in error_of(write(tmp_path, "velocity: [" + "x" * 10_000 + "]\n"))


def test_the_schema_is_a_pydantic_model():
    assert tuple(LimitsFile.model_fields) == ("position_min", "position_max", "velocity", "acceleration", "jerk", "torque",
                                              "velocity_min", "velocity_max", "acceleration_min", "acceleration_max")
    assert LimitsFile.model_validate({"velocity": [1, 2]}).velocity == [1.0, 2.0]


def test_signed_bounds_are_read(tmp_path):
    lim = load_limits(write(tmp_path, "velocity_min: [-1, -2]\nvelocity_max: [3, 2]\nacceleration_max: [5, 6]\n"
                                      "acceleration_min: [-2.5, -6]\njerk: [50, 60]\n"), 2)
    np.testing.assert_array_equal(lim.velocity_min, [-1.0, -2.0])
    np.testing.assert_array_equal(lim.velocity, [1.0, 2.0])  # the conservative symmetric bound
    np.testing.assert_array_equal(lim.acceleration_min, [-2.5, -6.0])
    assert lim.is_asymmetric


@pytest.mark.parametrize("text, where, message", [
    ("velocity_min: [-1, 0.5]\n", "line 1, column 20", "`velocity_min`, joint 2: must be < 0, got 0.5"),
    ("acceleration_max: [2, -1]\n", "line 1, column 23", "`acceleration_max`, joint 2: must be > 0, got -1"),
    ("velocity_max: [1]\n", "line 1", "`velocity_max` needs 2 values (rad/s or m/s), one per joint, got 1"),
    ("velocity: [1, 1]\nvelocity_max: [2, 2]\n", "line 2", "ambiguous"),
])
def test_invalid_signed_bounds_are_located(tmp_path, text, where, message):
    text_of = error_of(write(tmp_path, text), dof=2)
    assert where in text_of and message in text_of, text_of
