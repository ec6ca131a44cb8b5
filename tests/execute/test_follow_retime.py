"""Issue 12: a Cartesian motion that would break joint limits is re-timed along its path, not stretched."""

import numpy as np
import pytest

from motionstack import InvalidInput
from motionstack.cartesian import SlerpInterpolation, TimeWarpedPose, plan_pose_trajectory, polyline
from motionstack.execute import follow
from motionstack.limits import CartesianLimits, evaluate, joint_constraints
from motionstack.robot import load_robot

PUMA = load_robot("puma560")
Q0 = np.array([0.1, -0.6, 0.3, 0.2, 0.9, 0.1])
T0 = PUMA.fk(Q0)
FAST = CartesianLimits(linear_velocity=1.0, linear_acceleration=3.0, linear_jerk=30.0,
                       angular_velocity=2.0, angular_acceleration=6.0)


def _corner_path():
    p0 = T0[:3, 3]
    path = polyline([p0, p0 + [0.3, 0, 0], p0 + [0.3, 0.3, -0.1], p0 + [0, 0.3, 0]], blend=0.05)
    return plan_pose_trajectory(path, SlerpInterpolation(T0[:3, :3], T0[:3, :3]), FAST)


def test_optimal_retiming_beats_the_uniform_stretch_and_keeps_every_limit():
    nominal = _corner_path()
    uni = follow(PUMA, nominal, q0=Q0, retime="uniform")
    opt = follow(PUMA, nominal, q0=Q0, retime="optimal")
    assert uni.duration > nominal.duration * 1.5          # the joints cannot follow the nominal timing
    assert opt.duration < 0.7 * uni.duration               # re-timing along the path saves > 30 %
    assert opt.duration >= nominal.duration                 # never faster than the Cartesian timing
    for res in (uni, opt):
        report = evaluate(joint_constraints(PUMA.limits, quantities=("velocity", "acceleration")), res.samples)
        assert report.worst <= 1.0 + 1e-9
        assert res.max_path_deviation < 1e-4               # m: the geometry is the same path
    assert any("re-timed the path speed" in w for w in opt.warnings)


def test_time_warped_pose_chain_rule():
    """v = v₀ṡ, a = a₀ṡ² + v₀s̈ for a warp s(t) = t²/(2T) + … checked against finite differences."""
    nominal = _corner_path()

    class Warp:
        duration = 2.0 * nominal.duration

        def path_state(self, t):
            t = np.asarray(t, dtype=float)
            big_t = self.duration
            s = nominal.duration * (t / big_t) ** 2
            sd = 2.0 * nominal.duration * t / big_t**2
            return s, sd, np.full_like(t, 2.0 * nominal.duration / big_t**2), np.zeros_like(t)

    warped = TimeWarpedPose(nominal, Warp())
    t = np.linspace(0.5, warped.duration - 0.5, 50)
    h = 1e-5
    a, b = warped.sample(t - h), warped.sample(t + h)
    mid = warped.sample(t)
    np.testing.assert_allclose(mid.velocity, (b.position - a.position) / (2 * h), atol=1e-6)
    np.testing.assert_allclose(mid.acceleration, (b.velocity - a.velocity) / (2 * h), atol=1e-5)
    with pytest.raises(InvalidInput, match="`warp` must have `duration` and `path_state"):
        TimeWarpedPose(nominal, object())


def test_unknown_retime_method():
    with pytest.raises(InvalidInput, match="unknown `retime` 'fast'; choose one of: optimal, uniform"):
        follow(PUMA, _corner_path(), q0=Q0, retime="fast")
