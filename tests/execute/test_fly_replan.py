"""MOVEFLY between joint motions: re-planned from the moving state where that is faster (issue 16)."""

from __future__ import annotations

import numpy as np
import pytest

from motionstack import InvalidInput, JointLimits
from motionstack.execute import ExecutionSettings, run_program_file, sample_timeline
from motionstack.execute.fly_replan import TruncatedTrajectory
from motionstack.joint import point_to_point
from motionstack.program import JointTarget
from motionstack.robot import load_robot

PUMA = load_robot("puma560")
QA = np.array([0.0, -0.5, 0.3, 0.0, 0.8, 0.0])
QB = np.array([0.5, -0.3, 0.2, 0.2, 0.9, 0.1])
QC = np.array([0.9, -0.2, 0.1, 0.3, 1.0, 0.2])
QD = np.array([0.2, -0.6, 0.5, -0.2, 0.6, -0.1])
POSITIONS = {"a": JointTarget(QA), "b": JointTarget(QB), "c": JointTarget(QC), "d": JointTarget(QD)}
LIMIT_RTOL = 1e-9
MICRO = 1e-3  # s


def program(tmp_path, body: str, mode: str):
    prog = tmp_path / "fly.pdl"
    prog.write_text("PROGRAM t\nVAR\n  a, b, c, d : JOINTPOS\nBEGIN\n" + body + "END t\n")
    return run_program_file(PUMA, prog, positions=POSITIONS, settings=ExecutionSettings(simulate=False, fly_mode=mode),
                            start="first")


def flies(result):
    return [e for e in result.events if e.kind == "fly"]


def test_replanned_fly_ends_earlier_than_the_superposition_by_what_it_saved(tmp_path):
    body = "  MOVE TO a\n  MOVEFLY TO b\n  MOVE TO c\n"
    fast, slow = program(tmp_path, body, "fastest"), program(tmp_path, body, "superpose")
    (ev,), (ev_slow,) = flies(fast), flies(slow)
    assert ev.detail["method"] == "replan" and ev_slow.detail["method"] == "superpose"
    assert ev.detail["overlap"] == ev_slow.detail["overlap"] > 0  # the re-plan starts where the over-fly would
    assert ev.detail["saved"] > 0.01
    assert fast.duration == pytest.approx(slow.duration - ev.detail["saved"], abs=2e-6)
    np.testing.assert_allclose(fast.samples.q[-1], QC, atol=1e-9)
    np.testing.assert_allclose(fast.samples.qd[-1], 0.0, atol=1e-9)
    assert fast.peak_fraction("velocity") <= 1 + LIMIT_RTOL and fast.peak_fraction("acceleration") <= 1 + LIMIT_RTOL


def test_replanned_fly_holds_the_limits_and_passes_continuously(tmp_path):
    res = program(tmp_path, "  MOVE TO a\n  MOVEFLY TO b\n  MOVE TO c\n", "fastest")
    first, second = res.segments[-2], res.segments[-1]
    assert isinstance(first.traj, TruncatedTrajectory) and second.t0 == pytest.approx(first.t1, abs=1e-12)
    lim = PUMA.limits
    jerk = lim.jerk if lim.jerk is not None else lim.acceleration * ExecutionSettings().jerk_factor
    # the re-planned motion, on its own samples: every limit, jerk included
    s = second.traj.sample(np.arange(0.0, second.duration, MICRO))
    assert np.all(np.abs(s.qd) <= lim.velocity * (1 + LIMIT_RTOL))
    assert np.all(np.abs(s.qdd) <= lim.acceleration * (1 + LIMIT_RTOL))
    assert np.all(np.abs(s.qddd) <= jerk * (1 + LIMIT_RTOL))
    # the whole run at 1 ms
    assert np.all(np.abs(res.samples.qd) <= lim.velocity * (1 + LIMIT_RTOL))
    assert np.all(np.abs(res.samples.qdd) <= lim.acceleration * (1 + LIMIT_RTOL))
    # continuous where one motion hands over to the other: the same state just before and after
    t = second.t0 + np.array([-1e-9, 0.0, 1e-9])
    x = sample_timeline(res.samples.q[0], res.segments, t).samples
    for arr, scale in ((x.q, 1e-8), (x.qd, 1e-7), (x.qdd, 1e-6)):
        assert np.max(np.abs(np.diff(arr, axis=0))) < scale
    assert np.max(np.abs(x.qd[1])) > 0.05  # handed over while moving
    # and at 1 ms: second differences of the positions match the accelerations (no kink)
    q, qdd = res.samples.q, res.samples.qdd
    fd = (q[2:] - 2 * q[1:-1] + q[:-2]) / MICRO**2
    assert np.max(np.abs(fd - qdd[1:-1])) < 0.05 * np.max(lim.acceleration)


def test_a_chain_of_flies_is_replanned_at_each_and_reaches_the_last_target(tmp_path):
    body = "  MOVE TO a\n  MOVEFLY TO b\n  MOVEFLY TO c\n  MOVE TO d\n"
    fast, slow = program(tmp_path, body, "fastest"), program(tmp_path, body, "superpose")
    assert [e.detail["method"] for e in flies(fast)] == ["replan", "replan"]
    assert fast.duration < slow.duration - 0.02
    np.testing.assert_allclose(fast.samples.q[-1], QD, atol=1e-9)
    assert fast.peak_fraction("velocity") <= 1 + LIMIT_RTOL and fast.peak_fraction("acceleration") <= 1 + LIMIT_RTOL


def test_a_slower_second_motion_keeps_the_superposition(tmp_path):
    """At 20 % speed the second motion's limits are below the moving state: re-planned from it,
    the motion must brake first and ends later than the superposition, which is kept."""
    res = program(tmp_path, "  MOVE TO a\n  MOVEFLY TO b\n  MOVE TO c WITH $PROG_SPD_OVR = 20\n", "fastest")
    (ev,) = flies(res)
    assert ev.detail["method"] == "superpose" and "saved" not in ev.detail
    assert not isinstance(res.segments[-2].traj, TruncatedTrajectory)
    np.testing.assert_allclose(res.samples.q[-1], QC, atol=1e-9)


def test_superpose_mode_is_the_former_over_fly(tmp_path):
    body = "  MOVE TO a\n  MOVEFLY TO b\n  MOVE TO c\n"
    res = program(tmp_path, body, "superpose")
    first, second = res.segments[-2], res.segments[-1]
    assert second.t0 == pytest.approx(first.t1 - flies(res)[0].detail["overlap"], abs=1e-6)
    np.testing.assert_array_equal(first.q1, QB)  # the first motion is whole, the second starts at b
    np.testing.assert_array_equal(second.q0, QB)


def test_truncated_trajectory_clamps_to_its_cut():
    lim = JointLimits(velocity=[1.0, 1.0], acceleration=[2.0, 2.0], jerk=[20.0, 20.0])
    traj = point_to_point([0.0, 0.0], [1.0, -1.0], limits=lim)
    cut = TruncatedTrajectory(traj, 0.4)
    assert cut.duration == 0.4 and cut.dof == 2
    s, ref = cut.sample([0.1, 0.4, 0.9]), traj.sample([0.1, 0.4, 0.4])
    np.testing.assert_array_equal(s.q, ref.q)
    np.testing.assert_array_equal(s.t, [0.1, 0.4, 0.9])
    assert TruncatedTrajectory(traj, 99.0).duration == traj.duration


def test_unknown_fly_mode_is_refused():
    with pytest.raises(InvalidInput, match="unknown `fly_mode` 'blend'; choose one of: fastest, superpose"):
        ExecutionSettings(fly_mode="blend")


def _segments(lim):
    from motionstack.execute import Segment
    from motionstack.program.instructions import SourceRef

    a = point_to_point([0.0], [1.0], limits=lim)
    b = point_to_point([1.0], [2.0], limits=lim)
    return (Segment(0.0, a, np.zeros(1), np.ones(1), SourceRef(1), "joint", True),
            Segment(0.0, b, np.ones(1), np.array([2.0]), SourceRef(2), "joint"))


def test_replan_fly_refuses_a_motion_that_breaks_a_constraint():
    from motionstack.execute.fly_replan import replan_fly
    from motionstack.limits import joint_constraints

    lim = JointLimits(velocity=[1.0], acceleration=[2.0], jerk=[20.0])
    first, second = _segments(lim)
    ok = replan_fly(first, second, 0.4, lim, micro_period=MICRO)
    assert ok is not None and ok.cut == pytest.approx(first.duration - 0.4)
    assert ok.second.duration == pytest.approx(second.duration - ok.saved, abs=1e-12)
    np.testing.assert_allclose(ok.second.sample([0.0]).qd[0], first.traj.sample([ok.cut]).qd[0], atol=1e-12)
    crawl = joint_constraints(JointLimits(velocity=[1e-3]), quantities=("velocity",))
    assert replan_fly(first, second, 0.4, lim, extra=crawl, micro_period=MICRO) is None  # the extra constraint fails
    assert replan_fly(first, second, 0.0, lim, micro_period=MICRO) is None  # no over-fly, nothing to re-plan


@pytest.mark.parametrize("mode", ["fastest", "superpose"])
def test_cli_fly_option_reaches_the_event_log(tmp_path, mode):
    import json

    from typer.testing import CliRunner

    from motionstack.cli import app

    prog = tmp_path / "fly.pdl"
    prog.write_text("PROGRAM t\nBEGIN\n  MOVE TO JNTP(0, -30, 20, 0, 45, 0)\n"
                    "  MOVEFLY TO JNTP(30, -20, 10, 10, 50, 5)\n  MOVE TO JNTP(50, -10, 5, 20, 55, 10)\nEND t\n")
    ev = tmp_path / "events.jsonl"
    r = CliRunner().invoke(app, ["run", str(prog), "--start", "first", "--no-sim", "--fly", mode, "--events", str(ev)])
    assert r.exit_code == 0, (r.output, r.exception)
    (fly,) = [e for e in map(json.loads, ev.read_text().splitlines()) if e["kind"] == "fly"]
    assert fly["method"] == ("replan" if mode == "fastest" else "superpose")


def test_cli_unknown_fly_option_is_an_error(tmp_path, capsys):
    from motionstack.cli import main

    prog = tmp_path / "p.pdl"
    prog.write_text("PROGRAM t\nBEGIN\n  MOVE TO JNTP(0, 0, 0, 0, 0, 0)\nEND t\n")
    with pytest.raises(SystemExit) as info:
        main(["run", str(prog), "--fly", "blend"])
    assert info.value.code == 2
    assert "unknown `--fly` 'blend'; choose one of: fastest, superpose" in capsys.readouterr().err
