"""`motionstack mobile accessibility|plan|track`: JSON fields, CSV columns, one-line errors."""

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from motionstack.cli import app, main
from motionstack.spatial import angle_difference

runner = CliRunner()


def run(*args):
    return runner.invoke(app, ["mobile", *args], catch_exceptions=False)


@pytest.mark.parametrize("model, rank", [("unicycle", 3), ("diffdrive", 3), ("car", 4), ("car-fd", 4), ("rhombic", 3)])
def test_accessibility_json(model, rank):
    out = json.loads(run("accessibility", "--model", model, "--json").stdout)
    assert set(out) == {"model", "rank", "dimension", "holonomic", "brackets"}
    assert (out["model"], out["rank"], out["holonomic"]) == (model, rank, False)


def test_accessibility_table_shows_brackets():
    assert "[g1,g2]" in run("accessibility", "--model", "unicycle").stdout


def test_plan_json_and_csv(tmp_path):
    csv = tmp_path / "plan.csv"
    res = run("plan", "--model", "car", "--from", "1,1,90,0", "--to", "4,4,-180,0", "--deg", "--vmax", "1",
              "--steering-rate", "1", "--json", "--out", str(csv))
    out = json.loads(res.stdout)
    assert set(out) == {"duration", "length", "final_state", "max_v", "max_omega", "max_steering", "units"}
    assert out["units"]["max_v"] == "m/s" and out["units"]["final_state"] == ["m", "m", "rad", "rad"]
    x, y, theta, phi = out["final_state"]
    np.testing.assert_allclose([x, y, phi], [4.0, 4.0, 0.0], atol=1e-9)
    # the goal heading -π is reached on the circle: compared modulo 2π, reported canonically
    assert abs(float(angle_difference(theta, -np.pi))) < 1e-9
    assert -np.pi < theta <= np.pi
    assert max(out["max_v"] / 1.0, out["max_omega"] / 1.0) == pytest.approx(1.0, abs=1e-5)
    header = csv.read_text().splitlines()[0].split(",")
    assert header == ["time_s", "x_m", "y_m", "theta_deg", "phi_deg", "v_m_per_s", "omega_deg_per_s"]
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    assert data[0, 3] == pytest.approx(90.0) and data[-1, 0] == pytest.approx(out["duration"])


def test_plan_reverse_radians_header(tmp_path):
    csv = tmp_path / "p.csv"
    out = json.loads(run("plan", "--model", "unicycle", "--from", "1,1,0", "--to", "4,4,0", "--reverse",
                         "--timing", "optimal", "--json", "--out", str(csv)).stdout)
    np.testing.assert_allclose(out["final_state"][:3], [4, 4, 0], atol=1e-9)
    assert csv.read_text().splitlines()[0].split(",")[3] == "theta_rad"
    assert np.all(np.loadtxt(csv, delimiter=",", skiprows=1)[1:-1, 5] < 0)


def test_plan_yaw_rate_bound():
    """A unicycle's ω is its yaw rate (`--yaw-rate`, default 1 rad/s); the binding bound is reached."""
    out = json.loads(run("plan", "--model", "unicycle", "--from", "0,0,0", "--to", "2,2,90", "--deg",
                         "--vmax", "10", "--yaw-rate", "0.5", "--json").stdout)
    assert out["max_omega"] == pytest.approx(0.5, rel=1e-5) and out["max_v"] < 10.0
    default = json.loads(run("plan", "--model", "unicycle", "--from", "0,0,0", "--to", "2,2,90", "--deg",
                             "--vmax", "10", "--json").stdout)
    assert default["max_omega"] == pytest.approx(1.0, rel=1e-5)


def test_track_json_and_plot(tmp_path):
    png = tmp_path / "t.png"
    out = json.loads(run("track", "--model", "car", "--reference", "ellipse", "--offset", "0.2",
                         "--perturb", "offset=0.2,noise=0.01,slip=0.05", "--seed", "3", "--duration", "4",
                         "--json", "--plot", str(png)).stdout)
    assert set(out) == {"rms_error", "max_error", "final_error", "settled_time", "units"}
    assert out["units"]["max_error"] == "m"
    assert out["max_error"] == pytest.approx(0.2, rel=1e-6) and out["final_error"] < 0.1
    assert png.stat().st_size > 10_000


def test_track_a_planned_csv(tmp_path):
    csv = tmp_path / "plan.csv"
    run("plan", "--model", "unicycle", "--from", "1,1,0", "--to", "4,4,0", "--out", str(csv))
    out = json.loads(run("track", "--model", "unicycle", "--reference", str(csv), "--perturb", "offset=0.1",
                         "--json").stdout)
    assert out["max_error"] == pytest.approx(0.1, rel=1e-6) and out["final_error"] < 0.01


@pytest.mark.parametrize("args, fragment", [
    (["plan", "--model", "car", "--wheelbase", "-1", "--from", "0,0,0", "--to", "2,0,0"], "`wheelbase` must be finite and > 0"),
    (["plan", "--model", "car", "--vmax", "0", "--from", "0,0,0", "--to", "2,0,0"], "`--vmax` must be finite and > 0"),
    (["plan", "--period", "0"], "`--period` must be finite and > 0"),
    (["plan", "--model", "unicycle", "--steering-rate", "1"], "`--steering-rate` applies to car and car-fd"),
    (["plan", "--model", "boat"], "unknown `model` 'boat'"),
    (["plan", "--from", "0,0", "--to", "1,0,0"], "`--from` needs x,y,θ"),
    (["track", "--model", "car", "--wheelbase", "3", "--reference", "circle", "--duration", "2"], None),
    (["track", "--reference", "spiral"], "unknown `--reference` 'spiral'"),
    (["track", "--perturb", "drift=1"], "`--perturb` item 'drift=1'"),
])
def test_bad_inputs_one_line_exit_2(args, fragment, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["mobile", *args, "--json"] if args[0] == "track" else ["mobile", *args])
    err = capsys.readouterr().err
    if fragment is None:      # a car with a 3 m wheelbase on a 5 m circle can track it
        assert exc.value.code in (0, None), err
        return
    assert exc.value.code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0] and "Traceback" not in err
