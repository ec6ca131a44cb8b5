"""The `optimize` and `polish` commands: JSON fields, one-line errors."""

import json

import numpy as np
import pytest

from motionstack.cli import main


def _run(argv, capsys):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    out = capsys.readouterr()
    return exc.value.code, out.out, out.err


def test_planar_example_json(capsys):
    code, out, _ = _run(["optimize", "planar3r-example", "--starts", "3", "--json"], capsys)
    assert code == 0
    d = json.loads(out)
    for key in ("objective", "constraint_violation", "coefficients", "method", "iterations", "solve_time"):
        assert key in d
    assert set(d["coefficients"]) == {"x", "y"} and len(d["coefficients"]["x"]) == 7
    assert d["objective"] < 8.4686 and d["constraint_violation"] == 0.0
    assert d["published"]["meets_constraints"] is False


def test_polish_fit_json_and_bad_file(tmp_path, capsys):
    th = np.linspace(0, np.pi, 40)
    tpl = np.c_[40 * np.cos(th), 8 * np.sin(th)]
    c = tpl.mean(axis=0)
    r = np.radians(2.0)
    R = np.array([[np.cos(r), -np.sin(r)], [np.sin(r), np.cos(r)]])
    meas = (tpl[2:38:4] - c) @ R.T + c + [0.5, 0.25]
    (tmp_path / "s.csv").write_text("x,y\n" + "\n".join(f"{a},{b}" for a, b in tpl))
    lines = [f"{a},{b}" for a, b in meas]
    lines[3] = ","                                                    # a missing point
    (tmp_path / "m.csv").write_text("x,y\n" + "\n".join(lines))
    code, out, _ = _run(["polish", "fit", "--section", str(tmp_path / "s.csv"), "--measurements",
                         str(tmp_path / "m.csv"), "--json"], capsys)
    assert code == 0
    d = json.loads(out)
    assert d["dx"] == pytest.approx(0.5, abs=1e-4) and d["dy"] == pytest.approx(0.25, abs=1e-4)
    assert d["rotation_deg"] == pytest.approx(2.0, abs=1e-3) and d["residuals"][3] is None
    (tmp_path / "bad.csv").write_text("x,z\n1,2\n")
    code, _, err = _run(["polish", "fit", "--section", str(tmp_path / "bad.csv"), "--measurements",
                         str(tmp_path / "m.csv")], capsys)
    assert code == 2 and err.count("\n") == 1 and "lacks column" in err


def test_optimize_pose_bad_knots_file_is_one_line(tmp_path, capsys):
    (tmp_path / "k.yaml").write_text("knots: [[0.4, 0, 0.3, 0, 3.1, 0]]\n")
    code, _, err = _run(["optimize", "pose", "--robot", "puma560", "--knots", str(tmp_path / "k.yaml")], capsys)
    assert code == 2 and err.count("\n") == 1 and "≥ 2 finite rows" in err


def test_polish_path_executes_through_the_pipeline(tmp_path, capsys):
    (tmp_path / "p.csv").write_text("x,y,z\n0,0,0\n0.01,0,0\n0.02,0.005,0\n")
    cmd = ["polish", "path", "--robot", "puma560", "--points",
           str(tmp_path / "p.csv"), "--part-frame", "0,0,0.1,0,0,0", "--tool-frame", "0.55,0,0.3,0,3.0,0",
           "--feed", "0.02", "--json"]
    returncode, stdout, stderr = _run(cmd, capsys)
    assert returncode == 0, stderr
    d = json.loads(stdout)
    assert len(d["points"]) == 3 and d["duration"] > 0 and d["max_path_deviation"] < 1e-3
