"""`polish path` and `optimize`: --out is the executed motion, --points-out the points, outputs checked
first, strict JSON with units."""

import numpy as np
import pytest
from cli_wire import fails_before_work, gif_frames, has_inline_plotly, run, strict

from motionstack.io import read_samples
from motionstack.robot import load_robot
from motionstack.spatial import pose_to_position

PATH = ["polish", "path", "--robot", "puma560", "--part-frame", "0,0,0.1,0,0,0", "--tool-frame", "0.55,0,0.3,0,3.0,0",
        "--feed", "0.02"]


@pytest.fixture
def points(tmp_path):
    p = tmp_path / "p.csv"
    p.write_text("x,y,z\n0,0,0\n0.01,0,0\n0.02,0.005,0\n")
    return p


@pytest.mark.parametrize("ext", ["npz", "json"])
def test_polish_path_out_is_the_executed_motion(capsys, tmp_path, points, ext):
    out, pts = tmp_path / f"m.{ext}", tmp_path / "pts.csv"
    code, text, err = run(capsys, *PATH, "--points", points, "--out", out, "--points-out", pts, "--json")
    assert code == 0, err
    doc = strict(text)
    assert doc["units"]["points"].startswith("X, Y, Z m") and doc["units"]["duration"] == "s"
    table = read_samples(out)
    assert table.t[-1] == pytest.approx(doc["duration"], abs=1e-9)
    # the TCP columns are the FK of the joints, and the motion starts and ends on the first and last point
    puma = load_robot("puma560")
    np.testing.assert_allclose(table.tcp[:, :3], pose_to_position(puma.fk(table.q))[:, :3], atol=1e-9)
    P = np.loadtxt(pts, delimiter=",", skiprows=1)
    np.testing.assert_allclose(P, doc["points"], atol=1e-8)
    np.testing.assert_allclose(table.tcp[[0, -1], :3], P[[0, -1], :3], atol=1e-6)


def test_polish_path_outputs_fail_before_work(capsys, tmp_path, points):
    line = fails_before_work(capsys, *PATH, "--points", points, "--out", tmp_path / "m.txt")
    assert ".csv" in line
    line = fails_before_work(capsys, *PATH, "--points", points, "--out", points)
    assert "sample format" in line or "also an input" in line
    line = fails_before_work(capsys, *PATH, "--points", points, "--points-out", points)
    assert "also an input" in line
    line = fails_before_work(capsys, *PATH, "--points", points, "--out", tmp_path / "m.csv", "--no-execute")
    assert "--no-execute" in line
    assert sorted(p.name for p in tmp_path.iterdir()) == ["p.csv"]


def test_optimize_json_is_strict_with_units(capsys, tmp_path):
    code, text, err = run(capsys, "optimize", "planar3r-example", "--starts", "1", "--json")
    assert code == 0, err
    doc = strict(text)
    assert doc["objective"] < doc["baseline"] and doc["units"]["solve_time"] == "s"
    assert doc["units"]["end_residuals"] == "m" and max(abs(v) for v in doc["end_residuals"].values()) < 1e-9
    line = fails_before_work(capsys, "optimize", "planar3r-example", "--plot", tmp_path / "f.xyz")
    assert "xyz" in line


def test_polish_path_report_and_animation(capsys, tmp_path, points):
    html, gif = tmp_path / "p.html", tmp_path / "p.gif"
    code, _, err = run(capsys, *PATH, "--points", points, "--report", html, "--animate", gif, "--animate-frames", "3")
    assert code == 0, err
    assert has_inline_plotly(html) and gif_frames(gif) == 3
