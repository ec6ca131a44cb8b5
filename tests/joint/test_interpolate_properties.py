"""Properties on random knots (hypothesis, deterministic profile)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import CubicSpline

from motionstack import JointLimits
from motionstack.joint import interpolate
from motionstack.joint.travel_time import min_time_spline

PROFILE = settings(max_examples=40, deadline=None, derandomize=True)
POS_ATOL = 1e-9  # rad, scaled by the data below
LIMIT_RTOL = 1e-9


@st.composite
def knots(draw, min_n=2, max_n=9, max_dof=3, fixed_n=None):
    n = fixed_n or draw(st.integers(min_n, max_n))
    dof = draw(st.integers(1, max_dof))
    steps = draw(st.lists(st.floats(0.05, 3.0), min_size=n - 1, max_size=n - 1))
    t0 = draw(st.floats(-5.0, 5.0))
    t = t0 + np.concatenate([[0.0], np.cumsum(steps)])
    flat = draw(st.lists(st.floats(-3.0, 3.0), min_size=n * dof, max_size=n * dof))
    return t, np.array(flat).reshape(n, dof)


def one_sided(pp, order):
    c = pp.coeffs
    for _ in range(order):
        c = c[..., 1:] * np.arange(1, c.shape[-1])
    length = np.diff(pp.breaks, axis=1)
    left = np.sum(c * length[..., None] ** np.arange(c.shape[-1]), axis=-1)[:, :-1]
    return left, c[:, 1:, 0]


def scale(q):
    return max(1.0, float(np.max(np.abs(q))))


@PROFILE
@given(knots(), st.sampled_from(["clamped", "natural", "periodic"]))
def test_spline_through_points_c2_and_matches_scipy(data, bc):
    t, q = data
    if bc == "periodic":
        q = q.copy()
        q[-1] = q[0]
    traj = interpolate(q, method="spline", bc=bc, times=t)
    sc = scale(q) * max(1.0, 1.0 / np.min(np.diff(t))) ** 2
    np.testing.assert_allclose(traj.knot_positions, q, atol=POS_ATOL * scale(q))
    for order in (0, 1, 2):
        left, right = one_sided(traj.piecewise, order)
        np.testing.assert_allclose(left, right, atol=1e-8 * sc)
    if not (bc == "periodic" and q.shape[0] < 3):
        ref = CubicSpline(t, q, bc_type=bc)
        np.testing.assert_allclose(traj.knot_velocities, ref(t, 1), atol=1e-8 * sc)


@pytest.mark.filterwarnings("ignore::motionstack.joint.polynomial_fit.IllConditioned")
@PROFILE
@given(knots(), st.sampled_from(["polynomial", "cubic", "353", "434"]))
def test_through_the_points(data, method):
    t, q = data
    if method in ("353", "434"):
        if q.shape[0] < 4:
            return
        t, q = t[:4], q[:4]
    if method == "polynomial" and q.shape[0] > 7:
        t, q = t[:7], q[:7]
    traj = interpolate(q, method=method, times=t)
    assert traj.duration == pytest.approx(t[-1] - t[0])
    cond = traj.condition_number or 1.0
    np.testing.assert_allclose(traj.knot_positions, q, atol=1e-12 * cond * scale(q) + POS_ATOL)
    left, right = one_sided(traj.piecewise, 1)
    np.testing.assert_allclose(left, right, atol=1e-7 * scale(q) / np.min(np.diff(t)) * cond)


@PROFILE
@given(knots(), st.booleans())
def test_lspb_accelerations_and_ends(data, exact):
    t, q = data
    traj = interpolate(q, method="lspb", exact_via=exact, times=t)
    acc = traj.parameters["acceleration"]
    peak = traj.peak
    assert np.all(peak["acceleration"] <= acc * (1 + LIMIT_RTOL))
    np.testing.assert_allclose(traj.knot_positions[[0, -1]], q[[0, -1]], atol=POS_ATOL * scale(q))
    np.testing.assert_allclose(traj.knot_velocities[[0, -1]], 0.0, atol=1e-9 * scale(q) / np.min(np.diff(t)))
    if exact:
        assert traj.passes_through_points
    left, right = one_sided(traj.piecewise, 1)
    np.testing.assert_allclose(left, right, atol=1e-8 * scale(q) / np.min(np.diff(t)))


@PROFILE
@given(knots())
def test_tvp_ends_at_rest_and_keeps_duration(data):
    t, q = data
    traj = interpolate(q, method="tvp", times=t)
    assert traj.duration == pytest.approx(t[-1] - t[0])
    s = traj.sample([0.0, traj.duration])
    np.testing.assert_allclose(s.q, q[[0, -1]], atol=POS_ATOL * scale(q))
    np.testing.assert_allclose(s.qd, 0.0, atol=1e-9 * scale(q) / np.min(np.diff(t)))


@settings(max_examples=25, deadline=None, derandomize=True)
@given(knots(max_n=6), st.sampled_from(["cubic", "spline", "lspb", "tvp", "polynomial"]))
def test_times_from_limits_never_exceed_them(data, method):
    _, q = data
    dof = q.shape[1]
    if np.any(np.all(np.abs(np.diff(q, axis=0)) < 1e-3, axis=1)):
        return  # a segment without motion has no duration from the limits
    lim = JointLimits(velocity=np.linspace(0.5, 2.0, dof), acceleration=np.linspace(1.0, 4.0, dof))
    traj = interpolate(q, method=method, limits=lim)
    s = traj.sample(np.linspace(0.0, traj.duration, 5001))
    assert np.all(np.abs(s.qd) <= lim.velocity * (1 + LIMIT_RTOL))
    assert np.all(np.abs(s.qdd) <= lim.acceleration * (1 + LIMIT_RTOL))
    p = traj.peak
    assert np.all(p["velocity"] <= lim.velocity * (1 + LIMIT_RTOL))
    assert np.all(p["acceleration"] <= lim.acceleration * (1 + LIMIT_RTOL))


@settings(max_examples=12, deadline=None, derandomize=True)
@given(knots(min_n=3, max_n=6, max_dof=2))
def test_min_time_spline_never_loses_to_uniform(data):
    _, q = data
    if np.any(np.all(np.abs(np.diff(q, axis=0)) < 1e-3, axis=1)):
        return
    lim = JointLimits(velocity=1.0, acceleration=3.0)
    res = min_time_spline(q, lim)
    assert res.duration <= res.uniform_duration * (1 + 1e-12)
    p = res.trajectory.peak
    assert np.all(p["velocity"] <= 1.0 * (1 + LIMIT_RTOL))
    assert np.all(p["acceleration"] <= 3.0 * (1 + LIMIT_RTOL))
