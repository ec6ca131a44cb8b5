"""Cartesian paths, over-fly and orientation interpolation (REFERENCE §5)."""

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from motionstack import InvalidInput
from motionstack.cartesian import (
    Arc,
    AxisAngleInterpolation,
    Circle,
    ConstantOrientation,
    EulerInterpolation,
    Line,
    OrientationSpline,
    SlerpInterpolation,
    blend,
    overfly,
    plan_pose_trajectory,
    polyline,
)
from motionstack.limits import CartesianLimits

POS_ATOL = 1e-4  # m: REFERENCE prints four decimals
FD = 1e-6


def test_overfly_worked_example_depart_distance():
    """004: A=(3,3), B=(1,9), C=(8,9), v1=1, v2=2; d1 = 3 → ΔT = 6, d2 = 6, A′, C′."""
    tr = overfly([3, 3], [1, 9], [8, 9], 1.0, 2.0, depart=3.0)
    assert tr.duration == pytest.approx(6.0)
    assert tr.land_distance == pytest.approx(6.0)
    np.testing.assert_allclose(tr.depart_point, [1.9487, 6.1540], atol=POS_ATOL)
    np.testing.assert_allclose(tr.land_point, [7.0, 9.0], atol=1e-12)


def test_overfly_worked_example_duration():
    """004: ΔT = 4 departs d1 = 2 before B and lands d2 = 4 after B."""
    tr = overfly([3, 3], [1, 9], [8, 9], 1.0, 2.0, duration=4.0)
    assert (tr.depart_distance, tr.land_distance) == pytest.approx((2.0, 4.0))
    ps = tr.sample(np.linspace(0, 4, 101))
    p, v, a = ps.position, ps.velocity, ps.acceleration
    k_ab = np.array([-2.0, 6.0]) / math.sqrt(40)
    np.testing.assert_allclose(v[0], 1.0 * k_ab, atol=1e-12)
    np.testing.assert_allclose(v[-1], [2.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(a, np.broadcast_to((np.array([2.0, 0.0]) - k_ab) / 4.0, a.shape), atol=1e-12)
    np.testing.assert_allclose(p[-1], tr.land_point, atol=1e-12)


def test_overfly_is_planar_in_3d():
    A, B, C = np.array([0.0, 0, 0]), np.array([1.0, 0.2, 0.3]), np.array([1.5, 1.0, 0.1])
    tr = overfly(A, B, C, 0.5, 0.8, duration=0.6)
    n = np.cross(B - A, C - B)
    p = tr.sample(np.linspace(0, tr.duration, 50)).position
    assert np.max(np.abs((p - B) @ n)) < 1e-12


def test_blend_line_arc_matches_position_and_velocity():
    line = Line([0.0, -1.0, 0.0], [1.0, 0.0, 0.0])
    arc = Arc.through([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0])
    tr = blend(line, arc, 0.4, 0.6, duration=0.5)
    ps = tr.sample([0.0, 0.5])
    p, v = ps.position, ps.velocity
    np.testing.assert_allclose(p[0], line.point(line.length - 0.1)[0], atol=1e-12)
    np.testing.assert_allclose(p[1], arc.point(0.15)[0], atol=1e-12)
    np.testing.assert_allclose(v[0], 0.4 * line.direction, atol=1e-12)
    np.testing.assert_allclose(v[1], 0.6 * arc.tangent(0.15)[0], atol=1e-12)
    # line → line: the cubic blend is the constant-acceleration parabola
    two = blend(Line([3, 3], [1, 9]), Line([1, 9], [8, 9]), 1.0, 2.0, depart=3.0)
    np.testing.assert_allclose(two.coefficients, overfly([3, 3], [1, 9], [8, 9], 1.0, 2.0, depart=3.0).coefficients, atol=1e-12)


def test_arc_through_three_points():
    rng = np.random.default_rng(4)
    for _ in range(20):
        center = rng.uniform(-1, 1, 3)
        R = Rotation.random(random_state=rng).as_matrix()
        r = rng.uniform(0.1, 2)
        ang = np.sort(rng.uniform(0, 2 * math.pi, 3))
        pts = [center + r * (R[:, 0] * math.cos(t) + R[:, 1] * math.sin(t)) for t in ang]
        arc = Arc.through(*pts)
        np.testing.assert_allclose(arc.center, center, atol=1e-9)
        assert arc.radius == pytest.approx(r, rel=1e-9)
        np.testing.assert_allclose(arc.point(arc.length)[0], pts[2], atol=1e-9)
        s = np.linspace(0, arc.length, 20001)
        assert np.min(np.linalg.norm(arc.point(s) - pts[1], axis=1)) < 1e-3 * r  # passes through the via
        assert arc.sweep == pytest.approx(ang[2] - ang[0], rel=1e-9)


def test_path_derivatives_by_finite_differences():
    paths = [
        Line([0, 0, 0], [1, 2, 3]),
        Arc.through([1, 0, 0], [0, 1, 0.2], [-1, 0, 0.4]),
        Circle([0, 0, 0], [0, 0, 1], 0.5),
        polyline([[0, 0, 0], [1, 0, 0], [1, 1, 0.5], [0, 1, 1]], blend=0.2),
    ]
    for path in paths:
        s = np.linspace(0.05, path.length - 0.05, 37)
        p, t, k = path.derivatives(s)
        np.testing.assert_allclose((path.point(s + FD) - path.point(s - FD)) / (2 * FD), t, atol=1e-7)
        np.testing.assert_allclose((path.tangent(s + FD) - path.tangent(s - FD)) / (2 * FD), k, atol=1e-5)
        np.testing.assert_allclose(np.linalg.norm(t, axis=1), 1.0, atol=1e-12)
        fine = np.linspace(0, path.length, 200001)
        assert np.sum(np.linalg.norm(np.diff(path.point(fine), axis=0), axis=1)) == pytest.approx(path.length, rel=1e-8)
        F = path.frame(s)
        np.testing.assert_allclose(F @ np.swapaxes(F, 1, 2), np.broadcast_to(np.eye(3), F.shape), atol=1e-9)


def test_cartesian_trapezoidal_timing_formula():
    """REFERENCE §5/§2: linear path, trapezoidal speed: T = (L·a + v²)/(a·v)."""
    L, v, a = 0.8, 0.25, 1.0
    lim = CartesianLimits(linear_velocity=v, linear_acceleration=a)
    tr = plan_pose_trajectory(Line([0, 0, 0], [0.8, 0, 0]), ConstantOrientation(np.eye(3)), lim, law="trapezoidal")
    assert tr.duration == pytest.approx((L * a + v * v) / (a * v), rel=1e-12)
    ps = tr.sample(np.linspace(0, tr.duration, 1001))
    assert np.max(np.linalg.norm(ps.velocity, axis=1)) == pytest.approx(v, rel=1e-9)
    np.testing.assert_allclose(ps.position[-1], [0.8, 0, 0], atol=1e-12)


def test_slerp_constant_angular_speed_and_equals_axis_angle():
    Ri = Rotation.random(random_state=1).as_matrix()
    Rf = Rotation.random(random_state=2).as_matrix()
    slerp, aa = SlerpInterpolation(Ri, Rf), AxisAngleInterpolation(Ri, Rf)
    u = np.linspace(0, 1, 101)
    Rs, ws, _ = slerp.evaluate(u, np.full_like(u, 2.0), np.zeros_like(u))
    Ra, wa, _ = aa.evaluate(u, np.full_like(u, 2.0), np.zeros_like(u))
    np.testing.assert_allclose(Rs, Ra, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(ws, axis=1), 2.0 * slerp.angle, rtol=1e-12)
    # under a linear law the angle between consecutive samples is constant
    steps = Rotation.from_matrix(Rs[1:]) * Rotation.from_matrix(Rs[:-1]).inv()
    np.testing.assert_allclose(steps.magnitude(), slerp.angle / 100, rtol=1e-9)
    np.testing.assert_allclose(Rs[[0, -1]], [Ri, Rf], atol=1e-12)


@pytest.mark.parametrize("make", [
    lambda a, b: AxisAngleInterpolation(a, b),
    lambda a, b: EulerInterpolation(a, b, "ZYZ"),
    lambda a, b: EulerInterpolation(a, b, "xyz"),
    lambda a, b: OrientationSpline(np.stack([a, Rotation.random(random_state=9).as_matrix(), b])),
])
def test_angular_velocity_and_acceleration_by_finite_differences(make):
    interp = make(Rotation.random(random_state=3).as_matrix(), Rotation.random(random_state=4).as_matrix())
    # u(t) = t²/2 + t/3 around t = 0.6 s: ud and udd non-zero
    def at(t):
        return interp.evaluate(np.array([0.5 * t * t + t / 3]), np.array([t + 1 / 3]), np.array([1.0]))
    t = 0.6
    Rm, wm, _ = at(t - FD)
    Rp, wp, _ = at(t + FD)
    _, w, a = at(t)
    fd_w = Rotation.from_matrix(Rp[0] @ Rm[0].T).as_rotvec() / (2 * FD)
    np.testing.assert_allclose(w[0], fd_w, atol=1e-6)
    np.testing.assert_allclose(a[0], (wp[0] - wm[0]) / (2 * FD), atol=1e-5)


def test_pose_trajectory_synchronises_position_and_orientation():
    lim = CartesianLimits(linear_velocity=0.5, linear_acceleration=2.0, linear_jerk=20.0,
                          angular_velocity=1.0, angular_acceleration=4.0)
    Rf = Rotation.from_euler("z", 90, degrees=True).as_matrix()
    tr = plan_pose_trajectory(Line([0, 0, 0], [0.5, 0, 0]), SlerpInterpolation(np.eye(3), Rf), lim)
    ps = tr.sample(np.linspace(0, tr.duration, 2001))
    # rotation is the binding axis: its speed peaks at the limit; position follows in phase
    assert np.max(np.linalg.norm(ps.angular_velocity, axis=1)) == pytest.approx(1.0, rel=1e-6)
    assert np.max(np.linalg.norm(ps.velocity, axis=1)) <= 0.5 * (1 + 1e-9)
    frac_s = ps.s / 0.5
    frac_angle = Rotation.from_matrix(ps.rotation).magnitude() / (math.pi / 2)
    np.testing.assert_allclose(frac_s, frac_angle, atol=1e-9)


def test_corner_curvature_slows_the_whole_motion_to_the_limits():
    lim = CartesianLimits(linear_velocity=0.5, linear_acceleration=2.0, linear_jerk=20.0)
    tr = plan_pose_trajectory(polyline([[0, 0, 0], [0.5, 0, 0], [0.5, 0.5, 0]], blend=0.05), ConstantOrientation(np.eye(3)), lim)
    assert tr.time_scale > 1
    ps = tr.sample(np.linspace(0, tr.duration, 4001))
    assert np.max(np.linalg.norm(ps.acceleration, axis=1)) <= 2.0 * (1 + 1e-6)
    with pytest.raises(Exception, match="exceeds the Cartesian limits"):
        plan_pose_trajectory(polyline([[0, 0, 0], [0.5, 0, 0], [0.5, 0.5, 0]], blend=0.05), ConstantOrientation(np.eye(3)), lim, strict=True)


@pytest.mark.parametrize(
    ("call", "fragment"),
    [
        (lambda: Line([0, 0, 0], [0, 0, 0]), "zero-length line"),
        (lambda: Arc.through([0, 0, 0], [1, 1, 1], [2, 2, 2]), "collinear"),
        (lambda: Arc.through([0, 0, 0], [0, 0, 0], [2, 2, 2]), "coincide"),
        (lambda: polyline([[0, 0, 0], [1, 0, 0], [1, 0.2, 0]], blend=0.5), "longer than the segments allow"),
        (lambda: overfly([3, 3], [1, 9], [8, 9], 1.0, 2.0, depart=10.0), "longer than the segments allow"),
        (lambda: overfly([3, 3], [1, 9], [8, 9], 1.0, 2.0), "exactly one of `duration`"),
        (lambda: overfly([3, 3], [1, 9], [8, 9], -1.0, 2.0, duration=1), "`v1` must be finite and > 0"),
        (lambda: SlerpInterpolation(np.eye(3) * 2, np.eye(3)), "R_i"),
        (lambda: CartesianLimits(linear_velocity=0.0, linear_acceleration=1.0), "`linear_velocity` must be finite and > 0"),
        (lambda: plan_pose_trajectory(Line([0, 0, 0], [1, 0, 0]), ConstantOrientation(np.eye(3)),
                                      CartesianLimits(linear_velocity=1.0, linear_acceleration=1.0, angular_velocity=1.0)),
         "give both `angular_velocity`"),
        (lambda: plan_pose_trajectory(Line([0, 0, 0], [1, 0, 0]), ConstantOrientation(np.eye(3)),
                                      CartesianLimits(linear_velocity=1.0)),
         "needs `linear_acceleration`"),
    ],
)
def test_bad_input(call, fragment):
    with pytest.raises(InvalidInput) as info:
        call()
    assert fragment in str(info.value)


def test_polyline_class_form_equals_function():
    from motionstack.cartesian import Polyline

    pts = [[0, 0, 0], [1, 0, 0], [1, 1, 0.5]]
    a, b = Polyline(pts, blend=0.2), polyline(pts, blend=0.2)
    s = np.linspace(0, a.length, 101)
    assert a.length == pytest.approx(b.length)
    np.testing.assert_allclose(a.point(s), b.point(s), atol=1e-15)
    assert not a.corners  # over-flown: no sharp corner left
    assert polyline(pts).corners[0][1] == pytest.approx(math.pi / 2)
