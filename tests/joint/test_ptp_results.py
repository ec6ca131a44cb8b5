"""PointToPoint results: per-joint minimum durations (against Ruckig), exact extrema."""

from __future__ import annotations

import numpy as np
import pytest
import ruckig

from motionstack import JointLimits
from motionstack.errors import InvalidInput
from motionstack.joint import PointToPoint, point_to_point
from motionstack.limits import Binding

V, A, J = np.array([2.0, 1.5, 3.0]), np.array([5.0, 4.0, 8.0]), np.array([50.0, 30.0, 90.0])
LIM = JointLimits(velocity=V, acceleration=A, jerk=J)


def ruckig_trajectory(q0, q1, v0, v1):
    inp = ruckig.InputParameter(3)
    inp.current_position, inp.target_position = list(q0), list(q1)
    inp.current_velocity, inp.target_velocity = list(v0), list(v1)
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = V.tolist(), A.tolist(), J.tolist()
    traj = ruckig.Trajectory(3)
    assert ruckig.Ruckig(3).calculate(inp, traj) in (ruckig.Result.Working, ruckig.Result.Finished)
    return traj


@pytest.mark.parametrize("seed", range(8))
def test_min_durations_match_ruckig(seed):
    rng = np.random.default_rng(seed)
    q0, q1 = rng.uniform(-2, 2, 3), rng.uniform(-2, 2, 3)
    v0, v1 = (rng.uniform(-0.8, 0.8, 3) * V if seed % 2 else np.zeros(3) for _ in range(2))
    ours = point_to_point(q0, q1, limits=LIM, law="double_s", v0=v0, v1=v1)
    ref = ruckig_trajectory(q0, q1, v0, v1)
    np.testing.assert_allclose(ours.min_durations, ref.independent_min_durations, rtol=1e-7, atol=1e-9)
    assert ours.duration == pytest.approx(ref.duration, rel=1e-7)
    assert isinstance(ours, PointToPoint)
    assert float(np.max(ours.min_durations)) == pytest.approx(ours.duration, rel=1e-9) or ours.binding == Binding("synchronization", None)


@pytest.mark.filterwarnings("ignore::motionstack.errors.LimitWarning")
@pytest.mark.parametrize("law", ["cubic", "quintic", "septic", "harmonic", "cycloidal", "trapezoidal", "double_s"])
def test_extrema_match_dense_samples(law):
    q0, q1 = np.array([0.3, -0.2, 1.0]), np.array([-1.1, 0.9, 1.0])
    lim = LIM if law != "trapezoidal" else JointLimits(velocity=V, acceleration=A)
    m = point_to_point(q0, q1, limits=lim, law=law)
    t = np.linspace(0.0, m.duration, 200_001)
    s = m.sample(t)
    for order, arr in enumerate((s.q, s.qd, s.qdd, s.qddd)):
        e = m.extrema(order)
        tol = 1e-6 * max(1.0, float(np.max(np.abs(arr))))  # dense samples of smooth pieces
        np.testing.assert_allclose(e.low, arr.min(axis=0), atol=tol)
        np.testing.assert_allclose(e.high, arr.max(axis=0), atol=tol)
        if order < 3:  # the value is attained there (jerk steps at breaks: either side)
            at = m.sample(e.t_high)
            got = (at.q, at.qd, at.qdd)[order][np.arange(3), np.arange(3)]
            np.testing.assert_allclose(got, e.high, atol=tol)
    np.testing.assert_allclose(m.peak["velocity"], np.max(np.abs(s.qd), axis=0), rtol=1e-6, atol=1e-12)


def test_min_durations_of_laws_are_per_joint_scaling():
    m = point_to_point([0.0, 0.0, 0.0], [1.0, -0.5, 0.0], limits=LIM, law="quintic")
    for k, h in enumerate((1.0, 0.5, 0.0)):
        alone = 0.0 if h == 0 else point_to_point([0.0], [h], limits=JointLimits(
            velocity=V[k], acceleration=A[k], jerk=J[k]), law="quintic").duration
        assert m.min_durations[k] == pytest.approx(alone, rel=1e-12)
    assert m.duration == pytest.approx(float(np.max(m.min_durations)))


def test_min_durations_of_boundary_polynomial():
    lim = JointLimits(velocity=[2.0, 2.0], acceleration=[5.0, 5.0])
    m = point_to_point([0.0, 0.0], [1.0, 0.2], limits=lim, law="cubic", v0=[0.5, 1.0])
    for k in range(2):
        alone = point_to_point([0.0], [[1.0, 0.2][k]], limits=JointLimits(velocity=2.0, acceleration=5.0),
                               law="cubic", v0=[[0.5, 1.0][k]])
        assert m.min_durations[k] == pytest.approx(alone.duration, rel=1e-9)
    assert m.duration >= float(np.max(m.min_durations)) * (1 - 1e-9)


def test_extrema_order_is_validated():
    m = point_to_point([0.0], [1.0], duration=1.0, law="cubic")
    with pytest.raises(InvalidInput, match="order"):
        m.extrema(4)
    with pytest.raises(InvalidInput, match="order"):
        m.extrema(True)
