"""Program execution respects torque limits by retiming, not by failing (issue 12).

The pack and weld programs on a PUMA 560 whose torque limits of joints 1 and 2 are cut to
15 % and 25 % (their gravity torques stay below: 0 and 0.23 of the real limits) exceed the
limits by up to 1.5× as planned: ``dynamics='check'`` fails at the program line,
``'retime'`` slows exactly the saturating motions down (``retime`` events) and every 1 ms
torque stays within its limit, ``'off'`` runs without torque checks.
"""

import json
from pathlib import Path

import numpy as np
import pytest

from motionstack import InvalidInput, ProgramError
from motionstack.cli import main
from motionstack.execute import ExecutionSettings, run_program, run_program_file
from motionstack.execute.torque_retiming import RETIME_TARGET, retime_for_torque
from motionstack.joint import point_to_point
from motionstack.limits import JointLimits
from motionstack.program import JointTarget
from motionstack.robot import load_robot

PROGRAMS = Path(__file__).resolve().parents[2] / "examples" / "programs"
PUMA = load_robot("puma560")
CUT = np.array([0.15, 0.25, 1.0, 1.0, 1.0, 1.0])
WEAK = PUMA.with_limits(JointLimits(torque=CUT * PUMA.limits.torque))
U = WEAK.limits.torque


def _pack(robot, mode, simulate=False):
    return run_program_file(robot, PROGRAMS / "pack.pdl", settings=ExecutionSettings(simulate=simulate, dynamics=mode))


def _torque_ratio(res, robot):
    return np.abs(robot.inverse_dynamics(res.samples.q, res.samples.qd, res.samples.qdd)) / robot.limits.torque


def test_check_fails_at_the_program_line():
    with pytest.raises(ProgramError) as info:
        _pack(WEAK, "check")
    assert info.value.location.line == 8 and "joint 2 torque" in str(info.value) and "retime" in str(info.value)


def test_retime_slows_down_only_the_saturating_motions():
    plain = _pack(PUMA, "retime")           # the real limits: nothing to retime
    assert not [e for e in plain.events if e.kind == "retime"]
    res = _pack(WEAK, "retime", simulate=True)
    ratio = _torque_ratio(res, WEAK)
    assert ratio.max() <= RETIME_TARGET * (1 + 1e-6)              # every 1 ms sample within its limit
    assert res.peak_fraction("torque") == pytest.approx(ratio.max(), rel=1e-9)
    assert res.peak_fraction("velocity") <= 1 + 1e-9 and res.peak_fraction("acceleration") <= 1 + 1e-9
    assert 0 < res.tracking_error["max"] < 1e-3
    retimed = [e.as_dict() for e in res.events if e.kind == "retime"]
    assert [e["line"] for e in retimed] == [8, 12, 16]
    for e, seg, before in zip(retimed, res.segments, plain.segments, strict=True):
        assert e["original_duration"] == pytest.approx(before.duration, abs=1e-6)
        assert e["duration"] == pytest.approx(seg.duration, abs=1e-6)
        assert e["factor"] > 1 and e["seconds_added"] == pytest.approx(seg.duration - before.duration, abs=2e-6)
        assert e["torque_ratio"] > 1 and e["joint"] in (1, 2)
        np.testing.assert_allclose(seg.traj.sample(seg.duration).q[0], before.q1, atol=1e-6)  # same end
    # the program clock moved by exactly the time added
    added = sum(e["seconds_added"] for e in retimed)
    assert res.duration == pytest.approx(plain.duration + added, abs=1e-5)
    json.dumps(res.summary(), allow_nan=False)


def test_retimed_motion_keeps_its_path_and_its_unsaturated_parts():
    arm = load_robot("planar2r")                                  # horizontal: no gravity
    fast = point_to_point([0.0, 0.0], [1.5, -1.0], limits=arm.limits, law="trapezoidal")
    weak = arm.with_limits(JointLimits(torque=[2.0, 1.0]))
    res = retime_for_torque(weak, fast, arm.limits)
    assert res.retimed and res.factor > 1 and res.joint == 1 and res.torque_ratio == pytest.approx(3.5386 / 2.0, rel=1e-3)  # peak τ1 / U1
    t = np.arange(0.0, res.duration, 1e-3)
    warped = res.trajectory.sample(t)
    s, sd, _, _ = res.trajectory.path_state(t)
    np.testing.assert_allclose(warped.q, fast.sample(s).q, atol=1e-12)       # the same path
    tau = weak.inverse_dynamics(warped.q, warped.qd, warped.qdd)
    assert np.max(np.abs(tau) / weak.limits.torque) <= RETIME_TARGET * (1 + 1e-6)
    assert np.max(np.abs(warped.qd) / arm.limits.velocity) <= 1 + 1e-9
    assert np.max(np.abs(warped.qdd) / arm.limits.acceleration) <= 1 + 1e-9
    assert np.all(sd <= 1 + 1e-9) and res.time_of(fast.duration) == pytest.approx(res.duration)
    assert res.report.binding.quantity in ("velocity", "torque")            # the retimed motion's own report
    assert res.report.peak_fractions()["torque"].max() == pytest.approx(RETIME_TARGET, rel=1e-3)  # of the real U
    same = retime_for_torque(arm, fast, arm.limits)                         # within the real limits
    assert not same.retimed and same.factor == 1.0 and same.trajectory is fast and same.seconds_added == 0.0
    assert same.duration == fast.duration and same.time_of(0.3) == pytest.approx(0.3)
    np.testing.assert_array_equal(same.sample([0.0, 0.2]).q, fast.sample([0.0, 0.2]).q)   # it is the motion
    assert same.report.peak_fractions()["torque"].max() == pytest.approx(same.torque_ratio, rel=1e-12)


def test_retime_for_torque_refuses_a_robot_without_torque_limits():
    fast = point_to_point([0.0, 0.0], [1.5, -1.0], limits=load_robot("planar2r").limits, law="trapezoidal")
    with pytest.raises(InvalidInput, match="scara has no dynamic model to retime for"):
        retime_for_torque(load_robot("scara"), point_to_point([0.0] * 4, [0.1] * 4, limits=load_robot("scara").limits,
                                                               law="trapezoidal"), load_robot("scara").limits)
    assert fast.duration > 0


def test_cartesian_motions_are_retimed_too():
    res = run_program_file(WEAK, PROGRAMS / "weld.pdl", settings=ExecutionSettings(simulate=False))
    kinds = {e.detail["motion"] for e in res.events if e.kind == "retime"}
    assert kinds == {"joint", "linear"}
    assert _torque_ratio(res, WEAK).max() <= RETIME_TARGET * (1 + 1e-6)


def test_off_checks_no_torques():
    res = _pack(WEAK, "off")
    assert not [e for e in res.events if e.kind == "retime"]
    assert res.peak_fraction("torque") == pytest.approx(_torque_ratio(res, WEAK).max()) and res.peak_fraction("torque") > 1.4
    assert any("not checked" in w for w in res.warnings)


def test_gravity_above_a_limit_cannot_be_retimed():
    hold = PUMA.with_limits(JointLimits(torque=[97.6, 20.0, 89.4, 24.2, 20.1, 21.3]))
    text = "PROGRAM t\nVAR\n  a : JOINTPOS\nBEGIN\n  MOVE TO a\nEND t\n"
    with pytest.raises(ProgramError) as info:
        run_program(hold, text, language="pdl2", positions={"a": JointTarget(np.array([0.0, -0.5, 0.3, 0, 0.8, 0]))},
                    start=np.array([0.0, 0.0, 0.0, 0.0, 0.4, 0.0]), settings=ExecutionSettings(simulate=False))
    assert info.value.location.line == 5 and "gravity torque of joint 2" in str(info.value)


def test_no_dynamics_retime_acts_as_check():
    scara = load_robot("scara")
    text = "PROGRAM t\nVAR\n  a : JOINTPOS\nBEGIN\n  MOVE TO a\nEND t\n"
    res = run_program(scara, text, language="pdl2", positions={"a": JointTarget(np.array([0.3, 0.8, 0.05, 0.2]))},
                      start=np.array([0.0, 0.5, 0.02, 0.0]))
    assert res.peak_fraction("torque") is None and not [e for e in res.events if e.kind == "retime"]


def test_dynamics_mode_is_validated():
    with pytest.raises(InvalidInput, match="unknown `dynamics` 'fast'; choose one of: retime, check, off"):
        ExecutionSettings(dynamics="fast")


def _main(args):
    with pytest.raises(SystemExit) as info:
        main(args)
    return info.value.code


def test_cli_dynamics_option(tmp_path, capsys):
    limits = tmp_path / "weak.yaml"
    limits.write_text(f"torque: {(CUT * PUMA.limits.torque).tolist()}\n")
    base = ["run", str(PROGRAMS / "pack.pdl"), "--limits", str(limits), "--no-sim"]
    assert _main([*base, "--json"]) == 0
    payload = json.loads(capsys.readouterr().out, parse_constant=lambda c: pytest.fail(f"non-JSON {c}"))
    assert [e["line"] for e in payload["events"] if e["kind"] == "retime"] == [8, 12, 16]
    assert payload["peak_fractions"]["torque"] <= 1
    for mode, code in (("check", 2), ("bogus", 2)):
        assert _main([*base, "--dynamics", mode]) == code
        err = capsys.readouterr().err
        assert err.count("\n") == 1
        assert ("line 8" in err) if mode == "check" else "choose one of: retime, check, off" in err
    assert _main([*base, "--dynamics", "off", "--json"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out)["peak_fractions"]["torque"] > 1 and "not checked" in captured.err
