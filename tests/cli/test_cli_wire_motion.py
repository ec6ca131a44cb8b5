"""`move`, `retime`, `plan`, `mobile plan|track`: --out reads back to the computed motion, --report is
self-contained, --animate has frames, bad paths fail before any work, strict JSON with units."""

from pathlib import Path

import numpy as np
import pytest
from cli_wire import fails_before_work, gif_frames, has_inline_plotly, run, strict
from scipy.interpolate import CubicSpline

from motionstack.dynamics import time_optimal
from motionstack.io import load_scene, read_samples
from motionstack.limits import JointLimits
from motionstack.plan import time_path
from motionstack.robot import load_robot

SCENES = Path(__file__).resolve().parents[2] / "examples" / "scenes"
MOVE = ["move", "--robot", "puma560", "--from", "515.84,-99.05,834.7,-158.46,34.84,179.83",
        "--to", "615,50,735,-158.46,34.84,179.83", "--mm", "--deg", "--speed", "500", "--accel", "4000"]
WAYPOINTS = "q1,q2,q3,q4,q5,q6\n0,0,0,0,0,0\n0.5,-0.4,0.3,0.2,0.1,0\n1.0,-0.8,0.9,0.5,-0.3,0.4\n"
PLAN = ["plan", str(SCENES / "ur5_boxes.yaml"), "--seed", "1", "--time-limit", "20"]


@pytest.fixture
def waypoints(tmp_path):
    p = tmp_path / "wp.csv"
    p.write_text(WAYPOINTS)
    return p


def _retime(wp):
    return ["retime", "--robot", "ur5", "--waypoints", wp, "--grid", "100", "--vmax", "2", "--amax", "8"]


def test_move_report_and_animation(capsys, tmp_path):
    html, gif, csv = tmp_path / "m.html", tmp_path / "m.gif", tmp_path / "m.csv"
    code, out, err = run(capsys, *MOVE, "--report", html, "--animate", gif, "--animate-frames", "3", "--out", csv,
                         "--json")
    assert code == 0, err
    doc = strict(out)
    assert has_inline_plotly(html)
    text = html.read_text()
    assert "puma560: line move" in text and "ms-arm" in text         # the 3-D stick-model view is there
    assert gif_frames(gif) == 3
    table = read_samples(csv)
    assert table.t[-1] == pytest.approx(doc["duration"], abs=1e-9)
    assert np.degrees(table.q[-1]) == pytest.approx([j["end"] for j in doc["joints"]], abs=1e-6)


@pytest.mark.parametrize("ext", ["csv", "npz"])
def test_retime_out_reads_back_to_the_time_optimal_motion(capsys, tmp_path, waypoints, ext):
    path = tmp_path / f"r.{ext}"
    code, out, err = run(capsys, *_retime(waypoints), "--out", path, "--json")
    assert code == 0, err
    doc = strict(out)
    assert doc["units"]["duration"] == "s" and doc["samples_written"] == len(read_samples(path))
    ur5 = load_robot("ur5")
    q = np.loadtxt(waypoints, delimiter=",", skiprows=1)
    ref = time_optimal(CubicSpline(np.linspace(0, 1, 3), q),              # not-a-knot through the waypoints
                       JointLimits(velocity=[2.0] * 6, acceleration=[8.0] * 6, jerk=ur5.limits.jerk,
                                   torque=ur5.limits.torque), robot=ur5, grid=100)
    assert doc["duration"] == pytest.approx(ref.duration, rel=1e-12)
    table = read_samples(path)
    assert ext == "csv" or table.joint_names == tuple(ur5.joint_names)    # a CSV header carries no names
    s = ref.trajectory.sample(table.t)
    np.testing.assert_allclose(table.q, s.q, atol=1e-9)
    np.testing.assert_allclose(table.qd, s.qd, atol=1e-8)
    assert np.max(np.abs(table.qd)) <= 2.0 * (1 + 1e-9)


def test_retime_report_animation_and_robot_options(capsys, tmp_path, waypoints):
    limits = tmp_path / "lim.yaml"
    limits.write_text("velocity: [1, 1, 1, 1, 1, 1]\n")
    html, gif = tmp_path / "r.html", tmp_path / "r.gif"
    code, out, err = run(capsys, "retime", "--robot", "ur5", "--limits", limits, "--waypoints", waypoints,
                         "--grid", "100", "--report", html, "--animate", gif, "--animate-frames", "4", "--json")
    assert code == 0, err
    doc = strict(out)
    assert max(doc["peak_fractions"]["velocity"]) == pytest.approx(1.0, abs=1e-6)   # the file's 1 rad/s binds
    assert has_inline_plotly(html) and "torque" in html.read_text()
    assert gif_frames(gif) == 4


@pytest.mark.parametrize("ext", ["npz", "yaml"])
def test_plan_out_is_the_timed_path(capsys, tmp_path, ext):
    path, wp = tmp_path / f"p.{ext}", tmp_path / "w.csv"
    code, out, err = run(capsys, *PLAN, "--out", path, "--waypoints-out", wp, "--json")
    assert code == 0, err
    doc = strict(out)
    W = np.loadtxt(wp, delimiter=",", skiprows=1)
    np.testing.assert_allclose(W, doc["waypoints"], atol=1e-11)
    ref = time_path(np.array(doc["waypoints"]), robot=load_scene(SCENES / "ur5_boxes.yaml").robot)
    assert doc["duration"] == pytest.approx(ref.duration, rel=1e-12)
    assert doc["knot_times"] == pytest.approx(ref.knot_times.tolist(), rel=1e-12)
    table = read_samples(path, **({"joint_types": ["revolute"] * 6} if ext == "yaml" else {}))
    s = ref.sample(table.t)
    np.testing.assert_allclose(table.q, s.q, atol=1e-9)
    np.testing.assert_allclose(table.q[[0, -1]], W[[0, -1]], atol=1e-9)    # start and goal of the scene
    assert doc["samples_written"] == len(table) and doc["units"]["clearance"].startswith("m")


def test_plan_report_and_animation(capsys, tmp_path):
    html, gif = tmp_path / "p.html", tmp_path / "p.gif"
    code, out, err = run(capsys, *PLAN, "--report", html, "--animate", gif, "--animate-frames", "3")
    assert code == 0, err
    assert has_inline_plotly(html) and "ms-arm" in html.read_text()
    assert gif_frames(gif) == 3


def test_plan_timed_outputs_need_an_arm_scene(capsys, tmp_path):
    out = tmp_path / "t.csv"
    line = fails_before_work(capsys, "plan", SCENES / "narrow_passage.yaml", "--out", out)
    assert "C-space scene" in line and "--waypoints-out" in line and not out.exists()


def test_mobile_reports(capsys, tmp_path):
    html, csv = tmp_path / "mp.html", tmp_path / "mp.csv"
    code, out, err = run(capsys, "mobile", "plan", "--to", "2,1,90", "--deg", "--report", html, "--out", csv, "--json")
    assert code == 0, err
    doc = strict(out)
    assert doc["units"]["duration"] == "s" and has_inline_plotly(html)
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    assert data[-1, :4] == pytest.approx([doc["duration"], 2.0, 1.0, 90.0], abs=1e-6)
    html2 = tmp_path / "mt.html"
    code, out, err = run(capsys, "mobile", "track", "--duration", "2", "--report", html2, "--json")
    assert code == 0, err
    assert strict(out)["units"]["settled_time"].startswith("s") and has_inline_plotly(html2)


@pytest.mark.parametrize("command", ["move", "retime", "plan", "mobile-plan", "mobile-track"])
def test_bad_paths_fail_before_work(capsys, tmp_path, waypoints, command):
    argv = {"move": MOVE, "retime": _retime(waypoints), "plan": PLAN, "mobile-plan": ["mobile", "plan"],
            "mobile-track": ["mobile", "track"]}[command]
    report = tmp_path / "ok.html"
    line = fails_before_work(capsys, *argv, "--plot", tmp_path / "x.xyz", "--report", report)
    assert "xyz" in line and not report.exists()
    line = fails_before_work(capsys, *argv, "--report", tmp_path / "r.txt")
    assert ".html" in line
    if command != "mobile-track":
        line = fails_before_work(capsys, *argv, "--out", tmp_path)
        assert "directory" in line or ".csv" in line
    if command in ("move", "retime", "plan"):
        line = fails_before_work(capsys, *argv, "--animate", tmp_path / "a.png")
        assert ".gif" in line
    assert sorted(p.name for p in tmp_path.iterdir()) == ["wp.csv"]        # nothing written, nothing staged


def test_plan_limits_file_times_the_path(capsys, tmp_path):
    limits = tmp_path / "slow.yaml"
    limits.write_text("velocity: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]\n")
    code, out, err = run(capsys, *PLAN, "--limits", limits, "--json")
    assert code == 0, err
    doc = strict(out)
    ur5 = load_robot("ur5")
    slow = ur5.limits.broadcast(6)
    from motionstack.limits import JointLimits as JL

    lim = JL(velocity=[0.5] * 6, acceleration=slow.acceleration, jerk=slow.jerk)
    assert doc["duration"] == pytest.approx(time_path(np.array(doc["waypoints"]), limits=lim).duration, rel=1e-12)
    code, out, err = run(capsys, *PLAN, "--json")
    assert strict(out)["duration"] < doc["duration"]                     # the robot's own limits are faster


def test_plan_robot_options(capsys, tmp_path):
    code, out, err = run(capsys, *PLAN, "--robot", "puma560", "--json")
    assert code == 0, err
    doc = strict(out)
    ref = time_path(np.array(doc["waypoints"]), robot=load_robot("puma560"))
    assert doc["duration"] == pytest.approx(ref.duration, rel=1e-12)
    line = fails_before_work(capsys, *PLAN, "--robot", "scara")
    assert "4 joints" in line and "6" in line
    line = fails_before_work(capsys, "plan", SCENES / "narrow_passage.yaml", "--robot", "ur5")
    assert "C-space scene" in line
