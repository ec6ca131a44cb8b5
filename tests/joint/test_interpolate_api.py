"""One argument order (points first, options keyword-only), named results, ``peak`` as a property."""

from __future__ import annotations

import numpy as np
import pytest

from motionstack import JointLimits
from motionstack.errors import InvalidInput
from motionstack.joint import interpolate, min_time_spline
from motionstack.joint.segment_timing import UniformTiming, fastest_uniform
from motionstack.timing.laws import LAWS

Q = np.radians([[10, 0], [20, 5], [0, 40], [30, 45], [40, 0]])
LIM = JointLimits(velocity=np.radians([60, 60]), acceleration=np.radians([120, 120]))


def test_points_first_times_keyword():
    a = interpolate(Q, method="spline", times=[0, 2, 4, 8, 10])
    assert a.duration == 10.0
    np.testing.assert_allclose(a.knot_positions, Q, atol=1e-12)
    with pytest.raises(InvalidInput, match=r"interpolate\(points, \*, method=\.\.\., times=\.\.\.\)"):
        interpolate([0, 2, 4, 8, 10], method=Q)  # points given as the method: the message names the signature
    with pytest.raises(TypeError):
        interpolate(Q, "spline")  # the method is an option: keyword-only


def test_min_time_spline_result_names():
    res = min_time_spline(Q, LIM)
    assert res.duration == res.trajectory.duration == pytest.approx(float(np.sum(res.durations)), rel=1e-12)
    assert res.uniform_duration >= res.duration
    assert res.time_saved == pytest.approx(res.uniform_duration - res.duration)
    assert "TravelTimeResult(duration=" in repr(res) and len(repr(res)) < 200
    same = min_time_spline(Q, LIM, times=[0, 1, 2, 3, 4])
    assert same.duration <= same.uniform_duration


def test_peak_is_a_property_everywhere():
    traj = interpolate(Q, method="lspb", limits=LIM)
    s = traj.sample(np.linspace(0, traj.duration, 20001))
    for name in ("velocity", "acceleration"):
        assert np.all(s.peak[name] <= traj.peak[name] * (1 + 1e-12))
        np.testing.assert_allclose(s.peak[name], traj.peak[name], rtol=1e-3)
    assert traj.peak["velocity"].shape == (2,)


def test_fastest_uniform_is_a_named_result():
    durations = np.array([1.0, 1.0, 1.0, 1.0])
    built = []

    def build(d):
        built.append(d)
        return interpolate(Q, method="spline", times=np.concatenate([[0.0], np.cumsum(d)]))

    res = fastest_uniform(build, durations, LIM, what="spline")
    assert isinstance(res, UniformTiming)
    assert res.trajectory.duration == pytest.approx(4.0 * res.time_scale)
    r = max(float(np.max(res.trajectory.peak["velocity"] / LIM.velocity)),
            float(np.sqrt(np.max(res.trajectory.peak["acceleration"] / LIM.acceleration))))
    assert r == pytest.approx(1.0, rel=1e-8)  # touches its tightest limit


@pytest.mark.parametrize("name", list(LAWS))
def test_law_extrema_exact(name):
    law = LAWS[name]
    tau = np.linspace(0.0, 1.0, 400_001)
    values = law.evaluate(tau)
    for order in range(4):
        e = law.extrema(order)
        assert e.low == pytest.approx(values[order].min(), abs=1e-8)
        assert e.high == pytest.approx(values[order].max(), abs=1e-8)
        assert float(law.evaluate(e.tau_high)[order]) == e.high
    assert law.extrema(1).high == pytest.approx(law.peak_velocity, rel=1e-14)


def test_min_time_spline_result_is_its_trajectory_and_carries_its_report():
    """The contract: a timed result samples like a trajectory and reports its exact peaks against the limits."""
    from motionstack import Trajectory
    from motionstack.limits import Binding

    res = min_time_spline(Q, LIM)
    assert isinstance(res, Trajectory) and res.dof == 2
    t = np.linspace(0.0, res.duration, 7)
    np.testing.assert_array_equal(res.sample(t).q, res.trajectory.sample(t).q)
    peaks = res.report.peak_values()
    for name in ("velocity", "acceleration"):
        np.testing.assert_allclose(peaks[name], res.trajectory.peak[name], rtol=1e-12)
        np.testing.assert_allclose(res.report.peak_fractions()[name], res.trajectory.peak[name] / getattr(LIM, name),
                                   rtol=1e-12)
    b = res.report.binding
    assert isinstance(b, Binding) and b.joint in (1, 2) and b.quantity in ("velocity", "acceleration")
    assert b.fraction == pytest.approx(1.0, abs=1e-9)  # the fastest timing touches its tightest limit
    assert res.report.violations() == [] and res.warnings == ()
    with pytest.raises(ValueError):
        res.durations[0] = 0.0  # frozen results hold read-only arrays
