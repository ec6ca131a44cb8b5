"""Limits: timing from the limits, verification of every result, minimum spline travel time.

000 p. 80 (spline travel time), 004 §5.4 (normalised, synchronised joint motion).
"""

import numpy as np
import pytest

from motionstack import JointLimits, LimitViolation, LimitWarning
from motionstack.joint import METHODS, interpolate
from motionstack.joint.travel_time import min_time_spline

Q2 = np.radians([[10.0, 0.0], [20.0, 5.0], [0.0, 40.0], [30.0, 45.0], [40.0, 0.0]])
LIM2 = JointLimits(velocity=[1.0, 0.8], acceleration=[2.0, 3.0])
LIMIT_RTOL = 1e-9  # relative slack granted on limits (floating point only)
DENSE = 40001  # samples on the dense grid


def dense_peaks(traj):
    s = traj.sample(np.linspace(0.0, traj.duration, DENSE))
    return s, np.max(np.abs(s.qd), axis=0), np.max(np.abs(s.qdd), axis=0)


def points_for(method):
    return Q2[[0, 1, 3, 4]] if method in ("353", "434") else Q2


@pytest.mark.parametrize("method", METHODS)
def test_times_from_limits_respect_and_touch_the_limits(method):
    """Times omitted: as fast as the limits allow (one limit touched), never beyond them."""
    traj = interpolate(points_for(method), method=method, limits=LIM2)
    s, v, a = dense_peaks(traj)
    assert np.all(v <= LIM2.velocity * (1 + LIMIT_RTOL))
    assert np.all(a <= LIM2.acceleration * (1 + LIMIT_RTOL))
    # Exact peaks (per polynomial piece) agree with the dense grid and touch a limit.
    peak = traj.peak
    assert np.all(peak["velocity"] >= v - 1e-12) and np.all(peak["acceleration"] >= a - 1e-9)
    ratio = max(np.max(peak["velocity"] / LIM2.velocity), np.max(peak["acceleration"] / LIM2.acceleration))
    assert ratio == pytest.approx(1.0, abs=1e-6)
    if method != "tvp":
        assert traj.parameters["timing"] == "limits"
    # Joints synchronised: one knot schedule, every joint starts and ends together.
    np.testing.assert_allclose(s.qd[[0, -1]], 0.0, atol=1e-9) if method != "polynomial" else None
    np.testing.assert_allclose(traj.sample(traj.duration).q[0], points_for(method)[-1], atol=1e-9)


def test_lspb_from_limits_blends_at_the_acceleration_limit():
    traj = interpolate(Q2, method="lspb", limits=LIM2)
    c = traj.piecewise.coeffs
    for j in range(2):
        blends = 2 * np.abs(c[j, 0::2, 2])
        np.testing.assert_allclose(blends[blends > 0], LIM2.acceleration[j], rtol=1e-12)


def test_given_times_that_break_the_limits_raise():
    lim = JointLimits(velocity=np.radians(5.0), acceleration=np.radians(100.0))
    with pytest.raises(LimitViolation, match=r"joint 1 velocity .* exceeds its limit .*\(segment \d, between knots"):
        interpolate(Q2[:, 0], method="spline", limits=lim, times=[0, 2, 4, 8, 10])


def test_given_times_within_limits_pass():
    lim = JointLimits(velocity=np.radians(20.0), acceleration=np.radians(20.0), position_min=-1.0, position_max=1.0)
    traj = interpolate(Q2[:, 0], method="spline", limits=lim, times=[0, 2, 4, 8, 10])
    assert traj.duration == 10.0


def test_position_range_checked_on_the_whole_curve():
    """The single polynomial overshoots between the knots (000 p. 67): caught, not returned."""
    t = np.linspace(0, 10, 9)
    q = np.array([0, 0, 0, 0, 1, 0, 0, 0, 0], dtype=float)
    lim = JointLimits(position_min=-0.5, position_max=1.0)
    with pytest.raises(LimitViolation, match=r"position .* below its minimum"):
        interpolate(q, method="polynomial", limits=lim, times=t)


def test_jerk_limit_with_acceleration_steps_warns():
    lim = JointLimits(velocity=1.0, acceleration=2.0, jerk=100.0)
    with pytest.warns(LimitWarning, match="acceleration steps"):
        interpolate(Q2[:, 0], method="cubic", limits=lim)


def test_jerk_limit_respected_by_spline_scaling():
    lim = JointLimits(velocity=1.0, acceleration=2.0, jerk=1.0)
    traj = interpolate(Q2[:, 0], method="spline", limits=lim)
    assert traj.peak["jerk"][0] <= 1.0 * (1 + LIMIT_RTOL)
    assert traj.peak["jerk"][0] == pytest.approx(1.0, rel=1e-6)


@pytest.mark.parametrize(("bc", "gain"), [("clamped", 0.03), ("natural", 0.01)])
def test_min_time_spline_respects_limits_and_beats_uniform(bc, gain):
    """000 p. 80: ΣT_k minimised under |q̇| ≤ v, |q̈| ≤ a at every instant; never slower than uniform."""
    res = min_time_spline(Q2, LIM2, bc=bc)
    _, v, a = dense_peaks(res.trajectory)
    assert np.all(v <= LIM2.velocity * (1 + LIMIT_RTOL))
    assert np.all(a <= LIM2.acceleration * (1 + LIMIT_RTOL))
    assert res.duration <= res.uniform_duration
    assert res.duration < (1 - gain) * res.uniform_duration  # a real gain here
    assert res.duration == pytest.approx(res.trajectory.duration)
    np.testing.assert_allclose(res.trajectory.knot_positions, Q2, atol=1e-10)
    # The uniform reference is itself the best uniform scaling: it touches a limit.
    pu = res.uniform_trajectory.peak
    ratio = max(np.max(pu["velocity"] / LIM2.velocity), np.max(np.sqrt(pu["acceleration"] / LIM2.acceleration)))
    assert ratio == pytest.approx(1.0, abs=1e-8)


def test_min_time_spline_uniform_reference_equals_interpolate_from_limits():
    res = min_time_spline(Q2, LIM2)
    ref = interpolate(Q2, method="spline", limits=LIM2)
    assert res.uniform_duration == pytest.approx(ref.duration, rel=1e-9)


def test_min_time_spline_seven_joints():
    rng = np.random.default_rng(7)
    q = np.cumsum(rng.normal(scale=0.5, size=(12, 7)), axis=0)
    lim = JointLimits(velocity=np.linspace(1.0, 2.0, 7), acceleration=np.linspace(2.0, 6.0, 7), jerk=np.full(7, 40.0))
    res = min_time_spline(q, lim)
    _, v, a = dense_peaks(res.trajectory)
    assert np.all(v <= lim.velocity * (1 + LIMIT_RTOL))
    assert np.all(a <= lim.acceleration * (1 + LIMIT_RTOL))
    assert np.all(res.trajectory.peak["jerk"] <= lim.jerk * (1 + LIMIT_RTOL))
    assert res.duration <= res.uniform_duration
    assert res.speedup >= 1.0 and res.time_saved >= 0.0


def test_min_time_spline_two_knots_is_uniform():
    res = min_time_spline([0.0, 1.0], JointLimits(velocity=1.0, acceleration=1.0))
    assert res.duration == res.uniform_duration
    assert res.iterations == 0


@pytest.mark.parametrize("method", ["lspb", "tvp"])
def test_given_times_take_acceleration_from_limits(method):
    """With times given, LSPB blends at the limit; TVP picks the shortest ramp within it."""
    lim = JointLimits(velocity=np.radians(20.0), acceleration=np.radians(30.0))
    traj = interpolate(Q2[:, 0], method=method, limits=lim, times=[0, 2, 4, 8, 10])
    assert traj.peak["acceleration"][0] <= lim.acceleration[0] * (1 + LIMIT_RTOL)
    assert traj.peak["acceleration"][0] == pytest.approx(lim.acceleration[0], rel=1e-9)
    if method == "tvp":
        # Shortest ramp: a slightly shorter one would exceed the acceleration bound.
        tau = traj.parameters["accel_time"]
        shorter = interpolate(Q2[:, 0], method="tvp", accel_time=tau * (1 - 1e-6), times=[0, 2, 4, 8, 10])
        assert shorter.peak["acceleration"][0] > lim.acceleration[0]
