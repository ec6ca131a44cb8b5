"""Dynamic scaling (REFERENCE §3): the seed's two-joint example, the 1/k² rule with and without gravity."""

import numpy as np
import pytest
from scipy.interpolate import CubicSpline
from scipy.spatial.transform import Rotation

from motionstack import InvalidInput, LimitViolation
from motionstack.dynamics import JointPath, identity_timing, scale_uniform, scale_variable
from motionstack.limits import JointTorqueConstraint, evaluate
from motionstack.robot import load_robot


def _fast_two_joint_motion():
    """A rest-to-rest two-joint motion of 0.5 s, too fast for 20 N·m motors."""
    cs = CubicSpline([0.0, 0.25, 0.5], [[0.0, 0.0], [2.0, -1.6], [3.0, -2.0]], bc_type="clamped")
    return identity_timing(JointPath(cs))


@pytest.fixture(scope="module")
def horizontal():
    return load_robot("planar2r")            # moves in the horizontal plane: g(q) = 0


@pytest.fixture(scope="module")
def vertical():
    T = np.eye(4)
    T[:3, :3] = Rotation.from_euler("x", 90, degrees=True).as_matrix()
    return load_robot("planar2r").with_base(T)   # the same arm in a vertical plane


def test_seed_rule_without_gravity(horizontal):
    """k² = max(1, max|τ₁|/U₁, max|τ₂|/U₂), and after scaling one torque touches its limit."""
    traj = _fast_two_joint_motion()
    res = scale_uniform(horizontal, traj)
    U = horizontal.limits.torque
    assert np.allclose(res.gravity, 0.0)
    k2 = max(1.0, *(np.max(np.abs(res.tau), axis=0) / U))
    assert res.k ** 2 == pytest.approx(k2, rel=1e-12)
    assert res.k > 1.0
    scaled = res.scaled_torques()
    assert np.max(np.abs(scaled) / U) == pytest.approx(1.0, rel=1e-12)
    # the identity τ(θ) = τ(t)/k² against the dynamics recomputed on the stretched motion
    smp = res.trajectory.sample(res.t * res.k)
    np.testing.assert_allclose(horizontal.inverse_dynamics(smp.q, smp.qd, smp.qdd), scaled, rtol=1e-9, atol=1e-9)
    assert res.report.worst == pytest.approx(1.0, rel=1e-9)
    assert res.report.binding.quantity == "torque" and res.report.binding.fraction == pytest.approx(1.0, rel=1e-9)
    assert res.duration == pytest.approx(res.k * traj.duration) and res.warnings == ()
    # the result is the scaled trajectory: it samples as its `trajectory`
    np.testing.assert_array_equal(res.sample(res.t * res.k).qdd, smp.qdd)


def test_gravity_aware_rule(vertical):
    """With gravity: the smallest k with |g + (τ − g)/k²| ≤ U; the gravity-blind rule would fail."""
    traj = _fast_two_joint_motion()
    res = scale_uniform(vertical, traj)
    U = vertical.limits.torque
    assert np.max(np.abs(res.gravity)) > 1.0
    scaled = res.scaled_torques()
    assert np.max(np.abs(scaled) / U) == pytest.approx(1.0, rel=1e-9)      # touches, never exceeds
    smp = res.trajectory.sample(res.t * res.k)
    np.testing.assert_allclose(vertical.inverse_dynamics(smp.q, smp.qd, smp.qdd), scaled, rtol=1e-9, atol=1e-9)
    # the rule of the gravity-free case, applied blindly, is not the answer here
    k_blind = np.sqrt(max(1.0, *(np.max(np.abs(res.tau), axis=0) / U)))
    blind = res.gravity + (res.tau - res.gravity) / k_blind ** 2
    assert abs(np.max(np.abs(blind) / U) - 1.0) > 1e-3
    # a slightly smaller k violates
    k_less = res.k * (1 - 1e-6)
    assert np.max(np.abs(res.gravity + (res.tau - res.gravity) / k_less ** 2) / U) > 1.0


def test_gravity_alone_over_the_limit(vertical):
    traj = _fast_two_joint_motion()
    with pytest.raises(LimitViolation, match=r"gravity torque of joint 1 .* at or above its limit"):
        scale_uniform(vertical, traj, torque=[1.0, 20.0])


def test_variable_scaling_slows_only_where_needed(horizontal, vertical):
    traj = _fast_two_joint_motion()
    for robot in (horizontal, vertical):
        uni = scale_uniform(robot, traj)
        var = scale_variable(robot, traj)
        assert traj.duration < var.duration < uni.duration
        assert var.duration == var.trajectory.duration and var.warnings == ()
        assert var.report.worst <= 1.0 + 1e-9 and var.timing.binding_spans[0].binding.quantity == "torque"
        assert 0.0 < var.slowed.mean() < 1.0
        # the identity where nothing saturates: ṡ = 1 on the unslowed intervals
        sd = var.sd
        assert np.all(sd <= 1.0 + 1e-12)
        keep = ~var.slowed
        assert np.allclose(sd[:-1][keep], 1.0, atol=1e-9)
        # continuous path speed: bounded s̈ (no jumps in ṡ between neighbouring nodes)
        assert np.max(np.abs(np.diff(sd))) < 0.05
        cons = [JointTorqueConstraint(robot, robot.limits.torque)]
        t = np.linspace(0.0, var.duration, 20001)
        assert evaluate(cons, var.trajectory.sample(t)).worst <= 1.0 + 1e-6
        # where ṡ = 1 the joint motion is the original one (shifted in time)
        i = int(np.flatnonzero(keep)[len(np.flatnonzero(keep)) // 2])
        s_i = var.s[i]
        t_i = var.trajectory.knot_times[i]
        a, b = traj.sample(s_i), var.trajectory.sample(t_i)
        np.testing.assert_allclose(b.q, a.q, atol=1e-9)
        np.testing.assert_allclose(b.qd, a.qd, atol=1e-7)


def test_feasible_motion_is_left_alone(horizontal):
    slow = identity_timing(JointPath(CubicSpline([0.0, 3.0], [[0.0, 0.0], [0.5, 0.2]], bc_type="clamped")))
    uni = scale_uniform(horizontal, slow)
    assert uni.k == 1.0 and uni.trajectory is slow and uni.duration == 3.0        # returned unchanged, and said so
    assert uni.warnings and "no scaling needed" in uni.warnings[0] and "returned unchanged" in uni.warnings[0]
    assert uni.report.worst < 1.0
    var = scale_variable(horizontal, slow)
    assert var.trajectory is slow and var.duration == 3.0 and not var.slowed.any()
    assert var.warnings and "no slowing needed" in var.warnings[0]
    assert var.report.worst < 1.0 and var.original_duration == 3.0


def test_scaling_needs_dynamics():
    traj = identity_timing(JointPath(CubicSpline([0.0, 1.0], [[0.0] * 4, [0.1] * 4])))
    with pytest.raises(InvalidInput):
        scale_uniform(load_robot("scara"), traj)
    with pytest.raises(InvalidInput, match="Trajectory"):
        scale_uniform(load_robot("planar2r"), "x")
    with pytest.raises(InvalidInput, match=r"`period` must be in \(0, 0.1\] s"):
        scale_uniform(load_robot("planar2r"), traj, period=0.0)
