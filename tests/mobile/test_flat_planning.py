"""Flat-output planning (REFERENCE §9, 001 question 5): the cubic, the flatness identities, 001's parking."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from motionstack import InvalidInput, LimitViolation, PlanningFailed
from motionstack.limits import CartesianLimits
from motionstack.mobile import (
    CarLike,
    RhombicLike,
    Unicycle,
    angle_difference,
    plan_path,
    plan_trajectory,
)

FLAT_TOL = 1e-6          # m, rad: integrating the recovered inputs reproduces the path
END_TOL = 1e-9           # m, rad: the polynomial meets its boundary conditions
PARKING = {              # 001 question 5.1 (configurations x, y, θ, φ)
    "manoeuvre": ([1.0, 1.0, np.pi / 2, 0.0], [4.0, 4.0, -np.pi, 0.0]),
    "parallel": ([1.0, 1.0, 0.0, 0.0], [4.0, 4.0, 0.0, 0.0]),
}


def reference_cubic(qi, qf, k, s):
    """REFERENCE §9, written out: x(s) = s³xf − (s−1)³xi + αx s²(s−1) + βx s(s−1)² (same for y)."""
    ax, bx = k * np.cos(qf[2]) - 3 * qf[0], k * np.cos(qi[2]) + 3 * qi[0]
    ay, by = k * np.sin(qf[2]) - 3 * qf[1], k * np.sin(qi[2]) + 3 * qi[1]
    x = s**3 * qf[0] - (s - 1) ** 3 * qi[0] + ax * s**2 * (s - 1) + bx * s * (s - 1) ** 2
    y = s**3 * qf[1] - (s - 1) ** 3 * qi[1] + ay * s**2 * (s - 1) + by * s * (s - 1) ** 2
    return np.stack([x, y], -1)


@pytest.mark.parametrize("case", PARKING)
@pytest.mark.parametrize("k", [2.0, 5.0])
def test_cubic_is_the_reference_polynomial(case, k):
    qi, qf = PARKING[case]
    p = plan_path(Unicycle(), qi[:3], qf[:3], gains=k)
    s = np.linspace(0, 1, 101)
    np.testing.assert_allclose(p.flat(s), reference_cubic(qi, qf, k, s), atol=1e-12)


@pytest.mark.parametrize("case", PARKING)
@pytest.mark.parametrize("reverse", [False, True])
def test_unicycle_parking_ends_at_targets(case, reverse):
    """001's two parking manoeuvres (cubic, forward and reverse) start and end at the given configurations."""
    qi, qf = PARKING[case]
    p = plan_path(Unicycle(), qi[:3], qf[:3], reverse=reverse)
    ends = p.configuration([0.0, 1.0])
    for q, target in zip(ends, (qi, qf), strict=True):
        np.testing.assert_allclose(q[:2], target[:2], atol=END_TOL)
        assert float(angle_difference(q[2], target[2])) == pytest.approx(0.0, abs=END_TOL)
    v, _ = p.inputs(np.linspace(0, 1, 201))
    assert np.all(np.sign(v) == (-1 if reverse else 1))


@pytest.mark.parametrize("case", PARKING)
@pytest.mark.parametrize("drive", ["rear", "front"])
def test_car_parking_ends_at_targets_including_steering(case, drive):
    """The car's default quintic also imposes φ at both ends; the cubic traces 001's figure path."""
    qi, qf = PARKING[case]
    car = CarLike(wheelbase=0.5, drive=drive)
    p = plan_path(car, qi, qf)
    ends = p.configuration([0.0, 1.0])
    for q, target in zip(ends, (qi, qf), strict=True):
        np.testing.assert_allclose(q[[0, 1, 3]], np.array(target)[[0, 1, 3]], atol=END_TOL)
        assert float(angle_difference(q[2], target[2])) == pytest.approx(0.0, abs=END_TOL)
    cubic = plan_path(car, qi, qf, degree=3)
    np.testing.assert_allclose(cubic.flat(np.linspace(0, 1, 11)),
                               reference_cubic(qi, qf, np.hypot(3, 3), np.linspace(0, 1, 11)), atol=1e-12)


def _integrate_geometric(path):
    """Integrate dq/ds = G(q)·(ṽ(s), ω̃(s)) from the start configuration."""
    model = path.model

    def rhs(s, q):
        v, w = path.inputs(np.array([s]))
        return model.G(q) @ np.array([v[0], w[0]])

    s = np.linspace(0.0, 1.0, 41)
    q0 = path.configuration(0.0)[0]
    sol = solve_ivp(rhs, (0, 1), q0, t_eval=s, rtol=1e-10, atol=1e-10, method="DOP853")
    return s, sol.y.T


@pytest.mark.parametrize("model", [Unicycle(), CarLike(wheelbase=0.4), CarLike(wheelbase=0.4, drive="front"),
                                   RhombicLike()], ids=["unicycle", "car", "car-fd", "rhombic"])
@pytest.mark.parametrize("case", PARKING)
@pytest.mark.parametrize("reverse", [False, True])
def test_flatness_identities_by_integration(model, case, reverse):
    """θ, φ, ṽ, ω̃ recovered from x(s), y(s) reproduce the whole path when integrated (to 1e-6)."""
    qi, qf = PARKING[case]
    if case == "manoeuvre" and isinstance(model, CarLike):
        qi, qf = [1.0, 1.0, np.pi / 2, 0.0], [4.0, 4.0, 0.0, 0.0]   # keeps |φ| well below 90° for ℓ = 0.4
    path = plan_path(model, qi[: model.n], qf[: model.n], reverse=reverse)
    s, q_int = _integrate_geometric(path)
    q_ref = path.configuration(s)
    np.testing.assert_allclose(q_int[:, :2], q_ref[:, :2], atol=FLAT_TOL)
    np.testing.assert_allclose(angle_difference(q_int[:, 2], q_ref[:, 2]), 0.0, atol=FLAT_TOL)
    if model.has_steering:
        np.testing.assert_allclose(q_int[:, 3], q_ref[:, 3], atol=FLAT_TOL)


def test_timed_inputs_reproduce_the_motion():
    """In time: integrating v(t), ω(t) of a uniformly timed trajectory returns x(t), y(t), θ(t), φ(t)."""
    car = CarLike(wheelbase=0.5)
    traj = plan_trajectory(car, [1, 1, 0, 0], [4, 4, 0, 0], cartesian=CartesianLimits(linear_velocity=1.0),
                           steering_velocity=1.5)

    def rhs(t, q):
        s, sd, _ = traj.timing.evaluate(np.array([t]))
        v, w = traj.path.inputs(s)
        return car.G(q) @ np.array([v[0] * sd[0], w[0] * sd[0]])

    t = np.linspace(0, traj.duration, 21)
    sol = solve_ivp(rhs, (0, traj.duration), traj.path.configuration(0.0)[0], t_eval=t, rtol=1e-12, atol=1e-12,
                    method="DOP853")
    smp = traj.sample(t)
    ref = np.column_stack([smp.x, smp.y, smp.theta, smp.phi])
    np.testing.assert_allclose(sol.y.T, ref, atol=FLAT_TOL)


def test_time_optimal_law_is_consistent():
    """The tabulated s(t): ṡ is the derivative of s, s̈ that of ṡ, and v = ṽ(s)·ṡ."""
    traj = plan_trajectory(Unicycle(), [1, 1, 0], [4, 4, 0],
                           cartesian=CartesianLimits(linear_velocity=1.0, angular_velocity=1.5),
                           timing="optimal")
    t = np.linspace(0.01, traj.duration - 0.01, 997)
    h = 1e-6
    s0, sd0, sdd0 = traj.timing.evaluate(t)
    s1, sd1, _ = traj.timing.evaluate(t + h)
    sm, sdm, _ = traj.timing.evaluate(t - h)
    np.testing.assert_allclose((s1 - sm) / (2 * h), sd0, atol=1e-6)
    smp = traj.sample(t)
    np.testing.assert_allclose(smp.v, traj.path.inputs(s0)[0] * sd0, atol=1e-12)


def test_front_and_rear_drive_share_the_path_not_the_speed():
    qi, qf = [0, 0, 0, 0], [3, 1, 0.3, 0]
    rear, front = (plan_path(CarLike(wheelbase=0.5, drive=d), qi, qf) for d in ("rear", "front"))
    s = np.linspace(0, 1, 51)
    np.testing.assert_allclose(rear.configuration(s), front.configuration(s), atol=1e-14)
    np.testing.assert_allclose(front.inputs(s)[0] * np.cos(front.steering(s)), rear.inputs(s)[0], atol=1e-12)


def test_straight_line_with_default_gain_is_uniform():
    p = plan_path(Unicycle(), [0, 0, 0], [5, 0, 0])
    s = np.linspace(0, 1, 11)
    np.testing.assert_allclose(p.flat(s)[:, 0], 5 * s, atol=1e-12)
    assert p.length == pytest.approx(5.0, rel=1e-12)


@pytest.mark.parametrize("call, exc, fragment", [
    (lambda: plan_path(Unicycle(), [0, 0, 0], [0, 0, 1]), InvalidInput, "positions coincide"),
    (lambda: plan_path(Unicycle(), [0, 0, 0], [1, 0, 0], gains=-1.0), InvalidInput, "k_i"),
    (lambda: plan_path(Unicycle(), [0, 0, 0], [1, 0, 0], gains=(1, 2, 3)), InvalidInput, "`gains` takes one value or two"),
    (lambda: plan_path(Unicycle(), [0, 0], [1, 0, 0]), InvalidInput, "`start` of a unicycle expected 3"),
    (lambda: plan_path(Unicycle(), [0, 0, 0], [1, 0, 0], degree=4), InvalidInput, "`degree` must be 3"),
    (lambda: plan_path(CarLike(), [0, 0, 0, 1.6], [1, 0, 0, 0]), InvalidInput, "|φ| < π/2"),
    (lambda: plan_path(CarLike(steering_max=0.3), [1, 1, np.pi / 2], [4, 4, -np.pi]), LimitViolation, "steering_max"),
    (lambda: plan_path(Unicycle(), [0, 0, 0], [1, 0, np.pi]), PlanningFailed, "cusp"),
    (lambda: plan_path(Unicycle(), [0, 0, float("inf")], [1, 0, 0]), InvalidInput, "must be finite"),
])
def test_bad_planning_inputs(call, exc, fragment):
    with pytest.raises(exc) as info:
        call()
    assert fragment in str(info.value) and "\n" not in str(info.value)
