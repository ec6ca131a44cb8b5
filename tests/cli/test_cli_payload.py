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
