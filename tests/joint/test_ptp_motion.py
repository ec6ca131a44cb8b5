"""Multi-joint point-to-point: synchronisation, limits, boundary conditions, bad input."""

import math
import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from motionstack import InvalidInput, JointLimits, LimitViolation, Trajectory
from motionstack.joint import LAW_NAMES, point_to_point, point_to_point_durations
from motionstack.limits import Binding

LIMIT_RTOL = 1e-9
END_ATOL = 1e-9
DEG = math.pi / 180
LIM7 = JointLimits(velocity=[2.0] * 7, acceleration=[5.0] * 7, jerk=[50.0] * 7)


def dense(traj, n=3001):
    return traj.sample(np.linspace(0.0, traj.duration, n))


def within(samples, lim):
    pk = samples.peak
    for name in ("velocity", "acceleration", "jerk"):
        bound = getattr(lim, name)
        if bound is not None:
            assert np.all(pk[name] <= bound * (1 + LIMIT_RTOL)), name


@pytest.mark.parametrize("law", LAW_NAMES)
def test_every_law_with_limits(law):
    rng = np.random.default_rng(3)
    q0, q1 = rng.uniform(-3, 3, 7), rng.uniform(-3, 3, 7)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        traj = point_to_point(q0, q1, limits=LIM7, law=law)
    assert isinstance(traj, Trajectory)
    assert traj.dof == 7
    s = dense(traj)
    assert s.q.shape == (3001, 7)
    np.testing.assert_allclose(s.q[0], q0, atol=END_ATOL)
    np.testing.assert_allclose(s.q[-1], q1, atol=END_ATOL)
    np.testing.assert_allclose(s.qd[[0, -1]], 0.0, atol=1e-9)
    within(s, LIM7)
    # the binding limit is reached (time-optimal for that law)
    ratio = max(traj.peak[n].max() / getattr(LIM7, n)[0] for n in ("velocity", "acceleration", "jerk"))
    assert ratio == pytest.approx(1.0, rel=1e-6)


@pytest.mark.parametrize("law", LAW_NAMES)
def test_every_law_over_a_duration(law):
    traj = point_to_point([0.0, 1.0], [1.0, -1.0], duration=2.0, law=law)
    assert traj.duration == 2.0 and traj.binding is None  # a given duration: no limit set it
    s = traj.sample([0.0, 2.0])
    np.testing.assert_allclose(s.q, [[0.0, 1.0], [1.0, -1.0]], atol=1e-12)
    np.testing.assert_allclose(s.qd, 0.0, atol=1e-12)


def test_peak_velocities_of_the_lecture():
    """000: ti = 0, tf = 1 s, 10° → 30°: peaks 30, 37.5, 31.4, 40 °/s."""
    expected = {"cubic": 30.0, "quintic": 37.5, "harmonic": 10 * math.pi, "cycloidal": 40.0}
    for law, peak in expected.items():
        traj = point_to_point([10.0], [30.0], duration=1.0, law=law)
        assert traj.peak["velocity"][0] == pytest.approx(peak, rel=1e-6)
    assert round(10 * math.pi, 1) == 31.4


def test_all_joints_start_and_stop_together_phase_sync():
    q0 = np.zeros(3)
    q1 = np.array([1.0, -2.0, 0.5])
    traj = point_to_point(q0, q1, limits=LIM7.broadcast(7).__class__(velocity=2.0, acceleration=5.0, jerk=50.0), law="double_s")
    assert traj.sync == "phase"
    s = dense(traj)
    # a straight line in joint space: q(t) − q0 is parallel to q1 − q0 at every sample
    d = s.q - q0
    cross = d[:, :, None] * (q1 - q0)[None, None, :] - d[:, None, :] * (q1 - q0)[None, :, None]
    assert np.max(np.abs(cross)) < 1e-12
    assert traj.binding == Binding("velocity", 2, 1.0)  # joint 2 (from 1) moves furthest


def test_time_sync_when_phase_sync_would_cost_time():
    # joint 0 is velocity-bound, joint 1 jerk-bound: one shape cannot serve both at no cost
    lim = JointLimits(velocity=[1.0, 10.0], acceleration=[10.0, 10.0], jerk=[1000.0, 1.0])
    traj = point_to_point([0.0, 0.0], [3.0, 0.3], limits=lim, law="double_s")
    assert traj.sync == "time"
    s = dense(traj)
    within(s, lim)
    np.testing.assert_allclose(s.q[-1], [3.0, 0.3], atol=END_ATOL)
    slowest = point_to_point([0.0], [3.0], limits=JointLimits(velocity=1.0, acceleration=10.0, jerk=1000.0)).duration
    alone = point_to_point([0.0], [0.3], limits=JointLimits(velocity=10.0, acceleration=10.0, jerk=1.0)).duration
    assert traj.duration == pytest.approx(max(slowest, alone), rel=1e-12)


def test_sync_time_forced():
    traj = point_to_point([0.0, 0.0], [1.0, 0.1], limits=LIM7.broadcast(7).__class__(velocity=2.0, acceleration=5.0, jerk=50.0), sync="time")
    assert traj.sync == "time"
    within(dense(traj), JointLimits(velocity=2.0, acceleration=5.0, jerk=50.0))


def test_given_duration_longer_than_minimum_keeps_limits():
    lim = JointLimits(velocity=[2.0] * 2, acceleration=[5.0] * 2, jerk=[50.0] * 2)
    for law in ("trapezoidal", "double_s", "quintic"):
        traj = point_to_point([0.0, 0.0], [1.0, -2.0], limits=lim, duration=5.0, law=law)
        assert traj.duration == pytest.approx(5.0, rel=1e-12)
        s = dense(traj)
        within(s, lim)
        np.testing.assert_allclose(s.q[-1], [1.0, -2.0], atol=END_ATOL)


def test_given_duration_too_short_is_a_limit_violation():
    with pytest.raises(LimitViolation, match=r"`duration` = 0.5 s is shorter than the .* s the limits allow"):
        point_to_point([0.0], [3.0], limits=JointLimits(velocity=1.0, acceleration=1.0, jerk=1.0), duration=0.5)


def test_zero_length_motion_has_zero_duration():
    traj = point_to_point([1.0, 2.0], [1.0, 2.0], limits=JointLimits(velocity=1.0, acceleration=1.0, jerk=1.0))
    assert traj.duration == 0.0
    s = traj.sample([0.0, 1.0])
    np.testing.assert_allclose(s.q, [[1.0, 2.0], [1.0, 2.0]])
    assert point_to_point([1.0], [1.0], limits=JointLimits(velocity=1.0, acceleration=1.0), law="quintic").duration == 0.0


def test_sampling_clamps_outside_duration_and_scalar_time():
    traj = point_to_point([0.0], [1.0], duration=1.0, law="cycloidal")
    s = traj.sample([-1.0, 2.0])
    np.testing.assert_allclose(s.q[:, 0], [0.0, 1.0])
    one = traj.sample(0.5)
    assert one.q.shape == (1, 1)
    assert one.q[0, 0] == pytest.approx(0.5)


def test_general_cubic_and_quintic_boundary_conditions():
    q0, q1 = np.array([0.0, 1.0]), np.array([1.0, 0.0])
    v0, v1 = np.array([0.5, -0.2]), np.array([-0.1, 0.3])
    a0, a1 = np.array([0.2, 0.0]), np.array([-0.4, 0.1])
    cub = point_to_point(q0, q1, duration=2.0, law="cubic", v0=v0, v1=v1)
    s = cub.sample([0.0, 2.0])
    np.testing.assert_allclose(s.q, [q0, q1], atol=1e-12)
    np.testing.assert_allclose(s.qd, [v0, v1], atol=1e-12)
    qui = point_to_point(q0, q1, duration=2.0, law="quintic", v0=v0, v1=v1, a0=a0, a1=a1)
    s = qui.sample([0.0, 2.0])
    np.testing.assert_allclose(s.q, [q0, q1], atol=1e-12)
    np.testing.assert_allclose(s.qd, [v0, v1], atol=1e-12)
    np.testing.assert_allclose(s.qdd, [a0, a1], atol=1e-12)


def test_general_quintic_with_limits_is_minimal():
    lim = JointLimits(velocity=[1.0, 1.0], acceleration=[2.0, 2.0])
    traj = point_to_point([0.0, 0.0], [2.0, -1.0], limits=lim, law="quintic", v0=[0.5, 0.0], v1=[0.0, -0.5])
    within(dense(traj, 20001), lim)
    ratio = max(traj.peak["velocity"].max() / 1.0, traj.peak["acceleration"].max() / 2.0)
    assert ratio == pytest.approx(1.0, rel=1e-6)


@given(
    h=st.lists(st.floats(-3.0, 3.0), min_size=1, max_size=6),
    law=st.sampled_from(["trapezoidal", "double_s", "quintic", "septic", "cycloidal"]),
)
def test_properties_multi_joint(h, law):
    h = np.array(h)
    lim = JointLimits(velocity=np.linspace(1.0, 2.0, h.size), acceleration=np.linspace(5.0, 2.0, h.size),
                      jerk=np.linspace(20.0, 80.0, h.size))
    traj = point_to_point(np.zeros_like(h), h, limits=lim, law=law)
    s = dense(traj)
    np.testing.assert_allclose(s.q[-1], h, atol=END_ATOL)
    within(s, lim)


def test_boundary_velocities_with_profiles_sync_and_limits():
    rng = np.random.default_rng(11)
    for _ in range(20):
        q0, q1 = rng.uniform(-3, 3, 7), rng.uniform(-3, 3, 7)
        v0, v1 = rng.uniform(-2, 2, 7), rng.uniform(-2, 2, 7)
        traj = point_to_point(q0, q1, limits=LIM7, law="double_s", v0=v0, v1=v1)
        s = traj.sample(np.union1d(np.linspace(0, traj.duration, 4001), traj.trajectory.breaks.ravel()))
        np.testing.assert_allclose(s.q[-1], q1, atol=1e-8)
        np.testing.assert_allclose(s.qd[0], v0, atol=1e-9)
        np.testing.assert_allclose(s.qd[-1], v1, atol=1e-8)
        within(s, LIM7)
        d = point_to_point_durations(q0[None], q1[None], limits=LIM7, v0=v0[None], v1=v1[None])
        assert traj.duration == pytest.approx(d[0], rel=1e-12)


def _ruckig(ruckig, q0, q1, v0, v1):
    dof = q0.size
    inp = ruckig.InputParameter(dof)
    inp.current_position, inp.target_position = q0.tolist(), q1.tolist()
    inp.current_velocity, inp.target_velocity = v0.tolist(), v1.tolist()
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [2.0] * dof, [5.0] * dof, [50.0] * dof
    traj = ruckig.Trajectory(dof)
    ruckig.Ruckig(dof).calculate(inp, traj)
    return traj.duration


@pytest.mark.parametrize("with_velocities", [False, True])
def test_batch_durations_match_ruckig(with_velocities):
    """7-DOF synchronised durations equal Ruckig's (seeded, 200 problems)."""
    ruckig = pytest.importorskip("ruckig")
    rng = np.random.default_rng(5)
    p = 200
    q0, q1 = rng.uniform(-3, 3, (p, 7)), rng.uniform(-3, 3, (p, 7))
    v0 = rng.uniform(-2, 2, (p, 7)) if with_velocities else np.zeros((p, 7))
    v1 = rng.uniform(-2, 2, (p, 7)) if with_velocities else np.zeros((p, 7))
    kw = {"v0": v0, "v1": v1} if with_velocities else {}
    ours = point_to_point_durations(q0, q1, limits=LIM7, law="double_s", **kw)
    ref = np.array([_ruckig(ruckig, q0[i], q1[i], v0[i], v1[i]) for i in range(p)])
    assert np.all(ours >= ref * (1 - 1e-9))  # never shorter than the optimum
    np.testing.assert_allclose(ours, ref, rtol=1e-6, atol=1e-6)


def test_batch_equals_single_calls_for_every_law():
    rng = np.random.default_rng(9)
    q0, q1 = rng.uniform(-3, 3, (25, 7)), rng.uniform(-3, 3, (25, 7))
    for law in LAW_NAMES:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            batch = point_to_point_durations(q0, q1, limits=LIM7, law=law)
            single = [point_to_point(a, b, limits=LIM7, law=law).duration for a, b in zip(q0, q1, strict=True)]
        np.testing.assert_allclose(batch, single, rtol=1e-12)


@pytest.mark.parametrize(
    ("kwargs", "error", "fragment"),
    [
        ({"q0": [0, 0], "q1": [1], "duration": 1.0}, InvalidInput, "`q1` expected 2 values"),
        ({"q0": [0, np.nan], "q1": [1, 1], "duration": 1.0}, InvalidInput, "`q0[1]` must be finite"),
        ({"q0": [0], "q1": [1]}, InvalidInput, "give `duration` (s) or `limits`"),
        ({"q0": [0], "q1": [1], "duration": 0.0}, InvalidInput, "`duration` must be finite and > 0"),
        ({"q0": [0], "q1": [1], "duration": 1.0, "law": "sine"}, InvalidInput, "unknown `law` 'sine'"),
        ({"q0": [0], "q1": [1], "duration": 1.0, "sync": "both"}, InvalidInput, "unknown `sync` 'both'"),
        ({"q0": [0], "q1": [1], "duration": 1.0, "law": "cubic", "a0": [1.0]}, InvalidInput, "need law 'quintic'"),
        ({"q0": [0], "q1": [1], "duration": 1.0, "law": "harmonic", "v0": [1.0]}, InvalidInput, "boundary velocities"),
        ({"q0": [0], "q1": [1], "duration": 1.0, "law": "double_s", "v0": [1.0]}, InvalidInput, "needs `limits`"),
        ({"q0": [0], "q1": [1], "limits": JointLimits(velocity=1.0, acceleration=1.0)}, InvalidInput, "needs `limits.jerk`"),
        ({"q0": [0], "q1": [1], "limits": JointLimits(velocity=1.0)}, InvalidInput, "must give `acceleration`"),
        ({"q0": [0, 0], "q1": [1, 1], "limits": JointLimits(velocity=[1.0] * 3, acceleration=[1.0] * 3)}, InvalidInput, "limits are for 3 joints"),
        ({"q0": [0], "q1": [5], "limits": JointLimits(velocity=1.0, acceleration=1.0, position_max=2.0)}, LimitViolation, "`q1` of joint 1 = 5.0 lies outside the joint range"),
        ({"q0": [0], "q1": [1], "limits": JointLimits(velocity=1.0, acceleration=1.0), "law": "trapezoidal", "v0": [2.0]}, LimitViolation, "exceeds the velocity limit"),
        ({"q0": [0], "q1": [1], "limits": {"velocity": 1}}, InvalidInput, "must be a JointLimits"),
        ({"q0": [0], "q1": [1], "duration": 1.0, "law": "trapezoidal", "accel_time": 0.7}, InvalidInput, "at most half"),
    ],
)
def test_bad_input(kwargs, error, fragment):
    with pytest.raises(error) as info:
        point_to_point(kwargs.pop("q0"), kwargs.pop("q1"), **kwargs)
    assert fragment in str(info.value)


def test_batch_bad_input():
    with pytest.raises(InvalidInput, match="must be 2-dimensional"):
        point_to_point_durations([0.0], [1.0], limits=LIM7)
    with pytest.raises(InvalidInput, match="`q1` expected shape"):
        point_to_point_durations(np.zeros((2, 7)), np.zeros((3, 7)), limits=LIM7)
    # issue 16: a double-S start velocity above the limit brakes first; a target one is refused
    with pytest.raises(LimitViolation, match="problem 1: `v1` of joint 1 = 3.0 exceeds its limit"):
        point_to_point_durations(np.zeros((1, 7)), np.ones((1, 7)), limits=LIM7, v1=np.full((1, 7), 3.0))
    with pytest.raises(LimitViolation, match="problem 1: boundary velocity of joint 1"):
        point_to_point_durations(np.zeros((1, 7)), np.ones((1, 7)), limits=LIM7, v0=np.full((1, 7), 3.0),
                                 law="trapezoidal")
