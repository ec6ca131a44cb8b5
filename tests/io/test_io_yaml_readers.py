"""Every YAML file reader goes through the one safe loader (issue 22, item 8).

The same hostile text — a duplicate key, a "billion laughs" alias bomb, nesting 40 deep —
is refused by every reader with the same message (after the file's name): the line and
column, and what to do.
"""

from __future__ import annotations

import pytest

from motionstack.batch import read_jobs
from motionstack.errors import InvalidInput
from motionstack.execute.collision_watch import read_run_scene
from motionstack.io import load_io_script, load_limits, load_positions, load_scene, read_samples_ros
from motionstack.io.yaml_loader import (
    MAX_DEPTH,
    load_yaml_document,
    load_yaml_events,
    read_yaml_file,
)
from motionstack.robot import load_robot

READERS = {
    "positions": lambda p: load_positions(p, joint_types=("revolute",) * 6),
    "io-script": load_io_script,
    "limits": lambda p: load_limits(p, 6),
    "jobs": read_jobs,
    "scene": load_scene,
    "run-scene": lambda p: read_run_scene(load_robot("ur5"), p, robot_name="ur5"),
    "ros-samples": read_samples_ros,
    "yaml-file": lambda p: read_yaml_file(p, "knots file"),
}


def _alias_bomb(levels: int = 9, width: int = 9) -> str:
    rows = ["&l0 [" + ", ".join(["lol"] * width) + "]"]
    rows += [f"&l{k} [" + ", ".join([f"*l{k - 1}"] * width) + "]" for k in range(1, levels)]
    return "config: [" + ", ".join(rows) + "]\n"


HOSTILE = {
    "duplicate-key": ("home: [1]\nother: 2\nhome: [3]\n",
                      ", line 3, column 1: duplicate key 'home' (first on line 1); each key may appear once"),
    "alias-bomb": (_alias_bomb(), f", line 1, column {_alias_bomb().index('*l0') + 1}: "
                   "YAML aliases are not allowed (*l0); write the value out"),
    "deep-nesting": ("x: " + "[" * 40 + "]" * 40 + "\n",
                     f", line 1, column {4 + MAX_DEPTH - 1}: nesting is deeper than {MAX_DEPTH} levels; "
                     "flatten the data (no motionstack file needs more)"),
}


def _refusal(read, path) -> str:
    with pytest.raises(InvalidInput) as info:
        read(path)
    text = str(info.value)
    assert "\n" not in text and len(text) < 300, text
    return text


@pytest.mark.parametrize("kind", sorted(HOSTILE))
@pytest.mark.parametrize("reader", sorted(READERS))
def test_every_reader_refuses_the_same_input_the_same_way(reader, kind, tmp_path):
    text, tail = HOSTILE[kind]
    path = tmp_path / "hostile.yaml"
    path.write_text(text, encoding="utf-8")
    message = _refusal(READERS[reader], path)
    assert "hostile.yaml" in message, message
    assert message.endswith(tail), message


@pytest.mark.parametrize("kind", sorted(HOSTILE))
def test_both_ways_in_say_the_same(kind):
    """:func:`load_yaml_document` and the fast :func:`load_yaml_events` give one message."""
    text, tail = HOSTILE[kind]
    messages = []
    for load_ in (load_yaml_document, load_yaml_events):
        with pytest.raises(InvalidInput) as info:
            load_(text, "f")
        messages.append(str(info.value))
    assert messages[0] == messages[1]
    assert messages[0].startswith("f, line ") and messages[0].endswith(tail)
