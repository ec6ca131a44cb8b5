"""Multi-point interpolation against the textbook: REFERENCE §4, 000 pp. 63–82, 004 §5.5.

The worked example of 000 (t = 0, 2, 4, 8, 10 s; q = 10, 20, 0, 30, 40°) for every method,
the spline against scipy's CubicSpline, continuity at the knots, the 3-5-3 / 4-3-4
boundary conditions and the Vandermonde condition-number table of 000 p. 66.
"""

import warnings

import numpy as np
import pytest

from motionstack.joint import METHODS, interpolate
from motionstack.joint.polynomial_fit import IllConditioned

T_REF = np.array([0.0, 2.0, 4.0, 8.0, 10.0])  # s
Q_REF = np.radians([10.0, 20.0, 0.0, 30.0, 40.0])  # rad
V_GIVEN = np.radians([0.0, -10.0, 10.0, 3.0, 0.0])  # rad/s, 000 p. 68
# 3-5-3 / 4-3-4 need four knots (start, lift-off, set-down, goal): the worked example
# without its middle knot.
T_THREE = T_REF[[0, 1, 3, 4]]
Q_THREE = Q_REF[[0, 1, 3, 4]]

POS_ATOL = 1e-10  # rad
VEL_ATOL = 1e-10  # rad/s
ACC_ATOL = 1e-9  # rad/s²
DEG_ATOL = 1e-9  # degrees (or °/s, °/s²) on values computed by hand

THROUGH = {"polynomial": True, "cubic": True, "spline": True, "lspb": False, "tvp": False, "353": True, "434": True}
# Highest derivative continuous at the knots (000 pp. 67, 71; 004 §5.5.5).
CONTINUOUS_ORDER = {"polynomial": 3, "cubic": 1, "spline": 2, "lspb": 1, "tvp": 1, "353": 2, "434": 2}


def worked(method, **options):
    if method in ("353", "434"):
        return interpolate(Q_THREE, method=method, times=T_THREE, **options)
    return interpolate(Q_REF, method=method, times=T_REF, **options)


def one_sided(pp, order):
    """Left and right limits of the ``order``-th derivative at the interior breaks."""
    breaks, coeffs = pp.breaks, pp.coeffs
    dof, k, w = coeffs.shape
    c = coeffs
    for _ in range(order):
        c = c[..., 1:] * np.arange(1, c.shape[-1]) if c.shape[-1] > 1 else np.zeros_like(c)
    length = np.diff(breaks, axis=1)
    powers = length[..., None] ** np.arange(c.shape[-1])
    left = np.sum(c * powers, axis=-1)[:, :-1]
    right = c[:, 1:, 0]
    return left, right


@pytest.mark.parametrize("method", METHODS)
def test_worked_example_every_method(method):
    """000 pp. 65–82: ends reached at rest where promised; through the points where promised."""
    traj = worked(method)
    t_knots = T_THREE if method in ("353", "434") else T_REF
    q_knots = Q_THREE if method in ("353", "434") else Q_REF
    assert traj.duration == pytest.approx(10.0, abs=1e-12)
    assert traj.dof == 1
    s = traj.sample(t_knots)
    assert s.q.shape == (t_knots.size, 1)
    assert traj.passes_through_points is THROUGH[method]
    if THROUGH[method]:
        np.testing.assert_allclose(s.q[:, 0], q_knots, rtol=0, atol=POS_ATOL)
    else:
        assert traj.max_knot_error > 1e-3
    np.testing.assert_allclose(s.q[[0, -1], 0], q_knots[[0, -1]], rtol=0, atol=POS_ATOL)
    if method != "polynomial":  # the single polynomial has free end velocities
        np.testing.assert_allclose(s.qd[[0, -1], 0], 0.0, rtol=0, atol=VEL_ATOL)


def test_cubic_given_knot_velocities():
    """000 p. 68: cubics with q̇ = 0, −10, 10, 3, 0 °/s; accelerations by hand from REFERENCE §4."""
    traj = interpolate(Q_REF, method="cubic", velocities=V_GIVEN, times=T_REF)
    np.testing.assert_allclose(traj.knot_velocities[:, 0], V_GIVEN, rtol=0, atol=VEL_ATOL)
    np.testing.assert_allclose(traj.knot_positions[:, 0], Q_REF, rtol=0, atol=POS_ATOL)
    # Segment 1: a2 = (3·5 − 2·0 + 10)/2 = 12.5 °/s², a3 = (−10 + 0 − 10)/4 = −5 °/s³.
    s = traj.sample([0.0, 2.0 - 1e-12])
    assert np.degrees(s.qdd[0, 0]) == pytest.approx(25.0, abs=DEG_ATOL)
    assert np.degrees(s.qdd[1, 0]) == pytest.approx(-35.0, abs=1e-6)
    assert np.degrees(traj.peak["acceleration"][0]) == pytest.approx(40.0, abs=DEG_ATOL)


def test_cubic_sign_rule_velocities():
    """000 p. 69: slopes 5, −10, 7.5, 5 °/s give knot velocities 0, 0, 0, 6.25, 0 °/s."""
    traj = interpolate(Q_REF, method="cubic", times=T_REF)
    np.testing.assert_allclose(np.degrees(traj.knot_velocities[:, 0]), [0, 0, 0, 6.25, 0], rtol=0, atol=DEG_ATOL)


@pytest.mark.parametrize("bc", ["clamped", "natural", "periodic"])
def test_spline_matches_scipy_cubic_spline(bc):
    """Knot velocities (and the whole curve) agree with scipy.interpolate.CubicSpline."""
    interp = pytest.importorskip("scipy.interpolate")
    q = Q_REF.copy()
    if bc == "periodic":
        q[-1] = q[0]
    traj = interpolate(q, method="spline", bc=bc, times=T_REF)
    ref = interp.CubicSpline(T_REF, q, bc_type=bc)
    np.testing.assert_allclose(traj.knot_velocities[:, 0], ref(T_REF, 1), rtol=0, atol=1e-10)
    t = np.linspace(0.0, 10.0, 1001)
    s = traj.sample(t)
    for order, ours in enumerate((s.q, s.qd, s.qdd, s.qddd)):
        # Jerk is piecewise constant: compare inside the pieces (scipy wraps at the end).
        inside = slice(None) if order < 3 else slice(0, -1)
        np.testing.assert_allclose(ours[inside, 0], ref(t[inside], order), rtol=0, atol=1e-10)


def test_spline_assigned_end_velocities_match_scipy_multi_joint():
    interp = pytest.importorskip("scipy.interpolate")
    rng = np.random.default_rng(3)
    t = np.cumsum(rng.uniform(0.2, 1.5, 30))
    q = rng.normal(size=(30, 4))
    vs, ve = rng.normal(size=4), rng.normal(size=4)
    traj = interpolate(q, method="spline", v0=vs, v1=ve, times=t)
    ref = interp.CubicSpline(t, q, bc_type=((1, vs), (1, ve)))
    np.testing.assert_allclose(traj.knot_velocities, ref(t, 1), rtol=0, atol=1e-10)


def test_spline_reproduces_cubic_exactly():
    """A clamped spline with the true end slopes reproduces x³ (scipy's analytic reference)."""
    t = np.array([0.0, 0.3, 1.1, 1.5, 2.6, 3.0])
    traj = interpolate(t**3, method="spline", v0=0.0, v1=3 * 3.0**2, times=t)
    tt = np.linspace(0, 3, 301)
    s = traj.sample(tt)
    np.testing.assert_allclose(s.q[:, 0], tt**3, rtol=0, atol=1e-12)
    np.testing.assert_allclose(s.qdd[:, 0], 6 * tt, rtol=0, atol=1e-10)


def test_spline_worked_example_knot_velocities():
    """000 p. 79 (v1 = v5 = 0): the tridiagonal system of REFERENCE §4 solved by hand."""
    big_t = np.diff(T_REF)
    qd = np.degrees(Q_REF)
    a = np.zeros((3, 3))
    c = np.zeros(3)
    for k in range(3):
        a[k, k] = 2 * (big_t[k] + big_t[k + 1])
        if k > 0:
            a[k, k - 1] = big_t[k + 1]
        if k < 2:
            a[k, k + 1] = big_t[k]
        c[k] = 3 / (big_t[k] * big_t[k + 1]) * (big_t[k] ** 2 * (qd[k + 2] - qd[k + 1]) + big_t[k + 1] ** 2 * (qd[k + 1] - qd[k]))
    expected = np.linalg.solve(a, c)
    traj = worked("spline")
    np.testing.assert_allclose(np.degrees(traj.knot_velocities[1:-1, 0]), expected, rtol=0, atol=DEG_ATOL)


@pytest.mark.parametrize("method", METHODS)
def test_continuity_at_knots(method):
    """Position and velocity always continuous; acceleration where the method promises it."""
    traj = worked(method)
    for order, atol in ((0, POS_ATOL), (1, VEL_ATOL), (2, ACC_ATOL)):
        if order > CONTINUOUS_ORDER[method]:
            continue
        left, right = one_sided(traj.piecewise, order)
        np.testing.assert_allclose(left, right, rtol=0, atol=atol)


@pytest.mark.parametrize("method", ["cubic", "lspb", "tvp"])
def test_acceleration_jumps_where_not_promised(method):
    left, right = one_sided(worked(method).piecewise, 2)
    assert np.max(np.abs(left - right)) > 1e-3


@pytest.mark.parametrize("method", ["353", "434"])
def test_three_segment_boundary_conditions(method):
    """004 §5.5.5: rest at both ends (v = a = 0), through lift-off and set-down, C² inside."""
    traj = worked(method)
    s = traj.sample(T_THREE)
    np.testing.assert_allclose(s.q[:, 0], Q_THREE, rtol=0, atol=POS_ATOL)
    np.testing.assert_allclose(s.qd[[0, -1], 0], 0.0, rtol=0, atol=VEL_ATOL)
    np.testing.assert_allclose(s.qdd[[0, -1], 0], 0.0, rtol=0, atol=ACC_ATOL)
    for order in (0, 1, 2):
        left, right = one_sided(traj.piecewise, order)
        np.testing.assert_allclose(left, right, rtol=0, atol=ACC_ATOL)


@pytest.mark.parametrize(("method", "degrees"), [("353", (3, 5, 3)), ("434", (4, 3, 4))])
def test_three_segment_degrees(method, degrees):
    coeffs = worked(method).piecewise.coeffs[0]
    for seg, d in enumerate(degrees):
        assert np.all(coeffs[seg, d + 1 :] == 0.0)
        assert abs(coeffs[seg, d]) > 1e-9


@pytest.mark.parametrize("method", ["353", "434"])
def test_three_segment_assigned_boundary_states(method):
    bc = {"v0": 0.3, "v1": -0.2, "a0": 0.5, "a1": -0.1}
    traj = interpolate(np.c_[Q_THREE, -Q_THREE], method=method, times=T_THREE, **bc)
    s = traj.sample([0.0, 10.0])
    np.testing.assert_allclose(s.qd[0], 0.3, atol=VEL_ATOL)
    np.testing.assert_allclose(s.qd[1], -0.2, atol=VEL_ATOL)
    np.testing.assert_allclose(s.qdd[0], 0.5, atol=ACC_ATOL)
    np.testing.assert_allclose(s.qdd[1], -0.1, atol=ACC_ATOL)


@pytest.mark.parametrize(
    ("n", "cond"),
    [(3, 15.1), (4, 98.87), (5, 686.4), (6, 4924.0), (10, 1.519e7)],
)
def test_vandermonde_condition_number_table(n, cond):
    """000 p. 66: condition number of the Vandermonde matrix for t_i equally spaced on [0, 1]."""
    traj = interpolate(np.zeros(n), method="polynomial", times=np.linspace(0, 1, n))
    assert traj.condition_number == pytest.approx(cond, rel=1e-3)


def test_polynomial_warns_when_ill_conditioned():
    t = np.linspace(0.0, 5.0, 16)
    with pytest.warns(IllConditioned, match=r"condition number .* unreliable"):
        interpolate(np.sin(t), method="polynomial", times=t)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        interpolate(Q_REF, method="polynomial", times=T_REF)


def test_polynomial_worked_example_coefficients():
    """000 p. 65: the degree-4 polynomial solves the Vandermonde system T a = Q."""
    traj = worked("polynomial")
    a = np.linalg.solve(np.vander(T_REF, increasing=True), Q_REF)
    np.testing.assert_allclose(traj.piecewise.coeffs[0, 0], a, rtol=1e-10, atol=1e-14)


def test_lspb_blends_and_near_passage():
    """000 p. 81: parabolic blends at ±a, straight lines between; via points missed by a·w²/8."""
    acc = np.radians(40.0)
    traj = interpolate(Q_REF, method="lspb", acceleration=acc, times=T_REF)
    w = traj.parameters["blend_widths"][:, 0]
    slopes = traj.parameters["slopes"][:, 0]
    # Every blend piece accelerates at exactly ±a; every straight piece has zero acceleration.
    c = traj.piecewise.coeffs[0]
    np.testing.assert_allclose(np.abs(2 * c[0::2, 2])[w > 0], acc, rtol=1e-12)
    np.testing.assert_allclose(c[1::2, 2], 0.0, atol=0)
    # Inner straight slopes are the chords (q_{k+1} − q_k)/T_k.
    np.testing.assert_allclose(slopes[1:-1], np.diff(Q_REF)[1:-1] / np.diff(T_REF)[1:-1], rtol=1e-12)
    # Deviation at a via time: a·w²/8 towards the inside of the corner.
    dev = traj.knot_positions[1:-1, 0] - Q_REF[1:-1]
    np.testing.assert_allclose(np.abs(dev), acc * w[1:-1] ** 2 / 8, rtol=1e-9)
    # First blend from rest: q = q1 + a t²/2.
    t = np.linspace(0, w[0], 5)
    np.testing.assert_allclose(traj.sample(t).q[:, 0], Q_REF[0] + 0.5 * acc * t**2, atol=POS_ATOL)


def test_lspb_exact_via_passes_through():
    """004 Fig. 5.9: pseudo via points D, E around each via point; the path goes through it."""
    traj = interpolate(Q_REF, method="lspb", exact_via=True, acceleration=np.radians(60.0), times=T_REF)
    assert traj.passes_through_points
    np.testing.assert_allclose(traj.knot_positions[:, 0], Q_REF, rtol=0, atol=POS_ATOL)
    # Each via point lies on a straight part: zero acceleration there.
    np.testing.assert_allclose(traj.knot_accelerations[1:-1, 0], 0.0, atol=0)
    assert traj.parameters["pseudo_times"].shape == (8,)


def test_tvp_lecture_trapezoid():
    """REFERENCE §2 TVP example: T = 4 s, Ta = 1 s, 0 → 30° cruises at 10 °/s."""
    traj = interpolate(np.radians([0.0, 30.0]), method="tvp", accel_time=1.0, times=[0.0, 4.0])
    assert np.degrees(traj.peak["velocity"][0]) == pytest.approx(10.0, rel=1e-12)
    assert np.degrees(traj.peak["acceleration"][0]) == pytest.approx(10.0, rel=1e-12)
    assert traj.passes_through_points


def _trapezoid_velocity(t, start, duration, ramp, h):
    """One rest-to-rest symmetric trapezoid's velocity, written independently of the library."""
    vc = h / (duration - ramp)
    x = t - start
    up = np.clip(x / ramp, 0.0, 1.0)
    down = np.clip((duration - x) / ramp, 0.0, 1.0)
    return vc * np.minimum(up, down) * ((x >= 0) & (x <= duration))


@pytest.mark.parametrize("timing", ["times", "limits"])
def test_tvp_is_superposition_of_trapezoids(timing):
    """000 p. 82: the velocity is the sum of the single moves' trapezoidal velocities."""
    from motionstack import JointLimits

    q = np.radians(np.c_[[10.0, 20.0, 0.0, 30.0, 40.0], [0.0, 10.0, 30.0, 35.0, 20.0]])
    if timing == "times":
        traj = interpolate(q, method="tvp", times=T_REF)
        ramp = np.full(4, traj.parameters["accel_time"])
    else:
        traj = interpolate(q, method="tvp", limits=JointLimits(velocity=[1.0, 0.5], acceleration=[2.0, 1.0]))
        ramp = traj.parameters["ramp_times"]
    starts, durations = traj.parameters["starts"], traj.parameters["durations"]
    t = np.linspace(0, traj.duration, 4001)
    expected = sum(_trapezoid_velocity(t[:, None], starts[k], durations[k], ramp[k], np.diff(q, axis=0)[k]) for k in range(4))
    np.testing.assert_allclose(traj.sample(t).qd, expected, rtol=0, atol=1e-12)
    # It does not stop at the via points where a joint keeps its direction (knot 3 here).
    assert np.all(np.abs(traj.knot_velocities[3]) > 1e-3)


def test_points_2d_and_shape_rule():
    q = np.c_[Q_REF, 2 * Q_REF, -Q_REF]
    traj = interpolate(q, method="spline", times=T_REF + 5.0)
    assert traj.start_time == 5.0
    np.testing.assert_allclose(traj.knot_times, T_REF)
    assert traj.sample(3.0).q.shape == (1, 3)
    assert traj.sample(np.linspace(0, 10, 7)).qdd.shape == (7, 3)
    # Outside [0, duration]: clamped to the end states.
    s = traj.sample([-1.0, 11.0])
    np.testing.assert_allclose(s.q, q[[0, -1]], atol=POS_ATOL)
