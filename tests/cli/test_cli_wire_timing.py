"""`profile`, `ptp`, `interpolate`: --out in every format reads back to the computed motion, paths checked first, strict JSON."""

import numpy as np
import pytest
from cli_wire import fails_before_work, gif_frames, has_inline_plotly, run, strict

from motionstack.io import read_samples
from motionstack.joint import interpolate, point_to_point
from motionstack.limits import JointLimits
from motionstack.robot import load_robot

PTP = ["ptp", "--q0", "0,0,0", "--q1", "90,-45,30", "--vmax", "90,60,120", "--amax", "300", "--jmax", "3000", "--deg"]


@pytest.mark.parametrize("ext", ["csv", "npz", "json", "yaml"])
def test_ptp_out_reads_back_to_the_motion(capsys, tmp_path, ext):
    path = tmp_path / f"m.{ext}"
    code, out, err = run(capsys, *PTP, "--out", path, "--json")
    assert code == 0, err
    doc = strict(out)
    table = read_samples(path)
    ref = point_to_point(np.radians([0, 0, 0]), np.radians([90, -45, 30]), law="double_s",
                         limits=JointLimits(velocity=np.radians([90, 60, 120]), acceleration=np.radians([300] * 3),
                                            jerk=np.radians([3000] * 3)))
    assert table.t[-1] == pytest.approx(doc["duration"], abs=1e-12) == pytest.approx(ref.duration, rel=1e-12)
    assert np.diff(table.t)[:-1] == pytest.approx(1e-3)
    s = ref.sample(table.t)
    tol = 1e-9 if ext in ("npz", "json") else 1e-8        # CSV/ROS keep 12 significant digits
    np.testing.assert_allclose(table.q, s.q, atol=tol)
    np.testing.assert_allclose(table.qd, s.qd, atol=tol * 10)
    np.testing.assert_allclose(table.qdd, s.qdd, atol=tol * 100)
    assert np.degrees(np.max(np.abs(table.qd), axis=0)) == pytest.approx(doc["peak"]["velocity"], rel=1e-3)


def test_ptp_csv_header_carries_the_units_of_a_robot(capsys, tmp_path):
    path = tmp_path / "scara.csv"
    code, out, err = run(capsys, "ptp", "--robot", "scara", "--q0", "0,0,100,0", "--q1", "30,20,150,40",
                         "--deg", "--mm", "--out", path, "--json")
    assert code == 0, err
    header = path.read_text().splitlines()[0].split(",")
    assert header[:5] == ["t_s", "q1_deg", "q2_deg", "q3_mm", "q4_deg"] and "qd3_mm_per_s" in header
    doc = strict(out)
    assert [j["unit"] for j in doc["joints"]] == ["deg", "deg", "mm", "deg"]
    assert doc["units"]["peak"]["velocity"] == ["deg/s", "deg/s", "mm/s", "deg/s"]
    table = read_samples(path)
    assert table.joint_types == tuple(load_robot("scara").joint_types)
    assert table.q[-1] == pytest.approx([np.radians(30), np.radians(20), 0.150, np.radians(40)], abs=1e-9)
    assert header[-6:] == ["x_mm", "y_mm", "z_mm", "A_deg", "B_deg", "C_deg"]     # the TCP pose of each sample
    np.testing.assert_allclose(table.tcp[:, :3], load_robot("scara").fk(table.q)[:, :3, 3], atol=1e-9)
    # the robot's limits timed the move (no --vmax/--amax given) and hold
    assert max(max(v for v in doc["peak_fractions"][n] if v is not None) for n in ("velocity", "acceleration")) \
        == pytest.approx(1.0, abs=1e-9)


def test_ptp_json_numbers_joints_from_one_and_is_strict(capsys):
    code, out, _ = run(capsys, "ptp", "--q0", "0,0", "--q1", "1,-2", "--vmax", "2,1", "--amax", "5", "--json")
    assert code == 0
    doc = strict(out)
    assert doc["binding_joint"] == 2 and [j["joint"] for j in doc["joints"]] == [1, 2]
    assert doc["peak_fractions"]["jerk"] == [None, None]          # no jerk limit: undefined, not NaN
    assert doc["units"]["duration"] == "s" and doc["units"]["peak"]["acceleration"] == ["rad/s²", "rad/s²"]
    code, out, _ = run(capsys, "ptp", "--q0", "0,0", "--q1", "1,-2", "--duration", "3", "--json")
    doc = strict(out)
    assert doc["binding"] == "duration" and doc["binding_joint"] is None


def test_profile_out_and_titled_plot(capsys, tmp_path):
    csv, png = tmp_path / "p.csv", tmp_path / "p.png"
    code, out, err = run(capsys, "profile", "double_s", "--q0", "0", "--q1", "90", "--vmax", "100", "--amax", "200",
                         "--jmax", "1000", "--deg", "--json", "--out", csv, "--plot", png)
    assert code == 0, err
    doc = strict(out)
    assert doc["units"] == {"duration": "s", "peak": {"velocity": "deg/s", "acceleration": "deg/s²", "jerk": "deg/s³"}}
    assert csv.read_text().splitlines()[0] == "t_s,q1_deg,qd1_deg_per_s,qdd1_deg_per_s2"
    table = read_samples(csv)
    assert np.degrees(table.q[[0, -1], 0]) == pytest.approx([0, 90], abs=1e-9)
    assert table.t[-1] == pytest.approx(doc["duration"], abs=1e-12)
    assert np.degrees(np.max(np.abs(table.qd))) == pytest.approx(doc["peak"]["velocity"], rel=1e-4)
    assert png.stat().st_size > 10_000


def test_profile_title_has_units_and_duration(tmp_path, monkeypatch, capsys):
    seen = {}
    import motionstack.viz as viz

    real = viz.plot_motion_profile

    def spy(samples, path, **kw):
        seen.update(kw)
        real(samples, path, **kw)

    monkeypatch.setattr(viz, "plot_motion_profile", spy)   # the CLI reads it from the package
    code, out, err = run(capsys, "profile", "double_s", "--q0", "0", "--q1", "90", "--vmax", "100", "--amax", "200",
                         "--jmax", "1000", "--deg", "--json", "--plot", tmp_path / "p.png")
    assert code == 0, err
    assert seen["title"] == f"double_s: 0 → 90 deg in {strict(out)['duration']:.3g} s" and seen["units"] == ["deg"]


@pytest.mark.parametrize("ext", ["csv", "npz"])
def test_interpolate_out_reads_back(capsys, tmp_path, ext):
    path = tmp_path / f"i.{ext}"
    code, out, err = run(capsys, "interpolate", "--t", "0,2,4", "--q", "10,20,0", "--q", "0,5,40", "--deg",
                         "--method", "spline", "--out", path, "--rate", "100", "--json")
    assert code == 0, err
    doc = strict(out)
    assert doc["samples_written"] == 401 and doc["units"]["knot_velocities"] == "deg/s"
    table = read_samples(path)
    ref = interpolate(np.radians([[10, 0], [20, 5], [0, 40]]), method="spline", times=[0, 2, 4]).sample(table.t)
    np.testing.assert_allclose(table.q, ref.q, atol=1e-9)
    np.testing.assert_allclose(table.qd, ref.qd, atol=1e-8)
    if ext == "csv":
        assert path.read_text().splitlines()[0].startswith("t_s,q1_deg,q2_deg,qd1_deg_per_s")


@pytest.mark.parametrize("command", [
    PTP,
    ["profile", "cubic", "--q0", "0", "--q1", "1", "--duration", "2"],
    ["interpolate", "--t", "0,1", "--q", "0,1"],
])
def test_bad_paths_fail_before_work(capsys, tmp_path, command):
    good = tmp_path / "ok.csv"
    line = fails_before_work(capsys, *command, "--plot", tmp_path / "x.xyz", "--out", good)
    assert "xyz" in line and not good.exists()
    line = fails_before_work(capsys, *command, "--out", tmp_path)
    assert "directory" in line
    line = fails_before_work(capsys, *command, "--out", tmp_path / "m.txt")
    assert ".csv" in line


def test_an_output_never_overwrites_an_input(capsys, tmp_path):
    limits = tmp_path / "limits.yaml"
    limits.write_text("velocity: [1, 1]\nacceleration: [2, 2]\n")
    before = limits.read_text()
    line = fails_before_work(capsys, "ptp", "--q0", "0,0", "--q1", "1,1", "--limits", limits, "--out", limits)
    assert "also an input" in line and limits.read_text() == before
    knots = tmp_path / "knots.csv"
    knots.write_text("t,q1\n0,0\n1,1\n")
    line = fails_before_work(capsys, "interpolate", "--q", knots, "--out", knots)
    assert "also an input" in line and knots.read_text() == "t,q1\n0,0\n1,1\n"
    code, out, err = run(capsys, "ptp", "--q0", "0,0", "--q1", "1,1", "--limits", limits, "--json")
    assert code == 0, err
    assert strict(out)["duration"] == pytest.approx(1.0 + 0.5, rel=1e-9)   # 1 rad at 1 rad/s, 2 rad/s²: trapezoid


def test_paths_are_checked_before_the_motion(capsys, tmp_path):
    # an impossible move and a bad figure path: the path is reported, the motion never computed
    line = fails_before_work(capsys, "ptp", "--q0", "0,0", "--q1", "1", "--duration", "1", "--plot", tmp_path / "f.xyz")
    assert "xyz" in line


def test_ptp_report_and_animation_on_a_robot(capsys, tmp_path):
    html, gif = tmp_path / "p.html", tmp_path / "p.gif"
    code, out, err = run(capsys, "ptp", "--robot", "ur5", "--q0", "0,-1.2,1.3,-1.6,-1.57,0",
                         "--q1", "0.3,-1,1.2,-1.5,-1.5,0.2", "--report", html, "--animate", gif,
                         "--animate-frames", "3", "--json")
    assert code == 0, err
    assert strict(out)["robot"] == "ur5"
    assert has_inline_plotly(html) and "ms-arm" in html.read_text()
    assert gif_frames(gif) == 3
    line = fails_before_work(capsys, "ptp", "--q0", "0", "--q1", "1", "--duration", "1", "--animate", tmp_path / "a.gif")
    assert "--robot" in line and not (tmp_path / "a.gif").exists()


def test_interpolate_report(capsys, tmp_path):
    html = tmp_path / "i.html"
    code, _, err = run(capsys, "interpolate", "--t", "0,1,2", "--q", "0,1,0", "--report", html, "--rate", "200")
    assert code == 0, err
    assert has_inline_plotly(html) and "spline: 3 knots" in html.read_text()
