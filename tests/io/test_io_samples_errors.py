"""Bad sample files: one-line InvalidInput with row and column (issue 11 §1, §2)."""

import json

import numpy as np
import pytest

from motionstack import InvalidInput
from motionstack.io import SampleTable, read_samples, write_samples


def _csv(tmp_path, text, name="s.csv"):
    p = tmp_path / name
    p.write_bytes(text if isinstance(text, bytes) else text.encode())
    return p


def _one_line(exc):
    msg = str(exc.value)
    assert "\n" not in msg and len(msg) < 300, msg
    return msg


@pytest.mark.parametrize("text, pattern", [
    (b"t_s,q1_rad\n0,1\n1,\xe9\n", r"row 3, column 2: not UTF-8 text \(byte 17 is 0xe9\)"),
    ("t_s,q1_rad,speed\n0,1,2\n", r"row 1, column 3: unknown column 'speed'"),
    ("t_s,q1_rad,q1_rad\n0,1,2\n", r"row 1, column 3: column 'q1_rad' appears twice"),
    ("q1_rad\n1\n", r"no time column `t_s`"),
    ("t_s,q2_rad\n0,1\n", r"no position column for joint 1"),
    ("t_s,q1_rad,qd1_rad\n0,1,2\n", r"row 1, column 3: column 'qd1_rad' has the wrong unit suffix"),
    ("t_s,q1_mm,qd1_deg_per_s\n0,1,2\n", r"row 1, column 3: the unit of 'qd1_deg_per_s' says joint 1 is revolute"),
    ("t_s,q1_rad,q2_rad,qd1_rad_per_s\n0,1,2,3\n", r"`qd` columns are given for some joints but not joint 2"),
    ("t_s,q1_rad,x_m,y_m\n0,1,2,3\n", r"the TCP pose needs all of x, y, z, A, B, C; z is missing"),
    ("t_s,q1_rad\n0,1\n1,abc\n", r"row 3, column 2: 'abc' is not a number"),
    ("t_s,q1_rad\n0,1\n1,2,3\n", r"row 3: 3 cells, but the header has 2 columns"),
    ("t_s,q1_rad\n0,1\n1,nan\n", r"row 3, column 2: 'nan' is not a finite number"),
    ("t_s,q1_rad\n0,1\n\n1,2\n", r"row 3 is empty"),
    ("t_s,q1_rad\n0,1\n0,2\n", r"row 3 \(t = 0 s\) does not come after row 2"),
    ("t_s,q1_rad\n", r"has a header but no samples"),
    ("", r"is empty"),
])
def test_bad_csv_is_one_located_line(tmp_path, text, pattern):
    with pytest.raises(InvalidInput, match=pattern) as exc:
        read_samples(_csv(tmp_path, text))
    assert _one_line(exc).startswith("samples file ")


def test_csv_rows_beyond_the_budget_are_refused_before_parsing(tmp_path):
    p = _csv(tmp_path, "t_s,q1_rad\n" + "".join(f"{i},0\n" for i in range(1001)))
    with pytest.raises(InvalidInput, match=r"\(1,001 rows\) would need 1e\+03 samples.*budget of 1,000 samples"):
        read_samples(p, max_samples=1000)
    assert len(read_samples(p, max_samples=1001)) == 1001


def test_missing_file_and_directory(tmp_path):
    with pytest.raises(InvalidInput, match="does not exist"):
        read_samples(tmp_path / "none.csv")
    (tmp_path / "d.csv").mkdir()
    with pytest.raises(InvalidInput, match="is a directory"):
        read_samples(tmp_path / "d.csv")


def _json(tmp_path, doc):
    p = tmp_path / "s.json"
    p.write_text(doc if isinstance(doc, str) else json.dumps(doc))
    return p


@pytest.mark.parametrize("doc, pattern", [
    ('{"columns": {"t_s": [0, NaN], "q1_rad": [0, 1]}}', r"NaN is not a number in strict JSON"),
    ('{"columns": {"t_s": [0, 1], "q1_rad": [0, true]}}', r"key 'q1_rad', sample 2: True is not a number"),
    ('{"columns": {"t_s": [0, 1], "q1_rad": [0]}}', r"key 'q1_rad': 1 values, but `t_s` has 2"),
    ('{"columns": {"t_s": [0], "q1_rad": [0]}, "units": {"t_s": "s", "q1_rad": "deg"}}',
     r"`units` says 'deg' for 'q1_rad', its name says 'rad'"),
    ('{"columns": {"t_s": [0], "q1_rad": [0]}, "joint_types": ["prismatic"]}', r"`joint_types` .* disagree"),
    ('{"columns": {"t_s": [0], "q1_rad": [0]}, "extra": 1}', r"unknown key 'extra'"),
    ('{"columns": ', r"is not valid JSON at line 1"),
])
def test_bad_json(tmp_path, doc, pattern):
    with pytest.raises(InvalidInput, match=pattern) as exc:
        read_samples(_json(tmp_path, doc))
    _one_line(exc)


@pytest.mark.parametrize("body, pattern", [
    ("joint_names: [a]\npoints:\n- positions: [0, 1]\n  time_from_start: {sec: 0, nanosec: 0}\n",
     r"point 1: `positions` needs 1 values"),
    ("joint_names: [a]\npoints:\n- positions: [0]\n  time_from_start: {sec: 0, nanosec: 2000000000}\n",
     r"point 1: `time_from_start` must be"),
    ("joint_names: [a]\npoints:\n- positions: [x]\n  time_from_start: {sec: 0, nanosec: 0}\n",
     r"point 1: `positions` value 1 is not a number: 'x'"),
    ("joint_names: [a]\npoints:\n- positions: [0]\n  speed: [1]\n  time_from_start: {sec: 0, nanosec: 0}\n",
     r"point 1: unknown field 'speed'"),
    ("joint_names: [a]\npoints:\n- positions: [0]\n  time_from_start: {sec: 1, nanosec: 0}\n"
     "- positions: [0]\n  time_from_start: {sec: 1, nanosec: 0}\n", r"point 2 \(t = 1 s\) does not come after point 1"),
    ("joint_names: [a]\npoints: []\n", r"`points` is empty"),
    ("joint_names: [a]\njoint_names: [b]\npoints: []\n", r"duplicate key 'joint_names'"),
])
def test_bad_ros_yaml(tmp_path, body, pattern):
    p = tmp_path / "s.yaml"
    p.write_text(body)
    with pytest.raises(InvalidInput, match=pattern) as exc:
        read_samples(p)
    _one_line(exc)
    assert str(exc.value).count("s.yaml") == 1, str(exc.value)   # the file is named once


def test_npz_with_pickled_objects_or_wrong_shapes(tmp_path):
    np.savez(tmp_path / "o.npz", t_s=np.array([0.0, 1.0]), q1_rad=np.array([object(), 1.0], dtype=object))
    with pytest.raises(InvalidInput, match="allow_pickle|must hold numbers") as exc:
        read_samples(tmp_path / "o.npz")
    _one_line(exc)
    np.savez(tmp_path / "w.npz", t_s=np.array([0.0, 1.0]), q1_rad=np.zeros(3))
    with pytest.raises(InvalidInput, match=r"array 'q1_rad': shape \(3,\), expected \(2,\)"):
        read_samples(tmp_path / "w.npz")
    (tmp_path / "x.npz").write_text("not a zip")
    with pytest.raises(InvalidInput, match="is not a NumPy .npz archive"):
        read_samples(tmp_path / "x.npz")
    write_samples(tmp_path / "big.npz", SampleTable(t=np.arange(50.0), q=np.zeros((50, 1))))
    with pytest.raises(InvalidInput, match="budget of 10 samples"):
        read_samples(tmp_path / "big.npz", max_samples=10)


def test_parquet_errors(tmp_path):
    pa = pytest.importorskip("pyarrow", reason="pyarrow (the `parquet` extra) is not installed")
    import pyarrow.parquet as pq

    pq.write_table(pa.table({"t_s": [0.0, 1.0], "q1_rad": [0.0, None]}), tmp_path / "n.parquet")
    with pytest.raises(InvalidInput, match=r"column 'q1_rad': 1 empty \(null\) cells"):
        read_samples(tmp_path / "n.parquet")
    (tmp_path / "x.parquet").write_text("nope")
    with pytest.raises(InvalidInput, match="is not a Parquet file"):
        read_samples(tmp_path / "x.parquet")
    write_samples(tmp_path / "big.parquet", SampleTable(t=np.arange(50.0), q=np.zeros((50, 1))))
    with pytest.raises(InvalidInput, match="budget of 10 samples"):
        read_samples(tmp_path / "big.parquet", max_samples=10)


def test_unknown_extension_and_misplaced_joint_types(tmp_path):
    with pytest.raises(InvalidInput, match="cannot tell the sample format"):
        read_samples(tmp_path / "a.txt")
    with pytest.raises(InvalidInput, match="`joint_types` applies to ROS YAML files only"):
        read_samples(tmp_path / "a.csv", joint_types=("revolute",))


@pytest.mark.parametrize("body, pattern", [
    ("joint_names: &n [a]\nother: *n\npoints: []\n", r"line 2, column 8: YAML aliases are not allowed \(\*n\)"),
    ("joint_names: !!python/object:os.system [a]\npoints: []\n", r"the tag .* is not supported here"),
    ("joint_names: [a]\npoints:\n- positions: ['0.5']\n  time_from_start: {sec: 0, nanosec: 0}\n",
     r"point 1: `positions` value 1 is not a number: '0.5'"),
    ("joint_names: [a]\npoints:\n- positions: [true]\n  time_from_start: {sec: 0, nanosec: 0}\n",
     r"`positions` value 1 is not a number: 'true'"),
    ("joint_names: [a]\npoints:\n- positions: [0]\n  time_from_start: {sec: 0.5, nanosec: 0}\n",
     r"`time_from_start` must be \{sec: <int>"),
    ("x: " + "[" * 40 + "]" * 40 + "\n", r"nesting is deeper than 16 levels"),
    ("a: [1\n", r"is not valid YAML at line 2"),
    ("a: 1\n---\nb: 2\n", r"more than one YAML document"),
])
def test_ros_yaml_is_read_safely(tmp_path, body, pattern):
    p = tmp_path / "s.yaml"
    p.write_text(body)
    with pytest.raises(InvalidInput, match=pattern) as exc:
        read_samples(p)
    _one_line(exc)


def test_a_large_ros_trajectory_reads_in_bounded_time(tmp_path):
    import time

    n = 5001
    t = np.linspace(0.0, 5.0, n)
    q = np.sin(np.outer(t, np.arange(1, 7)))
    write_samples(tmp_path / "big.yaml", SampleTable(t=t, q=q, qd=q, qdd=q))
    start = time.perf_counter()
    back = read_samples(tmp_path / "big.yaml")
    assert time.perf_counter() - start < 5.0       # ~0.4 s here; the pure-Python tree loader takes ~18 s
    np.testing.assert_allclose(back.q, q, rtol=1e-11, atol=1e-12)
