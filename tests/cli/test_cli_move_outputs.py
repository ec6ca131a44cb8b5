"""`move`: --out in every sample format with TCP pose columns, --plot checked first, strict JSON with units."""

import json
import math

import numpy as np
import pytest

from motionstack.cli import main
from motionstack.io import read_samples
from motionstack.robot import load_robot
from motionstack.spatial import pose_to_position

MOVE = ["move", "--robot", "puma560", "--from", "515.84,-99.05,834.7,-158.46,34.84,179.83",
        "--to", "615,50,735,-158.46,34.84,179.83", "--mm", "--deg", "--speed", "500", "--accel", "4000"]


def strict(text):
    def refuse(word):
        raise ValueError(f"{word} is not JSON")

    return json.loads(text, parse_constant=refuse)


def run(capsys, *args):
    try:
        main(list(args))
        code = 0
    except SystemExit as exc:
        code = int(exc.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("ext", ["csv", "json", "npz", "parquet", "yaml"])
def test_out_in_every_format_reads_back(capsys, tmp_path, ext):
    if ext == "parquet":
        pytest.importorskip("pyarrow", reason="pyarrow (the `parquet` extra) is not installed")
    path = tmp_path / f"m.{ext}"
    code, out, err = run(capsys, *MOVE, "--out", str(path), "--json")
    assert code == 0, err
    payload = strict(out)
    table = read_samples(path)
    assert table.joint_types == ("revolute",) * 6
    assert table.t[-1] == pytest.approx(payload["duration"], abs=1e-9)
    step = np.diff(table.t)
    assert step[:-1] == pytest.approx(np.full(step.size - 1, 1e-3)) and 0 < step[-1] <= 1e-3 + 1e-12
    puma = load_robot("puma560")
    if ext != "yaml":     # a ROS JointTrajectory carries no TCP pose
        # the TCP columns are the FK of the joint columns, in ZYZ x, y, z, A, B, C
        np.testing.assert_allclose(table.tcp[:, :3], pose_to_position(puma.fk(table.q))[:, :3], atol=1e-9)
        assert table.tcp[0, :3] * 1000 == pytest.approx([515.84, -99.05, 834.7], abs=1e-3)
        assert table.tcp[-1, :3] * 1000 == pytest.approx([615, 50, 735], abs=1e-3)
    traj = read_samples(path).trajectory()
    assert traj.duration == pytest.approx(payload["duration"], abs=1e-9)


def test_csv_header_follows_deg_and_mm(capsys, tmp_path):
    path = tmp_path / "m.csv"
    code, _, err = run(capsys, *MOVE, "--out", str(path))
    assert code == 0, err
    header = path.read_text().splitlines()[0].split(",")
    assert header[:2] == ["t_s", "q1_deg"] and "qd6_deg_per_s" in header and "qdd1_deg_per_s2" in header
    assert header[-6:] == ["x_mm", "y_mm", "z_mm", "A_deg", "B_deg", "C_deg"]
    first = [float(v) for v in path.read_text().splitlines()[1].split(",")]
    assert first[-6:-3] == pytest.approx([515.84, -99.05, 834.7], abs=1e-3)


def test_json_is_strict_with_units_and_joints_from_one(capsys):
    code, out, _ = run(capsys, *MOVE, "--json")
    assert code == 0
    payload = strict(out)
    assert payload["units"]["duration"] == "s" and payload["units"]["max_path_deviation"] == "m"
    joints = payload["joints"]
    assert [j["joint"] for j in joints] == [1, 2, 3, 4, 5, 6]
    assert all(j["unit"] == "deg" for j in joints)
    assert max(j["peak_fractions"]["velocity"] for j in joints) == pytest.approx(payload["peak_fractions"]["velocity"],
                                                                              rel=1e-5)
    puma = load_robot("puma560")
    x0 = pose_to_position(puma.fk(np.radians([j["start"] for j in joints])))
    assert x0[:3] * 1000 == pytest.approx([515.84, -99.05, 834.7], abs=1e-3)
    assert math.degrees(x0[4]) == pytest.approx(34.84, abs=1e-4)


@pytest.mark.parametrize(("extra", "fragment"), [
    (["--plot", "m.xyz"], "cannot write a figure as 'xyz'"),
    (["--plot", "."], "is a directory"),
    (["--plot", ""], "the figure path is empty"),
    (["--out", "m.txt"], "cannot tell the sample format"),
    (["--out", "."], "is a directory"),
    (["--out", "no/such/dir/m.csv"], "does not exist"),
])
def test_bad_outputs_fail_before_work_in_one_line(capsys, tmp_path, monkeypatch, extra, fragment):
    import motionstack.execute as execute

    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(execute, "follow", lambda *a, **k: pytest.fail("the motion was computed before the check"))
    code, _, err = run(capsys, *MOVE, *extra)
    assert code == 2 and err.count("\n") == 1 and fragment in err, err
    assert list(tmp_path.iterdir()) == []


def test_out_and_plot_on_one_file_are_refused(capsys, tmp_path):
    code, _, err = run(capsys, *MOVE, "--out", str(tmp_path / "a.csv"), "--plot", str(tmp_path / "a.csv"))
    assert code == 2 and "cannot write a figure as 'csv'" in err and list(tmp_path.iterdir()) == []


def test_out_and_plot_are_written_together(capsys, tmp_path):
    code, _, err = run(capsys, *MOVE, "--out", str(tmp_path / "m.npz"), "--plot", str(tmp_path / "m.png"))
    assert code == 0, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.npz", "m.png"]


def test_move_on_a_urdf_arm(capsys, tmp_path):
    from motionstack.robot.urdf import bundled_urdf

    arm = load_robot("arm7")
    x = pose_to_position(arm.fk(arm.home))
    goal = x.copy()
    goal[2] -= 0.05
    code, out, err = run(capsys, "move", "--urdf", str(bundled_urdf("arm7.urdf")), "--tip", "flange",
                         "--from", ",".join(map(repr, x.tolist())), "--to", ",".join(map(repr, goal.tolist())),
                         "--json", "--out", str(tmp_path / "m.csv"))
    assert code == 0, err
    payload = strict(out)
    assert payload["path_length"] == pytest.approx(0.05, rel=1e-9) and payload["max_path_deviation"] < 1e-3
    assert read_samples(tmp_path / "m.csv").dof == 7
