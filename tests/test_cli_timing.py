"""The `profile` and `ptp` commands: JSON output, exit codes, figures."""

import json
import math
import shutil
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest
from typer.testing import CliRunner

from motionstack.cli import app, main

runner = CliRunner()


def run(*args):
    return runner.invoke(app, list(args))


@pytest.mark.parametrize(
    ("law", "duration"),
    [("cubic", 2.0), ("quintic", 2.5), ("harmonic", 2.0944), ("cycloidal", 2.6667)],
)
def test_profile_json_kinematic_scaling(law, duration):
    """REFERENCE §2 table through the CLI, in degrees."""
    r = run("profile", law, "--q0", "10", "--q1", "50", "--vmax", "30", "--amax", "80", "--deg", "--json")
    assert r.exit_code == 0, r.output
    out = json.loads(r.stdout)
    assert set(out) == {"law", "duration", "binding", "peak", "units"}
    assert out["units"]["peak"]["velocity"] == "deg/s"
    assert out["duration"] == pytest.approx(duration, abs=5e-4)
    assert out["binding"] == "velocity"
    assert out["peak"]["velocity"] == pytest.approx(30.0, rel=1e-6)
    assert out["peak"]["acceleration"] <= 80.0 * (1 + 1e-9)


def test_profile_with_duration_and_boundary_velocities():
    r = run("profile", "quintic", "--q0", "0", "--q1", "1", "--v0", "0.5", "--duration", "2", "--json")
    out = json.loads(r.stdout)
    assert out["binding"] == "duration" and out["duration"] == 2.0


def test_profile_double_s_binding_jerk():
    r = run("profile", "double_s", "--q0", "0", "--q1", "0.001", "--vmax", "2", "--amax", "5", "--jmax", "50", "--json")
    out = json.loads(r.stdout)
    assert out["binding"] == "jerk"
    assert out["duration"] == pytest.approx(4 * (0.001 / 100) ** (1 / 3), rel=1e-12)


def test_profile_table_and_plot(tmp_path):
    png = tmp_path / "p.png"
    r = run("profile", "trapezoidal", "--q0", "0", "--q1", "30", "--duration", "4", "--plot", str(png))
    assert r.exit_code == 0
    assert "duration (s)" in r.stdout
    assert png.stat().st_size > 10_000
    assert not list(tmp_path.glob(".p.png*"))  # the temporary file was renamed


def test_ptp_json():
    r = run("ptp", "--q0", "0,0,0", "--q1", "1,-2,0.5", "--vmax", "2", "--amax", "5", "--jmax", "50", "--json")
    out = json.loads(r.stdout)
    assert out["sync"] == "phase"
    assert out["duration"] == pytest.approx(2 / 2 + 2 / 5 + 5 / 50, rel=1e-12)
    assert out["peak"]["velocity"] == pytest.approx([1.0, 2.0, 0.5], rel=1e-9)


def test_ptp_degrees_per_joint_limits():
    r = run("ptp", "--q0", "0,0", "--q1", "90,45", "--vmax", "90,30", "--amax", "180", "--law", "trapezoidal", "--deg", "--json")
    out = json.loads(r.stdout)
    assert out["binding_joint"] == 2      # joints are numbered from 1, as in the text output
    assert max(out["peak"]["velocity"][1] / 30, out["peak"]["acceleration"][1] / 180) == pytest.approx(1.0, rel=1e-6)


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["profile", "cubic", "--q0", "0", "--q1", "1", "--vmax", "-1", "--amax", "1"], "`velocity[0]` must be finite and > 0"),
        (["profile", "sine", "--q0", "0", "--q1", "1", "--duration", "1"], "unknown `law` 'sine'"),
        (["profile", "cubic", "--q0", "0", "--q1", "1"], "give `duration`"),
        (["profile", "cubic", "--q0", "0", "--q1", "1", "--vmax", "1"], "give both `--vmax` and `--amax`"),
        (["ptp", "--q0", "0,0", "--q1", "1", "--duration", "1"], "`--q1` needs 2 value(s)"),
        (["ptp", "--q0", "0,a", "--q1", "1,1", "--duration", "1"], "`--q0` item 1 is not a number"),
        (["ptp", "--q0", "0,0", "--q1", "1,1", "--vmax", "1,2,3", "--amax", "1"], "`--vmax` needs 1 or 2 values"),
        (["profile", "double_s", "--q0", "0", "--q1", "1", "--vmax", "1", "--amax", "1", "--jmax", "1", "--duration", "0.1"], "shorter than"),
    ],
)
def test_bad_input_exits_2_with_one_line(args, fragment, capsys):
    with pytest.raises(SystemExit) as info:
        main(args)
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("motionstack: error: ")
    assert fragment in err
    assert "Traceback" not in err


def _console_script() -> str:
    """The installed ``motionstack`` script beside this interpreter (or on the PATH)."""
    beside = Path(sys.executable).with_name("motionstack")
    found = str(beside) if beside.exists() else shutil.which("motionstack")
    if found is None:
        pytest.skip("the `motionstack` console script is not installed (pip install -e .)")
    return found


def test_console_script_runs_as_a_process():
    """The one smoke test of the installed console script in a real process (the rest run in-process)."""
    proc = subprocess.run(
        [_console_script(), "profile", "cycloidal", "--q0", "0", "--q1", "1", "--duration", "1", "--json"],
        capture_output=True, text=True, check=True,
    )
    assert json.loads(proc.stdout)["peak"]["velocity"] == pytest.approx(2.0, rel=1e-6)
    bad = subprocess.run([_console_script(), "profile", "cubic", "--q0", "nan", "--q1", "1", "--duration", "1"],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "must be finite" in bad.stderr and "Traceback" not in bad.stderr
    assert math.isfinite(1.0)


def _main(args, capsys) -> SimpleNamespace:
    """``motionstack ARGS`` in this process: returncode, stdout, stderr (as a process would give)."""
    with pytest.raises(SystemExit) as info:
        main(list(args))
    out, err = capsys.readouterr()
    return SimpleNamespace(returncode=info.value.code, stdout=out, stderr=err)


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["ptp", "--q0", "0", "--q1", "1e308", "--duration", "1", "--law", "quintic"], "`q1 − q0` is too large for `duration`"),
        (["profile", "cubic", "--q0", "0", "--q1", "1", "--duration", "1e-300"], "`q1 − q0` is too large for `duration`"),
        (["profile", "trapezoidal", "--q0", "0", "--q1", "1", "--duration", "1e-300"], "`duration` is too short"),
    ],
)
def test_overflow_is_a_one_line_error(args, fragment, capsys):
    proc = _main(args, capsys)
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and proc.stderr.startswith("motionstack: error: ")
    assert fragment in proc.stderr and "inf" not in proc.stdout


@pytest.mark.parametrize(
    "args",
    [
        ["ptp", "--q0", "0,0", "--q1", "1,1", "--vmax", "1", "--amax", "1", "--jmax", "1", "--law", "trapezoidal", "--json"],
        ["ptp", "--q0", "0,0", "--q1", "1,0.3", "--vmax", "1", "--amax", "1", "--jmax", "1", "--law", "trapezoidal",
         "--sync", "time", "--json"],
        ["profile", "trapezoidal", "--q0", "0", "--q1", "1", "--vmax", "1", "--amax", "1", "--jmax", "1", "--json"],
    ],
)
def test_trapezoidal_with_jerk_limit_warns_on_one_line(args, capsys):
    """Issue 10 #8: the CLI prints the LimitWarning the API emits (phase or time synchronised)."""
    proc = _main(args, capsys)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr.count("\n") == 1 and proc.stderr.startswith("motionstack: warning: ")
    assert "jerk limit holds inside the polynomial pieces only" in proc.stderr and "double_s" in proc.stderr
    assert json.loads(proc.stdout)["law"] == "trapezoidal"


def test_trapezoidal_with_jerk_limit_warns_in_the_api():
    from motionstack import JointLimits
    from motionstack.errors import LimitWarning
    from motionstack.joint import point_to_point

    lim = JointLimits(velocity=1.0, acceleration=1.0, jerk=1.0)
    with pytest.warns(LimitWarning, match="acceleration steps by 1 at t = 0 s"):
        point_to_point([0.0, 0.0], [1.0, 1.0], limits=lim, law="trapezoidal")  # phase synchronised
    with pytest.warns(LimitWarning, match="jerk limit"):
        point_to_point([0.0, 0.0], [1.0, 0.3], limits=lim, law="trapezoidal", sync="time")
