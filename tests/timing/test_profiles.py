"""Trapezoidal and double-S profiles: textbook references, properties, Ruckig cross-check."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from motionstack import InvalidInput
from motionstack.timing.double_s_profile import double_s
from motionstack.timing.trapezoidal import trapezoid, trapezoid_from_cruise, trapezoid_time_optimal

DEG = math.pi / 180
LIMIT_RTOL = 1e-9  # relative slack on limits at every sample (floating point only)
END_ATOL = 1e-9  # rad, rad/s: boundary conditions


def dense(p, n=4001):
    t = np.union1d(np.linspace(0.0, p.duration, n), p.breaks.ravel())
    return p.sample(t)


def test_tvp_worked_example():
    """000: ti = 0, tf = 4 s, Ta = 1 s, 0 → 30°, cruise 10°/s."""
    p = trapezoid(0.0, 30.0, duration=4.0, accel_time=1.0)
    s = p.sample([0.0, 0.5, 1.0, 2.0, 3.0, 3.5, 4.0])
    np.testing.assert_allclose(s.q[:, 0], [0.0, 1.25, 5.0, 15.0, 25.0, 28.75, 30.0], atol=1e-12)
    np.testing.assert_allclose(s.qd[:, 0], [0.0, 5.0, 10.0, 10.0, 10.0, 5.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(s.qdd[[1, 3, 5], 0], [10.0, 0.0, -10.0], atol=1e-12)


def test_trapezoid_from_cruise_velocity():
    """004: tb = (qi − qf + ω·tf)/ω."""
    p = trapezoid_from_cruise(0.0, 30.0, duration=4.0, cruise_velocity=10.0)
    assert p.breaks[0, 1] == pytest.approx((0 - 30 + 10 * 4) / 10)
    with pytest.raises(InvalidInput, match=r"must satisfy \|h\|/T < ω ≤ 2\|h\|/T"):
        trapezoid_from_cruise(0.0, 30.0, duration=4.0, cruise_velocity=20.0)


def test_trapezoid_time_optimal_formula():
    """REFERENCE §2: Ta = v/a, T = (L·a + v²)/(a·v) when L > v²/a."""
    v, a, big_l = 1.5, 2.0, 3.0
    p = trapezoid_time_optimal(0.0, big_l, velocity=v, acceleration=a)
    assert p.duration == pytest.approx((big_l * a + v * v) / (a * v), rel=1e-14)
    assert p.breaks[0, 3] == pytest.approx(v / a, rel=1e-14)


def test_trapezoid_triangular_case():
    v, a, big_l = 2.0, 1.0, 1.0  # L < v²/a: no cruise
    p = trapezoid_time_optimal(0.0, -big_l, velocity=v, acceleration=a)
    assert p.duration == pytest.approx(2 * math.sqrt(big_l / a), rel=1e-14)
    s = dense(p)
    assert np.max(np.abs(s.qd)) == pytest.approx(math.sqrt(a * big_l), rel=1e-9)
    assert s.q[-1, 0] == pytest.approx(-big_l, abs=END_ATOL)


def test_double_s_reaching_no_limit():
    """HOUSE_STYLE / REFERENCE: rest to rest reaching no limit lasts 4·(d/(2j))^(1/3)."""
    d, j = 1e-3, 50.0
    p = double_s(0.0, d, velocity=2.0, acceleration=5.0, jerk=j)
    assert p.duration == pytest.approx(4 * (d / (2 * j)) ** (1 / 3), rel=1e-13)


def test_double_s_reaching_all_limits():
    """Cruise and acceleration plateau: T = h/v + v/a + a/j."""
    h, v, a, j = 5.0, 2.0, 5.0, 50.0
    p = double_s(1.0, 1.0 + h, velocity=v, acceleration=a, jerk=j)
    assert p.duration == pytest.approx(h / v + v / a + a / j, rel=1e-13)
    pk = dense(p).peak
    assert pk["velocity"][0] == pytest.approx(v, rel=1e-12)
    assert pk["acceleration"][0] == pytest.approx(a, rel=1e-12)
    assert pk["jerk"][0] == pytest.approx(j, rel=1e-12)


def test_double_s_velocity_not_reached_acceleration_reached():
    h, v, a, j = 0.5, 2.0, 5.0, 50.0
    p = double_s(0.0, h, velocity=v, acceleration=a, jerk=j)
    pk = dense(p).peak
    assert pk["velocity"][0] < v
    assert pk["acceleration"][0] == pytest.approx(a, rel=1e-12)


limits = st.tuples(
    st.floats(0.1, 5.0), st.floats(0.1, 20.0), st.floats(1.0, 500.0)
)


@given(h=st.floats(-10.0, 10.0), lim=limits, f0=st.floats(-1.0, 1.0), f1=st.floats(-1.0, 1.0), rest=st.booleans())
def test_double_s_properties(h, lim, f0, f1, rest):
    """Boundary conditions, limits at every sample, continuity of q, q̇, q̈."""
    v, a, j = lim
    v0, v1 = (0.0, 0.0) if rest else (f0 * v, f1 * v)
    p = double_s(0.0, h, velocity=v, acceleration=a, jerk=j, v0=v0, v1=v1)
    s = dense(p)
    assert s.q[0, 0] == pytest.approx(0.0, abs=END_ATOL)
    assert s.q[-1, 0] == pytest.approx(h, abs=END_ATOL * max(1.0, abs(h)))
    assert s.qd[0, 0] == pytest.approx(v0, abs=END_ATOL)
    assert s.qd[-1, 0] == pytest.approx(v1, abs=END_ATOL * max(1.0, v))
    assert abs(s.qdd[0, 0]) <= 1e-9 * a and abs(s.qdd[-1, 0]) <= 1e-9 * a + 1e-12
    assert np.max(np.abs(s.qd)) <= v * (1 + LIMIT_RTOL)
    assert np.max(np.abs(s.qdd)) <= a * (1 + LIMIT_RTOL)
    assert np.max(np.abs(s.qddd)) <= j * (1 + LIMIT_RTOL)
    if rest and h != 0:
        assert np.all(np.sign(h) * np.diff(s.q[:, 0]) >= -1e-12)
    # continuity at every breakpoint: evaluate just before and after
    b = p.breaks[0, 1:-1]
    eps = 1e-10
    lo, hi = p.sample(np.clip(b - eps, 0, None)), p.sample(b + eps)
    np.testing.assert_allclose(lo.q, hi.q, atol=1e-8)
    np.testing.assert_allclose(lo.qd, hi.qd, atol=1e-7 * max(1.0, a))
    np.testing.assert_allclose(lo.qdd, hi.qdd, atol=1e-7 * max(1.0, j))


@given(h=st.floats(-10.0, 10.0), v=st.floats(0.1, 5.0), a=st.floats(0.1, 20.0), f0=st.floats(-1, 1), f1=st.floats(-1, 1))
def test_trapezoid_properties(h, v, a, f0, f1):
    p = trapezoid_time_optimal(0.0, h, velocity=v, acceleration=a, v0=f0 * v, v1=f1 * v)
    s = dense(p)
    assert s.q[-1, 0] == pytest.approx(h, abs=END_ATOL * max(1.0, abs(h)))
    assert s.qd[-1, 0] == pytest.approx(f1 * v, abs=END_ATOL * max(1.0, v))
    assert np.max(np.abs(s.qd)) <= v * (1 + LIMIT_RTOL)
    assert np.max(np.abs(s.qdd)) <= a * (1 + LIMIT_RTOL)


def _ruckig_duration(ruckig, h, v0, v1, v, a, j):
    inp = ruckig.InputParameter(1)
    inp.current_position, inp.target_position = [0.0], [h]
    inp.current_velocity, inp.target_velocity = [v0], [v1]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [v], [a], [j]
    traj = ruckig.Trajectory(1)
    ruckig.Ruckig(1).calculate(inp, traj)
    return traj.duration


@pytest.mark.parametrize("with_velocities", [False, True])
def test_double_s_matches_ruckig(with_velocities):
    """Time-optimal duration equals Ruckig's on 300 seeded random problems."""
    ruckig = pytest.importorskip("ruckig")
    rng = np.random.default_rng(7 + with_velocities)
    for _ in range(300):
        h = rng.uniform(-6, 6)
        v, a, j = rng.uniform(0.5, 3), rng.uniform(1, 10), rng.uniform(10, 200)
        v0, v1 = rng.uniform(-v, v, 2) if with_velocities else (0.0, 0.0)
        ours = double_s(0.0, h, velocity=v, acceleration=a, jerk=j, v0=v0, v1=v1).duration
        ref = _ruckig_duration(ruckig, h, v0, v1, v, a, j)
        assert ours == pytest.approx(ref, rel=1e-9, abs=1e-9)


@pytest.mark.parametrize(
    ("call", "fragment"),
    [
        (lambda: trapezoid(0, 1, duration=1.0, accel_time=0.6), "at most half of `duration`"),
        (lambda: trapezoid(0, 1, duration=-1.0, accel_time=0.1), "`duration` must be finite and > 0"),
        (lambda: trapezoid(0, np.nan, duration=1.0, accel_time=0.1), "`q1` must be finite"),
        (lambda: double_s(0, 1, velocity=1, acceleration=1, jerk=0), "`jerk` must be finite and > 0"),
        (lambda: double_s(0, 1, velocity=1, acceleration=1, jerk=1, v0=2), "`v0` = 2.0 exceeds the velocity limit"),
        (lambda: trapezoid_time_optimal(0, 1, velocity=0, acceleration=1), "`velocity` must be finite and > 0"),
    ],
)
def test_bad_input(call, fragment):
    with pytest.raises(InvalidInput) as info:
        call()
    assert fragment in str(info.value)
