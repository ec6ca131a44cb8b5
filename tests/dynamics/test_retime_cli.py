"""`motionstack retime` end to end: duration, binding runs, files, one-line errors."""

import json

import numpy as np
from typer.testing import CliRunner

from motionstack.cli import app, main

WAYPOINTS = "q1,q2,q3,q4,q5,q6\n0,0,0,0,0,0\n0.5,-0.4,0.3,0.2,0.1,0\n1.0,-0.8,0.9,0.5,-0.3,0.4\n1.2,-1,1.2,0.8,0,0.5\n"


def test_retime_json_plot_and_csv(tmp_path):
    wp = tmp_path / "wp.csv"
    wp.write_text(WAYPOINTS)
    png, out = tmp_path / "r.png", tmp_path / "o.csv"
    r = CliRunner().invoke(app, ["retime", "--robot", "ur5", "--waypoints", str(wp), "--grid", "300", "--json",
                                 "--vmax", "2", "--amax", "8", "--plot", str(png), "--out", str(out)])
    assert r.exit_code == 0, r.output
    data = json.loads(r.output)
    assert data["duration"] > 0.5
    assert data["binding"][0]["s_from"] == 0.0 and data["binding"][-1]["s_to"] == 1.0
    assert max(data["peak_fractions"]["velocity"]) <= 1 + 1e-9 and max(data["peak_fractions"]["acceleration"]) > 0.999
    assert png.stat().st_size > 10_000
    table = np.loadtxt(out, delimiter=",", skiprows=1)
    assert table.shape[1] == 1 + 18 + 6 and abs(table[-1, 0] - data["duration"]) < 1e-9   # t, q, q̇, q̈, TCP x…C
    from motionstack.robot import load_robot
    from motionstack.spatial import pose_to_position

    np.testing.assert_allclose(table[:, 19:22], pose_to_position(load_robot("ur5").fk(table[:, 1:7]))[:, :3], atol=1e-9)
    assert np.abs(table[:, 7:13]).max() <= 2.0 * (1 + 1e-9)          # the --vmax holds at every 1 ms sample
    np.testing.assert_allclose(table[-1, 1:7], [1.2, -1, 1.2, 0.8, 0, 0.5], atol=1e-12)


def test_retime_errors_are_one_line(tmp_path, capsys):
    wp = tmp_path / "wp.csv"
    wp.write_text("0,0\n1,1\n")
    for argv in (["retime", "--robot", "ur5", "--waypoints", str(wp)],
                 ["retime", "--waypoints", str(wp)],
                 ["retime", "--robot", "ur5", "--waypoints", str(tmp_path / "missing.csv")]):
        try:
            main(argv)
        except SystemExit as exc:
            assert exc.code == 2
        err = capsys.readouterr().err
        assert err.startswith("motionstack: error: ") and err.count("\n") == 1
