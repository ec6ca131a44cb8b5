"""`motionstack teach`: the FK pose of a joint configuration, recorded in a positions file."""

from __future__ import annotations

import numpy as np
import pytest

from motionstack.cli import main
from motionstack.io import load_positions
from motionstack.program import JointTarget, PoseTarget
from motionstack.robot import load_robot

ATOL_M = 1e-8      # m: the file keeps 1e-6 mm
ATOL_RAD = 1e-8    # rad: the file keeps 1e-6 deg


def run(capsys, *args: str) -> tuple[int, str, str]:
    try:
        main(list(args))
        code = 0
    except SystemExit as exc:
        code = int(exc.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


def test_teach_records_the_fk_pose_and_configuration(capsys, tmp_path):
    f = tmp_path / "positions.yaml"
    f.write_text("# cell 1\nhome: {joints: [0, 20, -160, 0, -40, 0]}\n", encoding="utf-8")
    code, out, err = run(capsys, "teach", "--robot", "puma560", "--q", "-40,10,-150,0,-40,0", "--deg",
                         "--name", "feeder", "--file", str(f))
    assert code == 0, err
    assert "taught `feeder` on puma560" in out and 'config: "W"' in out
    robot = load_robot("puma560")
    q = np.radians([-40, 10, -150, 0, -40, 0])
    pos = load_positions(f)
    assert list(pos) == ["home", "feeder"] and f.read_text(encoding="utf-8").startswith("# cell 1\n")
    feeder = pos["feeder"]
    assert isinstance(feeder, PoseTarget) and feeder.config == "W"
    np.testing.assert_allclose(feeder.T, robot.fk(q), atol=ATOL_M)
    # The recorded configuration picks the taught branch back out of the IK solutions.
    (sol,) = robot.ik(feeder.T, config=feeder.config)
    np.testing.assert_allclose(sol.q, q, atol=1e-6)


def test_teach_default_branch_is_written_in_words(capsys, tmp_path):
    f = tmp_path / "p.yaml"
    q = "0.1,0.6,-1.9,0.4,0.8,-0.5"   # rad: right, up, noflip (every flag the default)
    code, _, err = run(capsys, "teach", "-r", "puma560", "--q", q, "--name", "spot", "--file", str(f))
    assert code == 0, err
    assert load_positions(f)["spot"].config == "right up noflip"


def test_teach_replaces_an_entry_and_records_joints(capsys, tmp_path):
    f = tmp_path / "p.yaml"
    for q6 in ("0", "30"):
        code, _, err = run(capsys, "teach", "-r", "puma560", "--q", f"0,20,-160,0,-40,{q6}", "--deg",
                           "--name", "home", "--file", str(f), "--joints")
        assert code == 0, err
    home = load_positions(f)["home"]
    assert isinstance(home, JointTarget) and f.read_text(encoding="utf-8").count("home") == 1
    np.testing.assert_allclose(home.q, np.radians([0, 20, -160, 0, -40, 30]), atol=ATOL_RAD)


def test_teach_prismatic_joint_in_metres_is_written_in_mm(capsys, tmp_path):
    f = tmp_path / "p.yaml"
    code, _, err = run(capsys, "teach", "-r", "scara", "--q", "30,-45,0.1,10", "--deg", "--name", "s",
                       "--file", str(f), "--joints")
    assert code == 0, err
    assert "joints: [30, -45, 100, 10]" in f.read_text(encoding="utf-8")


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--q", "0,0,0"], "needs 6 comma-separated joint values for puma560, got 3"),
        (["--q", "0,0,0,0,0,x"], "item 5 is not a number"),
        (["--q", "0,0,100,0,0,0", "--deg"], "outside the joint limits"),
        (["--q", "0,0,0,0,0,0", "--name", "my spot"], "is not a valid name"),
    ],
)
def test_teach_bad_input_exits_2_and_writes_nothing(capsys, tmp_path, args, fragment):
    f = tmp_path / "p.yaml"
    base = ["teach", "--robot", "puma560", "--file", str(f)]
    if "--name" not in args:
        base += ["--name", "x"]
    code, out, err = run(capsys, *base, *args)
    assert code == 2 and fragment in err and err.startswith("motionstack: error:")
    assert not f.exists()
