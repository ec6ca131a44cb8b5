"""`motionstack plan`: JSON fields, CSV waypoints with units, figure, exit codes."""

import json

import numpy as np
from plan_scenes import SCENES
from typer.testing import CliRunner

from motionstack.cli import app

runner = CliRunner()


def test_plan_json_csv_and_plot(tmp_path):
    out, fig = tmp_path / "w.csv", tmp_path / "p.png"
    r = runner.invoke(app, ["plan", str(SCENES / "narrow_passage.yaml"), "--seed", "3", "--json",
                            "--waypoints-out", str(out), "--plot", str(fig)])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert {"status", "planner", "solve_time", "length", "clearance", "waypoints", "stats"} <= set(d)
    assert d["status"] == "EXACT" and d["planner"] == "rrt-connect" and d["clearance"] > 0
    W = np.loadtxt(out, delimiter=",", skiprows=1)
    np.testing.assert_allclose(W, d["waypoints"], atol=1e-11)
    assert out.read_text().splitlines()[0] == "q1 [C-space],q2 [C-space]"
    assert fig.stat().st_size > 10_000


def test_plan_arm_csv_units(tmp_path):
    out = tmp_path / "w.csv"
    r = runner.invoke(app, ["plan", str(SCENES / "ur5_boxes.yaml"), "--seed", "1", "--waypoints-out", str(out), "--time-limit", "20"])
    assert r.exit_code == 0, r.output
    assert out.read_text().splitlines()[0].startswith("q1 [rad],q2 [rad]")


def test_plan_infeasible_exit_code(tmp_path):
    scene = tmp_path / "closed.yaml"
    scene.write_text("space: {bounds: [[0, 1], [0, 1]]}\nobstacles:\n  - box: {min: [0.48, 0], max: [0.52, 1]}\n"
                     "start: [0.1, 0.5]\ngoal: [0.9, 0.5]\n")
    r = runner.invoke(app, ["plan", str(scene), "--planner", "grid", "--json"])
    assert r.exit_code == 1
    assert json.loads(r.stdout)["status"] == "INFEASIBLE"


def test_plan_user_error_exit_code(tmp_path):
    import pytest

    from motionstack.cli import main

    with pytest.raises(SystemExit) as e:
        main(["plan", str(SCENES / "narrow_passage.yaml"), "--planner", "dijkstra"])
    assert e.value.code == 2
