"""The program executor on instruction streams (independent of the language front ends)."""

import numpy as np
import pytest

from motionstack import ProgramError
from motionstack.execute import ExecutionSettings, execute_instructions, sample_timeline
from motionstack.joint import point_to_point
from motionstack.limits import JointLimits
from motionstack.program import instructions as ins
from motionstack.robot import load_robot

PUMA = load_robot("puma560")
HOME = np.array([0.0, -0.5, 0.3, 0.0, 0.8, 0.0])
QA = np.array([0.5, -0.3, 0.2, 0.2, 0.9, 0.1])
QB = np.array([0.9, -0.2, 0.1, 0.3, 1.0, 0.2])
FAST = ExecutionSettings(simulate=False)


class ScriptedIO:
    """Input 1 turns on at 0.5 s; outputs are logged."""

    def __init__(self):
        self.writes = []

    def read(self, n, t):
        return t >= 0.5

    def wait_until(self, n, value, t, timeout, source):
        return max(t, 0.5)

    def write(self, n, value, t):
        self.writes.append((n, value, t))


def src(n):
    return ins.SourceRef(n, 1, f"statement {n}")


def run(moves, settings=FAST, io=None):
    def factory(clock):
        yield ins.CycleStart(0, src(1))
        yield from moves

    return execute_instructions(PUMA, factory, io=io or ScriptedIO(), settings=settings, start="first")


def at(result, t):
    """The commanded state at exactly time ``t`` (not just the nearest 1 ms sample)."""
    s = sample_timeline(result.samples.q[0], result.segments, np.array([t])).samples
    return s.q[0], s.qd[0]


def test_non_fly_move_ends_at_its_target_at_rest():
    res = run([ins.Move("joint", ins.JointTarget(HOME), src(2)), ins.Move("joint", ins.JointTarget(QA), src(3)),
               ins.Move("joint", ins.JointTarget(QB), src(4))])
    end_a = next(e.t for e in res.events if e.kind == "move_end" and e.line == 3)
    q, qd = at(res, end_a)
    np.testing.assert_allclose(q, QA, atol=1e-9)
    np.testing.assert_allclose(qd, 0.0, atol=1e-9)
    np.testing.assert_allclose(res.samples.q[-1], QB, atol=1e-9)
    assert res.samples.t[1] - res.samples.t[0] == pytest.approx(1e-3)


def test_movefly_is_faster_and_does_not_stop_at_the_fly_point():
    stop = run([ins.Move("joint", ins.JointTarget(HOME), src(2)), ins.Move("joint", ins.JointTarget(QA), src(3)),
                ins.Move("joint", ins.JointTarget(QB), src(4))])
    fly = run([ins.Move("joint", ins.JointTarget(HOME), src(2)), ins.Move("joint", ins.JointTarget(QA), src(3), fly=True),
               ins.Move("joint", ins.JointTarget(QB), src(4))])
    assert fly.duration < stop.duration - 0.05
    fly_event = next(e for e in fly.events if e.kind == "fly")
    assert fly_event.line == 3 and fly_event.detail["overlap"] > 0
    _, qd = at(fly, fly_event.t)
    assert np.max(np.abs(qd)) > 0.05  # still moving where it passes the fly point
    np.testing.assert_allclose(fly.samples.q[-1], QB, atol=1e-9)
    lim = PUMA.limits
    assert np.all(np.abs(fly.samples.qd) <= lim.velocity * (1 + 1e-9))
    assert np.all(np.abs(fly.samples.qdd) <= lim.acceleration * (1 + 1e-9))


def test_speed_override_lengthens_joint_moves_by_the_law_scaling():
    """WITH $PROG_SPD_OVR = 50: a velocity-bound double-S joint move takes longer."""
    far = HOME + np.array([2.5, 0.0, 0.0, 0.0, 0.0, 0.0])
    lim = PUMA.limits
    for override in (1.0, 0.5):
        res = run([ins.Move("joint", ins.JointTarget(HOME), src(2)),
                   ins.Move("joint", ins.JointTarget(far), src(3), speed_override=override)])
        scaled = JointLimits(velocity=lim.velocity * override, acceleration=lim.acceleration,
                             jerk=lim.acceleration * FAST.jerk_factor)
        expected = point_to_point(HOME, far, limits=scaled, law="double_s").duration
        v, a, j = lim.velocity[0] * override, lim.acceleration[0], lim.acceleration[0] * FAST.jerk_factor
        assert expected == pytest.approx(2.5 / v + v / a + a / j, rel=1e-12)  # velocity-bound double-S
        assert res.segments[-1].duration == pytest.approx(expected, rel=1e-12)
        assert res.peak_fraction("velocity") <= override * (1 + 1e-9)


def test_linear_and_circular_moves_follow_the_path():
    T_a = PUMA.fk(QA)
    res = run([
        ins.Move("joint", ins.JointTarget(QA), src(2)),
        ins.Move("linear", ins.RelativeTarget(np.array([0.05, 0.0, -0.05]), "base"), src(3), cartesian={"linear_velocity": 0.3}),
        ins.Move("circular", ins.PoseTarget(T_a), src(4), vias=(ins.RelativeTarget(np.array([0.05, 0.05, 0.0]), "base"),)),
    ])
    end_lin = next(e.t for e in res.events if e.kind == "move_end" and e.line == 3)
    q, _ = at(res, end_lin)
    np.testing.assert_allclose(PUMA.fk(q)[:3, 3], T_a[:3, 3] + [0.05, 0.0, -0.05], atol=1e-6)
    np.testing.assert_allclose(PUMA.fk(res.samples.q[-1]), T_a, atol=1e-6)


def test_waits_hands_outputs_and_cycle_times():
    io = ScriptedIO()
    moves = [ins.Move("joint", ins.JointTarget(HOME), src(2)), ins.Hand(1, "open", src(3)),
             ins.WaitFor(1, True, src(4)), ins.SetOutput(3, True, src(5)), ins.Delay(0.25, src(6)),
             ins.Move("joint", ins.JointTarget(QA), src(7))]
    res = run(moves, io=io)
    kinds = [(e.kind, e.line) for e in res.events]
    assert ("hand", 3) in kinds and ("wait", 4) in kinds and ("io", 5) in kinds
    start = next(e.t for e in res.events if e.kind == "move_start" and e.line == 7)
    assert start == pytest.approx(0.5 + 0.25)  # the wait ended at 0.5 s, then the delay
    assert io.writes == [(3, True, 0.5)]
    assert res.cycle_times == (pytest.approx(res.duration),)


def test_controller_simulation_tracks_closely():
    res = run([ins.Move("joint", ins.JointTarget(HOME), src(2)), ins.Move("joint", ins.JointTarget(QB), src(3))],
              settings=ExecutionSettings())
    assert res.controller is not None
    assert 0 < res.tracking_error["max"] < 5e-3
    assert 0 < res.peak_fraction("torque") <= 1


def test_limit_problems_are_reported_at_the_program_line():
    far = np.array([0.0, -0.5, 0.3, 0.0, 0.8, 9.0])  # beyond joint 6's range
    with pytest.raises(ProgramError) as info:
        run([ins.Move("joint", ins.JointTarget(HOME), src(2)), ins.Move("joint", ins.JointTarget(far), src(7))])
    assert info.value.location.line == 7 and "outside the joint range" in str(info.value)
    with pytest.raises(ProgramError) as info:
        run([ins.Move("joint", ins.JointTarget(HOME), src(2)),
             ins.Move("circular", ins.PoseTarget(PUMA.fk(QA)), src(9))])
    assert info.value.location.line == 9 and "VIA" in str(info.value)
    unreachable = PUMA.fk(HOME)
    unreachable[:3, 3] = [3.0, 0.0, 0.0]
    with pytest.raises(ProgramError) as info:
        run([ins.Move("joint", ins.JointTarget(HOME), src(2)), ins.Move("joint", ins.PoseTarget(unreachable), src(4))])
    assert info.value.location.line == 4 and "unreachable" in str(info.value)


def test_al_via_duration_rules():
    """004 §5.7: `with duration = 6*seconds` splits the total; `where duration = 3*seconds` fixes the first."""
    vias = (ins.JointTarget(QA),)
    total = run([ins.Move("joint", ins.JointTarget(HOME), src(2)),
                 ins.Move("joint", ins.JointTarget(QB), src(3), vias=vias, duration=6.0)])
    seg = total.segments[-1]
    assert seg.duration == pytest.approx(6.0)
    first = run([ins.Move("joint", ins.JointTarget(HOME), src(2)),
                 ins.Move("joint", ins.JointTarget(QB), src(3), vias=vias, first_duration=3.0)])
    seg = first.segments[-1]
    knot_t = seg.traj.knot_times if hasattr(seg.traj, "knot_times") else None
    if knot_t is not None:
        assert knot_t[1] - knot_t[0] == pytest.approx(3.0)
    q_via, _ = at(first, seg.t0 + 3.0)
    np.testing.assert_allclose(q_via, QA, atol=1e-6)
