"""The `robots`, `fk` and `ik` commands (in-process, through motionstack.cli.main)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from motionstack.cli import main
from motionstack.robot import load_robot
from motionstack.spatial import pose_to_position, position_to_mm_deg


def run(capsys, *args: str) -> tuple[int, str, str]:
    try:
        main(list(args))
        code = 0
    except SystemExit as exc:  # typer exits 0 on success in standalone mode
        code = int(exc.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


def test_robots_lists_every_model(capsys):
    code, out, _ = run(capsys, "robots", "--json")
    assert code == 0
    rows = {r["name"]: r for r in json.loads(out)}
    assert set(rows) == {"puma560", "ur5", "planar2r", "planar3r", "scara", "arm7"}
    assert rows["puma560"]["dof"] == 6 and rows["scara"]["joints"] == "RRPR"
    assert rows["planar2r"]["reach_m"] == pytest.approx(0.8, abs=1e-3)
    code, out, _ = run(capsys, "robots")
    assert code == 0 and "numeric only" in out and "PUMA (spherical wrist)" in out


def test_fk_json_in_degrees_and_mm(capsys):
    code, out, _ = run(capsys, "fk", "--robot", "planar2r", "--q", "90,-90", "--deg", "--mm", "--json")
    assert code == 0
    res = json.loads(out)
    assert res["position"]["x"] == pytest.approx(400.0, abs=1e-6)
    assert res["position"]["y"] == pytest.approx(400.0, abs=1e-6)
    np.testing.assert_allclose(np.array(res["T"])[:3, 3], [0.4, 0.4, 0.0], atol=1e-12)
    assert res["within_limits"] is True and res["units"]["position"]["x"] == "mm"
    assert res["units"]["position"]["A"] == "deg" and res["units"]["T"].startswith("m ")   # T is in metres
    assert res["units"]["q"] == ["deg", "deg"]


def test_fk_warns_outside_limits(capsys):
    code, out, err = run(capsys, "fk", "--robot", "puma560", "--q", "0,0,0,0,2.5,0")
    assert code == 0 and "T_world_tcp (m)" in out
    assert "warning: q is outside the joint limits: joint 5 (wrist2)" in err


def test_ik_round_trip_every_solution(capsys):
    puma = load_robot("puma560")
    q = np.array([0.3, 0.6, -1.9, 0.4, 0.8, -0.5])
    x = position_to_mm_deg(pose_to_position(puma.fk(q)))
    code, out, _ = run(capsys, "ik", "--robot", "puma560", "--pose", ",".join(f"{v:.12f}" for v in x),
                       "--mm", "--deg", "--json")
    assert code == 0
    sols = json.loads(out)["solutions"]
    assert len(sols) >= 1 and all(s["position_error_m"] < 1e-9 for s in sols)
    best = min(np.abs(np.radians(s["q"]) - q).max() for s in sols)
    assert best < 1e-8
    code, out, _ = run(capsys, "ik", "--robot", "puma560", "--pose", ",".join(f"{v:.12f}" for v in x),
                       "--mm", "--deg", "--config", str(puma.configuration(q).pdl2) or "right up noflip", "--json")
    assert code == 0 and len(json.loads(out)["solutions"]) == 1


def test_ik_numeric_with_seed_and_tool(capsys):
    code, out, _ = run(capsys, "ik", "--robot", "arm7", "--pose", "0.4,0.1,0.7,0,3.14159,0",
                       "--seed", "0,0.5,0,-1,0,1,0", "--tool", "0,0,0.1,0,0,0", "--json")
    assert code == 0
    sol = json.loads(out)["solutions"][0]
    assert sol["solver"].startswith("numeric") and sol["position_error_m"] < 1e-9


def test_ik_table_output(capsys):
    code, out, _ = run(capsys, "ik", "--robot", "ur5", "--pose", "400,100,300,0,180,0", "--mm", "--deg")
    assert code == 0 and "left up flip" in out and "solution(s)" in out


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["ik", "--robot", "ur5", "--pose", "2,0,0,0,0,0"], "lies 1.09283 m outside the workspace"),
        (["fk", "--robot", "ur5", "--q", "1,2"], "`--q` needs 6 comma-separated joint values for ur5, got 2"),
        (["fk", "--robot", "kuka", "--q", "1"], "unknown robot 'kuka': not a built-in model"),
        (["ik", "--robot", "ur5", "--pose", "1,2,3"], "`--pose` needs 6 comma-separated values"),
        (["ik", "--robot", "ur5", "--pose", "0.4,0,0.3,0,3,0", "--config", "Q"], "unknown configuration token 'Q'"),
        (["ik", "--robot", "arm7", "--pose", "0.4,0,0.3,0,3,0"], "has no closed-form inverse kinematics"),
        (["ik", "--robot", "ur5", "--pose", "3,0,0.3,0,3,0", "--seed", "0,0,0,0,0,0"], "numeric IK did not converge"),
        (["fk", "--robot", "ur5", "--q", "1,x,0,0,0,0"], "`--q` item 1 is not a number"),
    ],
)
def test_cli_errors_are_one_line_exit_2(capsys, args, fragment):
    code, _, err = run(capsys, *args)
    assert code == 2
    assert fragment in err and err.count("\n") == 1 and err.startswith("motionstack: error: ")
