"""OnlineGenerator: jerk-limited online generation, one control cycle at a time (issue 16).

Peers: Ruckig's ``Ruckig(dof, period).update`` (durations, cycles, states without
synchronisation); the offline ``point_to_point`` with boundary states (the same motion
when the target stands still).
"""

from __future__ import annotations

import numpy as np
import pytest

from motionstack import InvalidInput, JointLimits, LimitViolation
from motionstack.joint import MotionState, OnlineGenerator, OnlineStep, point_to_point
from motionstack.joint import online as online_module

DT = 1e-3  # s, the control period
LIMIT_RTOL = 1e-9  # relative: limits held to rounding
JERK_RTOL = 1e-6  # relative: jerk from finite differences of 1 ms accelerations
STATE_ATOL = 1e-11  # rad, rad/s, rad/s²: the same motion evaluated two ways
RUCKIG_ATOL = 1e-9  # the same per-joint profiles as Ruckig's
DURATION_ATOL = 1e-9  # s

V = np.array([2.0, 1.5, 3.0])
A = np.array([5.0, 4.0, 8.0])
J = np.array([50.0, 40.0, 100.0])
LIM = JointLimits(velocity=V, acceleration=A, jerk=J)


def sinusoid(t: float) -> MotionState:
    """A target moving on a sinusoid (position, velocity, acceleration consistent), within the limits."""
    amp, w, c = np.array([0.4, 0.3, 0.5]), np.array([1.5, 2.0, 1.0]), np.array([0.3, -0.2, 0.1])
    return MotionState(c + amp * np.sin(w * t), amp * w * np.cos(w * t), -amp * w * w * np.sin(w * t))


def run(otg: OnlineGenerator, state: MotionState, target, cycles: int) -> tuple[np.ndarray, list[OnlineStep]]:
    """States (cycles + 1, 3, dof) from ``state`` on; ``target(k)`` the target of cycle k."""
    states, steps = [state], []
    for k in range(cycles):
        step = otg.update(state, target(k))
        state = step.state
        states.append(state)
        steps.append(step)
    return np.array([[s.position, s.velocity, s.acceleration] for s in states]), steps


def assert_within_limits(x: np.ndarray) -> None:
    assert np.all(np.abs(x[:, 1]) <= V * (1 + LIMIT_RTOL))
    assert np.all(np.abs(x[:, 2]) <= A * (1 + LIMIT_RTOL))
    jerk = np.diff(x[:, 2], axis=0) / DT
    assert np.all(np.abs(jerk) <= J * (1 + JERK_RTOL))


def assert_continuous(x: np.ndarray) -> None:
    """Consecutive states are joined by a motion whose jerk stays within ±J (Taylor bounds)."""
    p, v, a = x[:-1, 0], x[:-1, 1], x[:-1, 2]
    dp = x[1:, 0] - (p + v * DT + 0.5 * a * DT**2)
    dv = x[1:, 1] - (v + a * DT)
    da = x[1:, 2] - a
    assert np.all(np.abs(da) <= J * DT * (1 + JERK_RTOL))
    assert np.all(np.abs(dv) <= J * DT**2 / 2 * (1 + JERK_RTOL) + 1e-14)
    assert np.all(np.abs(dp) <= J * DT**3 / 6 * (1 + JERK_RTOL) + 1e-14)


# -- tracking a moving target -------------------------------------------------------------
def test_tracks_a_moving_target_within_the_limits_at_every_cycle():
    otg = OnlineGenerator(3, LIM, period=DT)
    x, steps = run(otg, MotionState(np.zeros(3)), lambda k: sinusoid(k * DT), 1500)
    assert otg.replans == 1500 and all(s.replanned for s in steps)  # the target moves every cycle
    assert_within_limits(x)
    assert_continuous(x)
    # it catches up: after the transient the state follows the target closely
    err = np.abs(x[-1, 0] - sinusoid(1499 * DT).position)
    assert np.max(err) < 0.05


def test_unsynchronised_tracking_equals_ruckig_state_by_state():
    ruckig = pytest.importorskip("ruckig")
    otg = OnlineGenerator(3, LIM, period=DT, sync="none")
    x, _ = run(otg, MotionState(np.zeros(3)), lambda k: sinusoid(k * DT), 800)
    gen = ruckig.Ruckig(3, DT)
    inp, out = ruckig.InputParameter(3), ruckig.OutputParameter(3)
    inp.current_position, inp.current_velocity, inp.current_acceleration = [0.0] * 3, [0.0] * 3, [0.0] * 3
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = V.tolist(), A.tolist(), J.tolist()
    inp.synchronization = ruckig.Synchronization.No
    ref = []
    for k in range(800):
        g = sinusoid(k * DT)
        inp.target_position, inp.target_velocity = g.position.tolist(), g.velocity.tolist()
        inp.target_acceleration = g.acceleration.tolist()
        gen.update(inp, out)
        out.pass_to_input(inp)
        ref.append([out.new_position, out.new_velocity, out.new_acceleration])
    np.testing.assert_allclose(x[1:], np.array(ref), rtol=0, atol=RUCKIG_ATOL)


# -- a fixed target -----------------------------------------------------------------------
START = MotionState([0.1, -0.3, 0.2], velocity=[0.8, -0.5, 1.0], acceleration=[1.0, 2.0, -3.0])
GOAL = MotionState([1.2, 0.4, -0.6], velocity=[0.3, 0.0, -0.2], acceleration=[0.0, 0.5, 0.0])


def _ruckig_fixed(ruckig, start: MotionState, goal: MotionState, sync: bool = True):
    gen = ruckig.Ruckig(3, DT)
    inp, out = ruckig.InputParameter(3), ruckig.OutputParameter(3)
    inp.current_position, inp.current_velocity = start.position.tolist(), start.velocity.tolist()
    inp.current_acceleration = start.acceleration.tolist()
    inp.target_position, inp.target_velocity = goal.position.tolist(), goal.velocity.tolist()
    inp.target_acceleration = goal.acceleration.tolist()
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = V.tolist(), A.tolist(), J.tolist()
    if not sync:
        inp.synchronization = ruckig.Synchronization.No
    cycles, states = 0, []
    while True:
        res = gen.update(inp, out)
        out.pass_to_input(inp)
        cycles += 1
        states.append([out.new_position, out.new_velocity, out.new_acceleration])
        if res == ruckig.Result.Finished:
            return cycles, out.trajectory.duration, np.array(states)
        assert res == ruckig.Result.Working


@pytest.mark.parametrize("start", [START, MotionState([0.1, -0.3, 0.2])], ids=["moving-start", "rest"])
def test_reaches_a_fixed_target_exactly_in_ruckigs_time(start):
    ruckig = pytest.importorskip("ruckig")
    cycles_ref, duration_ref, _ = _ruckig_fixed(ruckig, start, GOAL)
    otg = OnlineGenerator(3, LIM, period=DT)
    x, steps = run(otg, start, lambda k: GOAL, cycles_ref)
    assert otg.duration == pytest.approx(duration_ref, abs=DURATION_ATOL)
    reached = [s.reached for s in steps]
    assert reached.index(True) == cycles_ref - 1 and all(reached[cycles_ref - 1:])
    assert otg.replans == 1 and not any(s.replanned for s in steps[1:])  # it only advances
    t_last = cycles_ref * DT - otg.duration  # the last cycle lies this far past the end: from the target on
    expect = GOAL.position + t_last * (GOAL.velocity + 0.5 * t_last * GOAL.acceleration)
    np.testing.assert_allclose(x[-1, 0], expect, rtol=0, atol=1e-12)
    np.testing.assert_allclose(x[-1, 1], GOAL.velocity + t_last * GOAL.acceleration, rtol=0, atol=1e-12)
    assert steps[-1].time_remaining == 0.0
    assert steps[0].time_remaining == pytest.approx(duration_ref - DT, abs=DURATION_ATOL)


def test_unsynchronised_fixed_target_equals_ruckig_cycle_by_cycle():
    ruckig = pytest.importorskip("ruckig")
    cycles_ref, duration_ref, ref = _ruckig_fixed(ruckig, START, GOAL, sync=False)
    otg = OnlineGenerator(3, LIM, period=DT, sync="none")
    x, _ = run(otg, START, lambda k: GOAL, cycles_ref)
    assert otg.duration == pytest.approx(duration_ref, abs=DURATION_ATOL)
    np.testing.assert_allclose(x[1:], ref, rtol=0, atol=RUCKIG_ATOL)


def test_fixed_target_follows_the_offline_point_to_point_motion():
    otg = OnlineGenerator(3, LIM, period=DT)
    x, _ = run(otg, START, lambda k: GOAL, 1500)
    off = point_to_point(START.position, GOAL.position, limits=LIM, v0=START.velocity, a0=START.acceleration,
                         v1=GOAL.velocity, a1=GOAL.acceleration)
    assert otg.duration == pytest.approx(off.duration, abs=1e-12)
    n = int(np.floor(off.duration / DT))
    s = off.sample(np.arange(n + 1) * DT)
    np.testing.assert_allclose(x[: n + 1, 0], s.q, rtol=0, atol=STATE_ATOL)
    np.testing.assert_allclose(x[: n + 1, 1], s.qd, rtol=0, atol=STATE_ATOL)
    np.testing.assert_allclose(x[: n + 1, 2], s.qdd, rtol=0, atol=STATE_ATOL)
    # the plan held, as a trajectory, is the same motion
    np.testing.assert_allclose(otg.trajectory.sample(np.arange(n + 1) * DT).q, s.q, rtol=0, atol=STATE_ATOL)
    assert_within_limits(x[: n + 1])


def test_brake_first_start_state_comes_inside_the_limits_and_matches_ruckigs_duration():
    """|v0| above the limit and a0 pushing further: the motion brakes at the jerk limit first."""
    ruckig = pytest.importorskip("ruckig")
    start = MotionState([0.0, 0.0, 0.0], velocity=[2.6, -1.0, 3.5], acceleration=[3.0, -4.0, 0.0])
    goal = MotionState([1.5, -0.5, 1.0])
    cycles_ref, duration_ref, _ = _ruckig_fixed(ruckig, start, goal)
    otg = OnlineGenerator(3, LIM, period=DT)
    x, steps = run(otg, start, lambda k: goal, cycles_ref)
    assert otg.duration == pytest.approx(duration_ref, abs=DURATION_ATOL)
    assert steps[-1].reached and not steps[-2].reached
    np.testing.assert_allclose(x[-1, 0], goal.position, rtol=0, atol=1e-12)
    assert np.all(np.abs(np.diff(x[:, 2], axis=0)) / DT <= J * (1 + JERK_RTOL))  # jerk holds while braking
    inside = np.all(np.abs(x[:, 1]) <= V * (1 + LIMIT_RTOL), axis=1)
    first = int(np.argmax(inside))
    assert first > 0 and np.all(inside[first:])  # once inside, it stays inside
    assert np.all(np.abs(x[first:, 2]) <= A * (1 + LIMIT_RTOL))


# -- when it plans ----------------------------------------------------------------------------
def test_replans_on_a_state_off_the_prediction_not_within_the_tolerance():
    otg = OnlineGenerator(3, LIM, period=DT, tolerance=1e-6)
    step = otg.update(START, GOAL)
    nudged = MotionState(step.state.position + 5e-7, step.state.velocity, step.state.acceleration)
    assert not otg.update(nudged, GOAL).replanned
    s2 = otg.update(MotionState(step.state.position + 1e-3), GOAL)  # a measured state far off
    assert s2.replanned and otg.replans == 2 and otg.time == pytest.approx(DT)
    assert otg.update(s2.state, MotionState(GOAL.position + 2e-6, GOAL.velocity, GOAL.acceleration)).replanned


def test_target_at_the_current_state_is_reached_at_once():
    otg = OnlineGenerator(3, LIM, period=DT)
    step = otg.update(GOAL.position, GOAL.position)  # positions alone: at rest
    assert step.reached and otg.duration == 0.0
    np.testing.assert_array_equal(step.state.position, GOAL.position)
    np.testing.assert_array_equal(step.state.velocity, np.zeros(3))


def test_a_motion_that_cannot_be_synchronised_runs_each_joint_on_its_own(monkeypatch):
    """Where the fixed-duration profiles have a gap the generator falls back to per-joint
    time-optimal profiles (Ruckig's Synchronization.No) instead of failing the cycle."""
    ruckig = pytest.importorskip("ruckig")
    real = online_module.plan_state_to_state

    def refuse_sync(h, *args, **kwargs):
        if h.shape[0] > 1:
            raise LimitViolation("joint 2 cannot be timed to last exactly 1 s")
        return real(h, *args, **kwargs)

    monkeypatch.setattr(online_module, "plan_state_to_state", refuse_sync)
    cycles_ref, _, ref = _ruckig_fixed(ruckig, START, GOAL, sync=False)
    otg = OnlineGenerator(3, LIM, period=DT)
    x, steps = run(otg, START, lambda k: GOAL, cycles_ref)
    assert otg.fallbacks == 1 and not otg.synchronized and steps[-1].reached
    np.testing.assert_allclose(x[1:], ref, rtol=0, atol=RUCKIG_ATOL)
    # the motion held, as a trajectory: joints that end early go on from their target state (jerk 0)
    t = np.arange(cycles_ref) * DT
    s = otg.trajectory.sample(np.minimum(t, otg.duration))
    np.testing.assert_allclose(s.q, x[:-1, 0], rtol=0, atol=STATE_ATOL)
    np.testing.assert_allclose(s.qd, x[:-1, 1], rtol=0, atol=STATE_ATOL)


# -- bad input ------------------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, fragment", [
    ({"dof": 0}, "`dof` must be a positive integer"),
    ({"dof": True}, "`dof` must be a positive integer"),
    ({"limits": JointLimits(velocity=V, acceleration=A)}, "`jerk`"),
    ({"limits": "fast"}, "`limits` must be a JointLimits"),
    ({"dof": 2}, "limits are for 3 joints"),
    ({"period": 0.0}, "`period` must be finite and > 0"),
    ({"tolerance": -1.0}, "`tolerance` must be finite and > 0"),
    ({"sync": "phase"}, "unknown `sync`"),
])
def test_bad_construction_is_refused(kwargs, fragment):
    args = {"dof": 3, "limits": LIM, "period": DT, **kwargs}
    with pytest.raises(InvalidInput, match=fragment):
        OnlineGenerator(args.pop("dof"), args.pop("limits"), **args)


@pytest.mark.parametrize("current, target, exc, fragment", [
    (np.zeros(2), GOAL, InvalidInput, "`current` has 2 joints, the generator 3"),
    (START, [0.0, np.nan, 0.0], InvalidInput, r"`target`: `position\[1\]` must be finite"),
    (START, MotionState([0.0, 0.0, 0.0], velocity=[0.0, 1.6, 0.0]), LimitViolation,
     r"`target.velocity` of joint 2 = 1.6 exceeds its limit 1.5"),
    (START, MotionState([0.0, 0.0, 0.0], acceleration=[0.0, 0.0, -9.0]), LimitViolation,
     "`target.acceleration` of joint 3 = -9.0 exceeds its limit 8.0"),
])
def test_bad_states_are_refused(current, target, exc, fragment):
    with pytest.raises(exc, match=fragment):
        OnlineGenerator(3, LIM, period=DT).update(current, target)


def test_target_outside_the_position_range_names_the_joint():
    lim = JointLimits(position_min=[-1.0, -1.0, -1.0], position_max=[1.0, 1.0, 1.0], velocity=V, acceleration=A,
                      jerk=J)
    with pytest.raises(LimitViolation, match=r"`target.position` of joint 1 = 1.2 lies outside its range"):
        OnlineGenerator(3, lim, period=DT).update(START, GOAL)


@pytest.mark.parametrize("kwargs, fragment", [
    ({"position": []}, "at least one joint"),
    ({"position": [[0.0, 1.0]]}, "must be a scalar or 1-D"),
    ({"position": [0.0, 1.0], "velocity": [0.0]}, "`velocity` expected 2 values"),
    ({"position": [0.0], "acceleration": [np.inf]}, r"`acceleration\[0\]` must be finite"),
    ({"position": [True]}, "must be numeric"),
])
def test_bad_motion_states_are_refused(kwargs, fragment):
    with pytest.raises(InvalidInput, match=fragment):
        MotionState(**kwargs)


def test_asymmetric_limits_hold_side_by_side_and_reach_in_the_offline_time():
    """Signed bounds: each side held at every cycle (the slow side is used, not only the
    symmetric bound inside), and a fixed target reached in the offline motion's time."""
    lim = JointLimits(velocity_min=[-0.5, -2.0, -1.0], velocity_max=[2.0, 1.0, 3.0],
                      acceleration_min=[-5.0, -2.0, -8.0], acceleration_max=[2.0, 4.0, 3.0], jerk=J)
    goal = MotionState(np.array([1.0, -0.8, 0.6]))
    otg = OnlineGenerator(3, lim, period=DT)
    x, steps = run(otg, MotionState(np.zeros(3)), lambda k: goal, 3000)
    lo = np.stack([lim.velocity_min, lim.acceleration_min])
    hi = np.stack([lim.velocity_max, lim.acceleration_max])
    assert np.all(x[:, 1:] >= lo * (1 + LIMIT_RTOL)) and np.all(x[:, 1:] <= hi * (1 + LIMIT_RTOL))
    assert np.max(x[:, 1, 0]) > lim.velocity[0] * 1.5  # joint 1 rises faster than its symmetric bound allows
    offline = point_to_point(np.zeros(3), goal.position, limits=lim)
    assert otg.duration == pytest.approx(offline.duration, abs=DURATION_ATOL)
    first = next(k for k, s in enumerate(steps) if s.reached)
    assert first == int(np.ceil(offline.duration / DT - 1e-9)) - 1
    np.testing.assert_allclose(x[first + 1, 0], goal.position, atol=1e-12)


def test_position_limits_are_planned_not_overshot():
    """A target near the range's end, approached fast: the generator's motion stays inside
    (the time-optimal profile would overshoot), and no motion inside is refused."""
    lim = JointLimits(velocity=V, acceleration=A, jerk=J, position_min=[-1.0, -1.0, -1.0],
                      position_max=[0.06, 1.0, 1.0])
    start = MotionState(np.zeros(3), np.array([0.5, 0.0, 0.0]))
    goal = MotionState(np.array([0.05, -0.5, 0.2]))
    free = point_to_point(np.zeros(3), goal.position, limits=JointLimits(velocity=V, acceleration=A, jerk=J),
                          v0=start.velocity)
    assert free.extrema(0).high[0] > 0.06  # unlimited, joint 1 would leave its range
    otg = OnlineGenerator(3, lim, period=DT)
    x, steps = run(otg, start, lambda k: goal, 2000)
    assert np.all(x[:, 0] <= lim.position_max + 1e-9) and np.all(x[:, 0] >= lim.position_min - 1e-9)
    assert any(s.reached for s in steps)
    assert otg.duration == pytest.approx(point_to_point(np.zeros(3), goal.position, limits=lim,
                                                        v0=start.velocity).duration, abs=DURATION_ATOL)
