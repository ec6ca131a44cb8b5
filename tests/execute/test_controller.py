"""Issue 10 #1: the axis-controller simulation is stable on every model or says why not."""

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from motionstack import InvalidInput, ProgramError
from motionstack.cli import app, main
from motionstack.execute import (
    CONTROL_LAWS,
    ControllerDiverged,
    ControllerGains,
    ExecutionSettings,
    run_program,
    simulate_axes,
)
from motionstack.joint import point_to_point
from motionstack.program.instructions import JointTarget
from motionstack.robot import load_robot

MOVES = {  # a brisk joint move per model with dynamics (start, goal), rad
    "puma560": ([0.0, -0.6, 0.3, 0.0, 0.9, 0.0], [0.8, -0.2, -0.2, 0.6, 0.4, 0.9]),
    "ur5": ([0.0, -1.2, 1.3, -1.6, -1.57, 0.0], [0.8, -0.7, 0.8, -1.0, -1.0, 0.8]),
    "planar2r": ([0.3, 1.2], [1.3, 0.2]),
    "planar3r": ([0.3, 1.0, -0.6], [1.3, 0.2, 0.4]),
}


def _desired(name):
    arm = load_robot(name)
    q0, q1 = (np.array(x) for x in MOVES[name])
    traj = point_to_point(q0, q1, limits=arm.limits, law="quintic")
    return arm, traj.sample(np.arange(0.0, traj.duration, 1e-3))


def json_strict(text):
    def no_constants(name):
        raise ValueError(f"invalid JSON constant {name}")

    return json.loads(text, parse_constant=no_constants)


def test_law_choices_are_validated():
    assert CONTROL_LAWS == ("computed_torque", "pid")
    with pytest.raises(InvalidInput, match="unknown `law` 'PID'; choose one of: computed_torque, pid"):
        ControllerGains(law="PID")
    for bad in ({"bandwidth": 0.0}, {"bandwidth": float("nan")}, {"zeta": -1.0}, {"ki_ratio": -0.1},
                {"ki_ratio": 2.5}, {"error_bound": 0.0}):
        with pytest.raises(InvalidInput):
            ControllerGains(**bad)
    assert ControllerGains(bandwidth=5.0).omega == pytest.approx(10 * np.pi)
    with pytest.raises(InvalidInput, match="ControllerGains"):
        ExecutionSettings(gains="pid")


@pytest.mark.parametrize("name", list(MOVES))
def test_default_controller_tracks_every_model(name):
    """Computed torque (the default) tracks within 1 mrad on light and heavy arms alike."""
    arm, desired = _desired(name)
    res = simulate_axes(arm, desired)
    assert np.all(np.isfinite(res.q)) and np.all(np.isfinite(res.tau))
    assert 0 < float(np.max(res.max_error)) < 1e-3
    # a higher bandwidth tracks more closely
    stiff = simulate_axes(arm, desired, gains=ControllerGains(bandwidth=20.0))
    assert np.max(stiff.max_error) < np.max(res.max_error)


def test_pid_is_inertia_scaled_and_tracks_where_the_coupling_allows():
    arm, desired = _desired("puma560")
    res = simulate_axes(arm, desired, gains=ControllerGains(law="pid"))
    assert float(np.max(res.max_error)) < 5e-3


def test_divergence_is_an_error_naming_time_and_joint():
    """Decentralised PID on planar3r: the light, coupled last links make the 1 kHz loop diverge."""
    arm, desired = _desired("planar3r")
    with pytest.raises(ControllerDiverged) as info:
        simulate_axes(arm, desired, gains=ControllerGains(law="pid"))
    exc = info.value
    assert 1 <= exc.joint <= 3 and 0 < exc.time < desired.t[-1]
    assert f"joint {exc.joint}" in str(exc) and "t = " in str(exc)


def test_divergence_in_a_program_is_a_located_program_error():
    text = "PROGRAM t\nVAR\n  a, b : JOINTPOS\nBEGIN\n  MOVE TO a\n  MOVE TO b\nEND t\n"
    q0, q1 = (np.array(x) for x in MOVES["planar3r"])
    with pytest.raises(ProgramError) as info:
        run_program(load_robot("planar3r"), text, language="pdl2", start=q0,
                    positions={"a": JointTarget(q1), "b": JointTarget(q0)},
                    settings=ExecutionSettings(gains=ControllerGains(law="pid")))
    assert info.value.location.line in (5, 6) and info.value.location.column is not None and "diverged: joint" in str(info.value)


def test_bandwidth_too_high_for_the_period():
    arm, desired = _desired("planar2r")
    with pytest.raises(InvalidInput, match="too high for the controller period"):
        simulate_axes(arm, desired, gains=ControllerGains(bandwidth=200.0))


def _program(tmp_path):
    prog = tmp_path / "two.pdl"
    prog.write_text("PROGRAM two\nVAR\n  a, b : JOINTPOS\nBEGIN\n  MOVE TO a\n  MOVE TO b\nEND two\n")
    (tmp_path / "two_positions.yaml").write_text("a: {joints: [60, 20]}\nb: {joints: [10, 70]}\n")
    return prog


@pytest.mark.parametrize(("controller", "bandwidth"), [("computed_torque", "10"), ("pid", "8")])
def test_cli_run_controller_options_and_strict_json(tmp_path, controller, bandwidth):
    """The issue's reproducer: planar2r tracked NaN with exit 0; now finite, valid JSON."""
    r = CliRunner().invoke(app, ["run", str(_program(tmp_path)), "--robot", "planar2r", "--start", "0,90",
                                 "--deg", "--controller", controller, "--bandwidth", bandwidth, "--json"])
    assert r.exit_code == 0, r.output
    payload = json_strict(r.stdout)
    te = payload["tracking_error"]["max"]
    assert te is not None and 0 < te < (5e-3 if controller == "computed_torque" else 0.05)
    assert 0 < payload["peak_fractions"]["torque"] <= 1


def test_cli_run_rejects_an_unknown_controller(tmp_path, capsys):
    with pytest.raises(SystemExit) as info:
        main(["run", str(_program(tmp_path)), "--robot", "planar2r", "--start", "0,1.5", "--controller", "PID"])
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "choose one of: computed_torque, pid" in err


def test_json_without_a_dynamic_model_has_null_not_nan(tmp_path):
    """Issue 10 #2: SCARA has no dynamics: torque peak and tracking error are null."""
    prog = tmp_path / "s.pdl"
    prog.write_text("PROGRAM s\nVAR\n  a : JOINTPOS\nBEGIN\n  MOVE TO a\nEND s\n")
    (tmp_path / "s_positions.yaml").write_text("a: {joints: [20, 40, 50, 10]}\n")
    r = CliRunner().invoke(app, ["run", str(prog), "--robot", "scara", "--start", "0,0.5,0.02,0", "--json"])
    assert r.exit_code == 0, r.output
    payload = json_strict(r.stdout)
    assert payload["peak_fractions"]["torque"] is None and payload["tracking_error"]["max"] is None
    r = CliRunner().invoke(app, ["run", str(prog), "--robot", "scara", "--start", "0,0.5,0.02,0"])
    assert r.exit_code == 0 and "—" in r.stdout
