"""Hostile YAML files for every reader: positions, I/O scripts, limits, batch job files,
scenes, ROS trajectories.

Each kind of hostile file (``fuzz_inputs.YAML_KINDS``: alias bombs, deep nesting, duplicate
keys, wrong types, huge numbers, non-UTF-8 bytes, tags, …) is given to each reader, plus a
directory and a missing path in place of the file. Handled well: a result (finite) or a
one-line :class:`~motionstack.MotionError` under 300 characters, within a few seconds.
The memory side runs in a child process capped at 1 GiB of address space.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap

import pytest
from fuzz_harness import api, check_message
from fuzz_inputs import YAML_KINDS
from hypothesis import given, settings
from hypothesis import strategies as st

from motionstack.batch import read_jobs
from motionstack.io import load_io_script, load_limits, load_positions, load_scene, read_samples_ros

READERS = {
    "positions": lambda p: load_positions(p, joint_types=("revolute",) * 6),
    "io": load_io_script,
    "limits": lambda p: load_limits(p, 6),
    "jobs-yaml": read_jobs,
    "scene": load_scene,
    "ros": read_samples_ros,
}
SUFFIX = dict.fromkeys(READERS, ".yaml")


def _file(tmp_path, reader, data: bytes):
    path = tmp_path / f"input{SUFFIX[reader]}"
    path.write_bytes(data)
    return path


# Known defects of a reader's own messages (not of the YAML loader): strict, so a fix shows.
@pytest.mark.parametrize("kind", sorted(YAML_KINDS))
@pytest.mark.parametrize("reader", sorted(READERS))
def test_hostile_yaml_is_a_result_or_one_line_error(reader, kind, tmp_path):
    api(READERS[reader], _file(tmp_path, reader, YAML_KINDS[kind]), check_result=False)


@pytest.mark.parametrize("kind", ["alias-bomb", "alias-bomb-top", "deep-nesting", "duplicate-keys",
                                  "python-tag", "non-utf8"])
@pytest.mark.parametrize("reader", sorted(READERS))
def test_refused_kinds_are_refused(reader, kind, tmp_path):
    """These kinds are never silently accepted (the last duplicate key winning, a bomb expanded)."""
    assert api(READERS[reader], _file(tmp_path, reader, YAML_KINDS[kind]), check_result=False) == "error"


@pytest.mark.parametrize("reader", sorted(READERS))
def test_a_directory_is_said_to_be_a_directory(reader, tmp_path):
    d = tmp_path / f"dir{SUFFIX[reader]}"
    d.mkdir()
    with pytest.raises(Exception) as info:
        READERS[reader](d)
    assert "directory" in check_message(str(info.value))


@pytest.mark.parametrize("reader", sorted(READERS))
def test_a_missing_file_is_one_line(reader, tmp_path):
    assert api(READERS[reader], tmp_path / "missing.yaml", check_result=False) == "error"


def test_case_insensitive_duplicate_position_names_are_refused(tmp_path):
    """``home`` and ``HOME`` are the same PDL2 name: the second is not silently ignored."""
    assert api(READERS["positions"], _file(tmp_path, "positions", YAML_KINDS["case-duplicate"]),
               check_result=False) == "error"


def test_io_value_1_is_not_read_as_on(tmp_path):
    p = _file(tmp_path, "io", b"inputs: {1: [{at: 0.5, value: 1}]}\n")
    assert api(load_io_script, p, check_result=False) == "error"


def test_jobs_json_lines_deep_nesting_is_one_line(tmp_path):
    p = tmp_path / "jobs.jsonl"
    p.write_text('{"id": "a", "command": "ptp", "args": ' + "[" * 100_000 + "]" * 100_000 + "}\n")
    assert api(read_jobs, p, check_result=False) == "error"


def test_jobs_json_lines_duplicate_keys_are_refused(tmp_path):
    p = tmp_path / "jobs.jsonl"
    p.write_text('{"id": "a", "id": "b", "command": "ptp", "args": []}\n')
    assert api(read_jobs, p, check_result=False) == "error"


_YAMLISH = st.text(st.sampled_from(list("[]{}:,-&*!|>'\"# \n\tabx019.eE+") + ["\u00e9", "\x00", "\ufeff"]),
                   max_size=120)


@settings(database=None, max_examples=40)
@given(text=_YAMLISH, reader=st.sampled_from(sorted(READERS)))
def test_random_yaml_soup(tmp_path_factory, text, reader):
    path = tmp_path_factory.mktemp("soup") / "f.yaml"
    path.write_text(text, encoding="utf-8")
    api(READERS[reader], path, check_result=False)


@pytest.mark.slow
@settings(database=None, max_examples=600)
@given(text=_YAMLISH, reader=st.sampled_from(sorted(READERS)))
def test_random_yaml_soup_long(tmp_path_factory, text, reader):
    path = tmp_path_factory.mktemp("soup") / "f.yaml"
    path.write_text(text, encoding="utf-8")
    api(READERS[reader], path, check_result=False)


_CHILD = textwrap.dedent("""
    import json, resource, sys, tempfile, pathlib, time
    resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))
    kinds = json.loads(sys.stdin.read())
    from motionstack.errors import MotionError
    from motionstack.io import load_io_script, load_limits, load_positions, load_scene, read_samples_ros
    from motionstack.batch import read_jobs
    readers = {"positions": lambda p: load_positions(p, joint_types=("revolute",) * 6),
               "io": load_io_script, "limits": lambda p: load_limits(p, 6), "jobs-yaml": read_jobs,
               "scene": load_scene, "ros": read_samples_ros}
    out = {}
    d = pathlib.Path(tempfile.mkdtemp())
    for kind, text in kinds.items():
        p = d / "f.yaml"
        p.write_bytes(text.encode("latin-1"))
        for name, read in readers.items():
            t0 = time.perf_counter()
            try:
                read(p)
                what = "ok"
            except MotionError as exc:
                what = "error" if "\\n" not in str(exc) and len(str(exc)) < 300 else "bad message"
            except BaseException as exc:
                what = type(exc).__name__
            out[f"{name}/{kind}"] = [what, time.perf_counter() - t0]
    print(json.dumps(out))
""")


def test_yaml_bombs_stay_under_one_gib_and_a_few_seconds():
    """Every hostile kind × reader in a child process limited to 1 GiB of address space."""
    kinds = {k: v.decode("latin-1") for k, v in YAML_KINDS.items()}
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", NUMBA_NUM_THREADS="1")
    proc = subprocess.run([sys.executable, "-c", _CHILD], input=json.dumps(kinds), capture_output=True, text=True,
                          timeout=120, env=env)
    assert proc.returncode == 0, proc.stderr[-2000:]
    results = json.loads(proc.stdout.strip().splitlines()[-1])
    bad = {k: v for k, v in results.items()
           if v[0] not in ("ok", "error") or v[1] > 5.0}
    assert not bad, bad
