"""One way to name the robot: --robot NAME | --urdf FILE [--tip LINK], and --limits FILE (issue 10 #4, #7)."""

import json
import math

import numpy as np
import pytest

from motionstack.cli import main
from motionstack.robot import load_robot
from motionstack.robot.urdf import bundled_urdf

TWO_LINK = """<robot name="two">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="tool0"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="20" velocity="2"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="3"/></joint>
  <joint name="fix" type="fixed"><parent link="l2"/><child link="tool0"/><origin xyz="0.3 0 0"/></joint>
</robot>
"""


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


@pytest.fixture
def urdf(tmp_path):
    p = tmp_path / "two.urdf"
    p.write_text(TWO_LINK)
    return p


def test_fk_of_a_urdf_arm(capsys, urdf):
    code, out, _ = run(capsys, "fk", "--urdf", str(urdf), "--q", "90,0", "--deg", "--json")
    assert code == 0
    res = strict(out)
    assert res["robot"] == "two" and res["position"]["x"] == pytest.approx(0.0, abs=1e-12)
    assert res["position"]["y"] == pytest.approx(0.8, abs=1e-12)       # 0.5 + 0.3 m along y
    assert res["units"]["q"] == ["deg", "deg"]


def test_tip_selects_the_flange(capsys, urdf):
    code, out, _ = run(capsys, "fk", "--urdf", str(urdf), "--tip", "l2", "--q", "0,0", "--json")
    assert code == 0 and strict(out)["position"]["x"] == pytest.approx(0.5, abs=1e-12)


def test_limits_file_replaces_the_models_values(capsys, tmp_path):
    lim = tmp_path / "lim.yaml"
    lim.write_text("velocity: [1, 1, 1, 2, 2, 2]\nacceleration: [5, 5, 5, 9, 9, 9]\n")
    code, out, _ = run(capsys, "robots", "--robot", "ur5", "--limits", str(lim), "--json")
    assert code == 0
    (row,) = strict(out)
    assert row["name"] == "ur5" and row["velocity"] == [1, 1, 1, 2, 2, 2]
    assert row["acceleration"] == [5, 5, 5, 9, 9, 9] and "acceleration" not in row["assumed_limits"]
    assert row["units"]["velocity"] == ["rad/s"] * 6 and row["units"]["torque"] == ["N*m"] * 6
    # the model's own values without --limits
    code, out, _ = run(capsys, "robots", "--robot", "ur5", "--json")
    assert strict(out)[0]["velocity"] == pytest.approx(load_robot("ur5").limits.velocity.round(3).tolist())


def test_robots_with_a_urdf_shows_that_robot_with_assumed_limits(capsys, urdf):
    code, out, err = run(capsys, "robots", "--urdf", str(urdf), "--json")
    assert code == 0
    (row,) = strict(out)
    assert row["name"] == "two" and row["dof"] == 2 and row["joint_names"] == ["j1", "j2"]
    assert "acceleration" in row["assumed_limits"] and all(v > 0 for v in row["acceleration"])
    code, out, _ = run(capsys, "robots", "--urdf", str(urdf))
    assert code == 0 and "(assumed)" in out and "robot two" in out


def test_assumed_limit_warning_only_while_limits_are_assumed(capsys, tmp_path, urdf):
    code, _, err = run(capsys, "fk", "--urdf", str(urdf), "--q", "0,0")
    assert code == 0 and "assumed joint limits" in err
    lim = tmp_path / "lim.yaml"
    lim.write_text("acceleration: [5, 6]\njerk: [50, 60]\n")
    code, _, err = run(capsys, "fk", "--urdf", str(urdf), "--q", "0,0", "--limits", str(lim))
    assert code == 0 and "assumed" not in err


def test_bundled_urdf_and_teach(capsys, tmp_path):
    f = tmp_path / "pos.yaml"
    code, out, err = run(capsys, "teach", "--urdf", str(bundled_urdf("arm7.urdf")), "--tip", "flange",
                         "--q", "0,30,0,-60,0,40,0", "--deg", "--name", "spot", "--file", str(f))
    assert code == 0, err
    assert "spot" in f.read_text()


def test_prismatic_joints_in_mm_with_mm(capsys):
    code, out, _ = run(capsys, "fk", "--robot", "scara", "--q", "0,0,100,0", "--mm", "--json")
    assert code == 0
    res = strict(out)
    assert res["q"][2] == pytest.approx(100.0) and res["units"]["q"] == ["rad", "rad", "mm", "rad"]
    T_m = load_robot("scara").fk([0, 0, 0.1, 0])
    assert res["position"]["z"] == pytest.approx(T_m[2, 3] * 1000)


@pytest.mark.parametrize(("args", "fragment"), [
    (["fk", "--q", "0,0"], "give the robot: `--robot NAME`"),
    (["fk", "--robot", "ur5", "--urdf", "x.urdf", "--q", "0"], "either `--robot NAME` or `--urdf FILE`, not both"),
    (["fk", "--robot", "ur5", "--tip", "tool0", "--q", "0"], "`--tip` names the flange link of a URDF"),
    (["fk", "--urdf", "nope.urdf", "--q", "0"], "`--urdf` 'nope.urdf' does not exist"),
    (["fk", "--urdf", ".", "--q", "0"], "is a directory"),
    (["robots", "--limits", "l.yaml"], "need the robot they apply to"),
    (["fk", "--robot", "kuka", "--q", "1"], "unknown robot"),
])
def test_robot_option_errors_are_one_line(capsys, args, fragment):
    code, _, err = run(capsys, *args)
    assert code == 2 and err.count("\n") == 1 and fragment in err, err


def test_bad_limits_file_is_located(capsys, tmp_path):
    lim = tmp_path / "lim.yaml"
    lim.write_text("velocity: [1, 2]\n")
    code, _, err = run(capsys, "fk", "--robot", "ur5", "--q", "0,0,0,0,0,0", "--limits", str(lim))
    assert code == 2 and "`velocity` needs 6 values" in err and "line 1" in err and err.count("\n") == 1


def test_ik_on_a_urdf_with_seed(capsys, urdf):
    code, out, _ = run(capsys, "ik", "--urdf", str(urdf), "--pose", f"0.5,0.3,0,{math.pi / 2},0,0",
                       "--seed", "0.1,0.5", "--json")
    assert code == 0
    res = strict(out)
    sol = res["solutions"][0]
    assert sol["position_error_m"] < 1e-9 and res["units"]["position_error_m"] == "m"
    # q1 = 0 puts l1 along x; q2 = 90° turns the last 0.3 m along y
    np.testing.assert_allclose(sol["q"], [0.0, math.pi / 2], atol=1e-7)
