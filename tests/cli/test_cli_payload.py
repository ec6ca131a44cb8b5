"""``--payload MASS[,CX,CY,CZ]``: every command that takes a robot carries a payload at the TCP."""

from __future__ import annotations

from pathlib import Path

import pytest
from cli_wire import fails_before_work, run, strict

WAYPOINTS = Path(__file__).resolve().parents[2] / "examples" / "waypoints_ur5.csv"
RETIME = ["retime", "--robot", "ur5", "--waypoints", WAYPOINTS, "--torque-scale", "0.5", "--grid", "200", "--json"]


def test_a_torque_limited_retime_slows_down_for_a_payload(capsys):
    code, out, err = run(capsys, *RETIME)
    assert code == 0, err
    empty = strict(out)
    code, out, err = run(capsys, *RETIME, "--payload", "5,0,0,0.1")
    assert code == 0, err
    loaded = strict(out)
    assert loaded["duration"] > empty["duration"] * 1.2       # 5 kg 0.1 m out: the torques bind sooner
    assert max(loaded["peak_fractions"]["torque"]) == pytest.approx(1.0, abs=1e-5)   # of the asked (halved) limit
    assert max(loaded["peak_fractions"]["torque"]) > max(empty["peak_fractions"]["torque"])


def test_robots_lists_the_payload(capsys):
    code, out, err = run(capsys, "robots", "--robot", "ur5", "--payload", "2,0,0,0.05", "--json")
    assert code == 0, err
    (row,) = strict(out)
    assert row["payload"] == {"mass": 2.0, "com": [0.0, 0.0, 0.05]}
    code, out, err = run(capsys, "robots", "--robot", "ur5", "--json")
    (row,) = strict(out)
    assert row["payload"] is None


@pytest.mark.parametrize(("args", "words"), [
    (["fk", "--robot", "puma560", "--q", "0,0,0,0,0,0", "--payload", "5,1"], "takes 1 value"),
    (["fk", "--robot", "puma560", "--q", "0,0,0,0,0,0", "--payload", "-1"], "mass ≥ 0"),
    (["fk", "--robot", "puma560", "--q", "0,0,0,0,0,0", "--payload", "nan"], "finite mass"),
    (["fk", "--robot", "puma560", "--q", "0,0,0,0,0,0", "--payload", "five"], "MASS or MASS,CX,CY,CZ"),
    (["fk", "--robot", "scara", "--q", "0,0,0,0", "--payload", "1"], "no inertial model"),
    (["ptp", "--q0", "0", "--q1", "1", "--vmax", "1", "--amax", "1", "--payload", "3"], "carried by a robot"),
    (["robots", "--payload", "3"], "need the robot"),
])
def test_bad_payloads_are_one_line_errors(capsys, args, words):
    assert words in fails_before_work(capsys, *args)


def _z1():
    import importlib.metadata

    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        pytest.skip("example-robot-data is not installed")
    return next(Path(dist.locate_file(f)) for f in dist.files if str(f).endswith("z1_description/urdf/z1.urdf"))


def test_lock_holds_a_urdf_joint_off_the_chain(capsys):
    """`--lock jointGripper=-1.2` opens the Z1's gripper: the robot the options load is the library's."""
    import warnings

    from motionstack.cli.robot_options import load_robot_options
    from motionstack.robot import Robot

    z1 = _z1()
    code, out, err = run(capsys, "robots", "--urdf", z1, "--tip", "link06", "--lock", "jointGripper=-1.2", "--json")
    assert code == 0, err
    (row,) = strict(out)
    assert row["dof"] == 6
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        loaded = load_robot_options(None, z1, "link06", lock="jointGripper=-1.2")
        opened = Robot.from_urdf(z1, tip="link06", locked={"jointGripper": -1.2})
        closed = Robot.from_urdf(z1, tip="link06")
    q = [0.0, 1.0, -1.0, 0.3, 0.5, 0.7]
    assert loaded.gravity(q).tolist() == opened.gravity(q).tolist()
    assert abs(opened.gravity(q)[1] - closed.gravity(q)[1]) > 0.01     # the open jaw shifts joint 2 by 13 mN·m


@pytest.mark.parametrize(("args", "words"), [
    (["robots", "--robot", "ur5", "--lock", "a=1"], "give it with `--urdf FILE`"),
    (["ptp", "--q0", "0", "--q1", "1", "--vmax", "1", "--amax", "1", "--lock", "a=1"], "give it with `--urdf FILE`"),
    (["robots", "--lock", "a=1"], "need the robot"),
])
def test_lock_needs_a_urdf(capsys, args, words):
    assert words in fails_before_work(capsys, *args)


@pytest.mark.parametrize(("lock", "words"), [
    ("jointGripper", "NAME=VALUE"),
    ("jointGripper=open", "NAME=VALUE"),
    ("nope=0.1", "is not a joint"),
    ("jointGripper=5", "outside the joint's range"),
    ("joint1=0.1", "joint of the arm's chain"),
])
def test_bad_locks_are_one_line_errors(capsys, lock, words):
    assert words in fails_before_work(capsys, "robots", "--urdf", _z1(), "--tip", "link06", "--lock", lock)
