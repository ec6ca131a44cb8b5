"""`motionstack interpolate`: JSON, degrees, CSV in and out, figures, warnings, exit codes."""

import json
from types import SimpleNamespace

import numpy as np
import pytest
from typer.testing import CliRunner

from motionstack.cli import app, main

runner = CliRunner()
WORKED = ["--t", "0,2,4,8,10", "--q", "10,20,0,30,40", "--deg"]


def run(*args):
    return runner.invoke(app, ["interpolate", *args])


def run_json(*args):
    r = run(*args, "--json")
    assert r.exit_code == 0, r.output
    return json.loads(r.stdout)


@pytest.mark.parametrize("method", ["polynomial", "cubic", "spline", "lspb", "tvp"])
def test_json_worked_example(method):
    out = run_json(*WORKED, "--method", method)
    assert {"method", "duration", "knot_velocities", "peak", "passes_through_points"} <= set(out)
    assert out["method"] == method and out["duration"] == pytest.approx(10.0)
    assert out["passes_through_points"] is (method not in ("lspb", "tvp"))
    assert set(out["peak"]) == {"velocity", "acceleration", "jerk"}


def test_json_cubic_given_velocities_in_degrees():
    out = run_json(*WORKED, "--method", "cubic", "--v", "0,-10,10,3,0")
    np.testing.assert_allclose(out["knot_velocities"][0], [0, -10, 10, 3, 0], atol=1e-9)
    assert out["peak"]["acceleration"][0] == pytest.approx(40.0)
    assert out["unit"] == "deg"


def test_json_spline_knot_velocities():
    out = run_json(*WORKED)
    np.testing.assert_allclose(out["knot_velocities"][0], [0, -1.93359375, -7.265625, 9.9609375, 0], atol=1e-9)


@pytest.mark.parametrize("method", ["353", "434"])
def test_json_three_segment(method):
    out = run_json("--t", "0,2,8,10", "--q", "10,20,30,40", "--deg", "--method", method)
    assert out["passes_through_points"] is True
    assert out["knot_velocities"][0][0] == pytest.approx(0.0, abs=1e-9)


def test_two_joints_from_limits_and_min_time():
    base = ["--q", "10,20,0,30,40", "--q", "0,5,40,45,0", "--deg", "--vmax", "60", "--amax", "120"]
    uniform = run_json(*base)
    best = run_json(*base, "--min-time")
    assert len(uniform["knot_velocities"]) == 2
    assert best["duration"] <= uniform["duration"] * (1 + 1e-12)
    assert best["uniform_duration"] == pytest.approx(uniform["duration"], rel=1e-9)
    assert max(best["peak"]["velocity"]) <= 60 * (1 + 1e-9)
    assert max(best["peak"]["acceleration"]) <= 120 * (1 + 1e-9)


def test_csv_points_with_times_column(tmp_path):
    f = tmp_path / "knots.csv"
    f.write_text("t,q1,q2\n0,10,0\n2,20,5\n4,0,40\n8,30,45\n10,40,0\n")
    out = run_json("--q", str(f), "--deg", "--method", "cubic")
    assert out["knot_times"] == [0, 2, 4, 8, 10]
    assert len(out["knot_velocities"]) == 2


def test_samples_csv_and_plot(tmp_path):
    csv, png = tmp_path / "samples.csv", tmp_path / "fig.png"
    out = run_json(*WORKED, "--method", "lspb", "--out", str(csv), "--rate", "1000", "--plot", str(png))
    assert out["samples_written"] == 10001
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    assert data.shape == (10001, 4)
    np.testing.assert_allclose(data[[0, -1], 1], [10, 40], atol=1e-9)
    np.testing.assert_allclose(np.diff(data[:, 0]), 1e-3, atol=1e-12)
    assert png.stat().st_size > 10_000
    assert not list(tmp_path.glob(".*"))  # no temporary files left by the atomic writes


def test_table_output():
    r = run(*WORKED, "--method", "lspb", "--exact-via")
    assert r.exit_code == 0, r.output
    text = " ".join(r.stdout.split())
    assert "passes through the points" in text and "peak velocity (deg/s)" in text


def test_polynomial_warning_on_stderr_and_json(capsys):
    t = ",".join(str(x) for x in range(16))
    q = ",".join(str(np.sin(x)) for x in range(16))
    with pytest.raises(SystemExit) as info:
        main(["interpolate", "--t", t, "--q", q, "--method", "polynomial", "--json"])
    stdout, stderr = capsys.readouterr()
    proc = SimpleNamespace(returncode=info.value.code, stdout=stdout, stderr=stderr)
    assert proc.returncode == 0, proc.stderr
    assert "motionstack: warning: polynomial: the Vandermonde system of 16 knots" in proc.stderr
    assert "condition number" in json.loads(proc.stdout)["warnings"][0]


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--t", "0,2,2,8,10", "--q", "10,20,0,30,40"], "knot 2 has times[2] = 2.0 <= times[1] = 2.0"),
        (["--t", "0,1", "--q", "1"], "at least 2 knots"),
        (["--t", "0,1,2", "--q", "0,1,x"], "`--q (joint 1)` item 2 is not a number"),
        (["--t", "0,1,2", "--q", "0,1,2", "--q", "0,1"], "every `--q` needs the same number of knots"),
        (["--t", "0,1,2", "--q", "0,1,2", "--bc", "periodic"], "periodic ends need the last point equal to the first"),
        (["--t", "0,1,2", "--q", "0,1,2", "--method", "bezier"], "choose one of: polynomial, cubic"),
        (["--q", "0,1,2"], "`times` may be omitted only when `limits`"),
        (["--t", "0,1,2", "--q", "0,1,2", "--method", "cubic", "--v", "0,3,0", "--vmax", "1", "--amax", "1"], "no timing can meet"),
        (["--t", "0,1,2", "--q", "0,1,2", "--method", "tvp", "--exact-via"], "`--exact-via` applies to method 'lspb'"),
        (["--t", "0,1,2", "--q", "0,1,2", "--rate", "0"], "`--rate` must be finite and > 0"),
    ],
)
def test_errors_exit_2_with_one_line(args, fragment, capsys):
    with pytest.raises(SystemExit) as info:
        main(["interpolate", *args])
    assert info.value.code == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("motionstack: error: ")
    assert fragment in lines[0]
