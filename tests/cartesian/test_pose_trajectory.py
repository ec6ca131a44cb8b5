"""One PoseTrajectory protocol: every timed Cartesian motion samples PoseSamples, jerk included."""

import numpy as np
import pytest

from motionstack import InvalidInput
from motionstack.cartesian import (
    Arc,
    ConstantOrientation,
    Line,
    OverflownPoses,
    PoseSamples,
    PoseTrajectory,
    SlerpInterpolation,
    TimedPosePath,
    TimeScaledPose,
    Transition,
    blend,
    overfly,
    plan_pose_trajectory,
    polyline,
)
from motionstack.limits import CartesianLimits

LIM = CartesianLimits(linear_velocity=0.2, linear_acceleration=1.0, linear_jerk=10.0,
                      angular_velocity=1.0, angular_acceleration=3.0)
R0 = np.eye(3)
R1 = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])


def _trajectories():
    line = plan_pose_trajectory(Line([0, 0, 0], [0.2, 0.1, 0]), SlerpInterpolation(R0, R1), LIM)
    arc = plan_pose_trajectory(Arc.through([0, 0, 0], [0.1, 0.1, 0.0], [0.2, 0, 0.05]), ConstantOrientation(R0), LIM)
    corner = plan_pose_trajectory(polyline([[0, 0, 0], [0.2, 0, 0], [0.2, 0.2, 0.1]], blend=0.05),
                                  ConstantOrientation(R0), LIM)
    second = plan_pose_trajectory(Line([0.2, 0.1, 0], [0.2, 0.3, 0.1]), SlerpInterpolation(R1, R0), LIM)
    return {
        "line": line,
        "arc": arc,
        "corner": corner,
        "scaled": TimeScaledPose(arc, 1.7),
        "overflown": OverflownPoses(line, second, 0.2),
        "transition": overfly([0, 0, 0], [1, 0, 0], [1, 1, 0], 0.5, 0.8, duration=0.6),
        "blend": blend(Line([0.0, -1.0, 0.0], [1.0, 0.0, 0.0]),
                       Arc.through([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]), 0.4, 0.6, duration=0.5),
    }


TRAJ = _trajectories()


@pytest.mark.parametrize("name", list(TRAJ))
def test_every_pose_trajectory_implements_the_protocol(name):
    tr = TRAJ[name]
    assert isinstance(tr, PoseTrajectory)
    t = np.linspace(0.0, tr.duration, 7)
    ps = tr.sample(t)
    assert isinstance(ps, PoseSamples)
    n, dim = len(t), ps.position.shape[1]
    for field in ("velocity", "acceleration", "jerk"):
        assert getattr(ps, field).shape == (n, dim)
    assert ps.rotation.shape == (n, 3, 3)
    assert ps.angular_velocity.shape == ps.angular_acceleration.shape == (n, 3)
    assert ps.s.shape == ps.s_dot.shape == (n,)
    assert len(repr(ps)) < 120 and len(repr(tr)) < 200


@pytest.mark.parametrize("name", list(TRAJ))
def test_derivatives_are_consistent(name):
    """Velocity, acceleration and jerk are the time derivatives of position (central differences)."""
    tr = TRAJ[name]
    h = 1e-5
    t = np.linspace(0.05, tr.duration - 0.05, 41)
    ps, lo, hi = tr.sample(t), tr.sample(t - h), tr.sample(t + h)
    scale = lambda a: max(1.0, float(np.max(np.abs(a))))  # noqa: E731
    np.testing.assert_allclose((hi.position - lo.position) / (2 * h), ps.velocity, atol=1e-6 * scale(ps.velocity))
    np.testing.assert_allclose((hi.velocity - lo.velocity) / (2 * h), ps.acceleration,
                               atol=1e-5 * scale(ps.acceleration))
    # the jerk of piecewise-constant-jerk timing jumps at phase switches: compare away from them
    fd = (hi.acceleration - lo.acceleration) / (2 * h)
    err = np.linalg.norm(fd - ps.jerk, axis=1)
    assert np.median(err) < 1e-4 * scale(ps.jerk)
    np.testing.assert_allclose((hi.s - lo.s) / (2 * h), ps.s_dot, atol=1e-6)


def test_time_scaled_pose_divides_by_powers_of_k():
    base, scaled = TRAJ["arc"], TRAJ["scaled"]
    k = 1.7
    assert scaled.duration == pytest.approx(k * base.duration)
    t = np.linspace(0, base.duration, 11)
    a, b = base.sample(t), scaled.sample(k * t)
    np.testing.assert_allclose(b.position, a.position, atol=1e-15)
    np.testing.assert_allclose(b.velocity, a.velocity / k, atol=1e-15)
    np.testing.assert_allclose(b.acceleration, a.acceleration / k**2, atol=1e-14)
    np.testing.assert_allclose(b.jerk, a.jerk / k**3, atol=1e-13)


def test_transition_is_constant_jerk_with_arc_length():
    tr: Transition = TRAJ["transition"]
    ps = tr.sample(np.linspace(0, tr.duration, 5))
    np.testing.assert_allclose(ps.jerk, np.broadcast_to(6 * tr.coefficients[3], ps.jerk.shape))
    np.testing.assert_allclose(ps.rotation, np.broadcast_to(np.eye(3), ps.rotation.shape))
    # the arc length at the end equals the length of the dense polyline through the samples
    dense = tr.sample(np.linspace(0, tr.duration, 20001)).position
    assert ps.s[-1] == pytest.approx(np.sum(np.linalg.norm(np.diff(dense, axis=0), axis=1)), rel=1e-8)
    assert ps.s[0] == 0.0


def test_planar_transition_poses_lie_in_the_xy_plane():
    tr = overfly([3, 3], [1, 9], [8, 9], 1.0, 2.0, depart=3.0)
    T = tr.sample([0.0, tr.duration]).poses
    np.testing.assert_allclose(T[:, :3, 3], [[*tr.depart_point, 0.0], [*tr.land_point, 0.0]])


@pytest.mark.parametrize("path", [
    Arc.through([0, 0, 0], [0.1, 0.1, 0.0], [0.2, 0, 0.05]),
    polyline([[0, 0, 0], [0.2, 0, 0], [0.2, 0.2, 0.1]], blend=0.05),
    Line([0, 0, 0], [1, 2, 3]),
])
def test_third_derivative_matches_differences_of_the_second(path):
    s = np.linspace(0.01, path.length - 0.01, 101)
    h = 1e-6
    fd = (path.derivatives(s + h)[2] - path.derivatives(s - h)[2]) / (2 * h)
    got = path.third_derivative(s)
    smooth = np.all(np.abs(fd - got) < 1e-3 * max(1.0, np.max(np.abs(got))), axis=1)
    assert np.mean(smooth) > 0.97  # all but the samples straddling a segment junction


def test_timed_pose_path_keeps_its_name_apart_from_the_protocol():
    tr = TRAJ["line"]
    assert type(tr) is TimedPosePath and isinstance(tr, PoseTrajectory)
    assert tr.rescaled(2 * tr.time_scale).duration == pytest.approx(2 * tr.duration)
    with pytest.raises(InvalidInput, match="pose trajectory"):
        OverflownPoses(tr, "not a trajectory", 0.1)
    with pytest.raises(InvalidInput, match="pose trajectory"):
        TimeScaledPose(object(), 2.0)
