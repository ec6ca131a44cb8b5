"""Timing under bounds: the shortest uniform duration and the time-optimal s(t)."""

import numpy as np
import pytest

from motionstack import InvalidInput
from motionstack.limits import CartesianLimits
from motionstack.mobile import (
    CarLike,
    Unicycle,
    plan_path,
    plan_trajectory,
    time_optimal_timing,
    uniform_timing,
)

REL = 1e-9


def test_straight_line_duration_is_length_over_vmax():
    path = plan_path(Unicycle(), [0, 0, np.arctan2(4, 3)], [3, 4, np.arctan2(4, 3)])
    base = CartesianLimits(linear_velocity=2.0, angular_velocity=1.0)
    law = uniform_timing(path, base)
    assert law.duration == pytest.approx(5.0 / 2.0, rel=REL)
    opt = time_optimal_timing(path, base)
    assert opt.duration == pytest.approx(2.5, rel=1e-9)


@pytest.mark.parametrize("model", [Unicycle(), CarLike(wheelbase=0.5), CarLike(wheelbase=0.5, drive="front")])
@pytest.mark.parametrize("goal", [[4, 4, -np.pi, 0], [4, 4, 0, 0]])
def test_uniform_duration_is_the_shortest(model, goal):
    """REFERENCE §9: v(t) = ṽ(s)/T, ω(t) = ω̃(s)/T — the binding input reaches its bound exactly.

    ω is the second input: the unicycle's yaw rate (the base's ``angular_velocity``), a car's
    steering rate (its ``steering_velocity``).
    """
    if model.has_steering:
        limits = {"cartesian": CartesianLimits(linear_velocity=1.0), "steering_velocity": 1.2}
    else:
        limits = {"cartesian": CartesianLimits(linear_velocity=1.0, angular_velocity=1.2)}
    traj = plan_trajectory(model, [1, 1, np.pi / 2, 0][: model.n], goal[: model.n], **limits)
    pk = traj.peaks(n=20001)
    ratio = max(pk["v"] / 1.0, pk["omega"] / 1.2)
    assert ratio == pytest.approx(1.0, abs=1e-6)
    assert ratio <= 1.0 + 1e-12


@pytest.mark.parametrize("goal", [[4, 4, -np.pi], [4, 4, 0], [0, 5, np.pi]])
def test_time_optimal_beats_uniform_and_respects_bounds(goal):
    b = CartesianLimits(linear_velocity=1.0, angular_velocity=1.0)
    uni = plan_trajectory(Unicycle(), [1, 1, np.pi / 2], goal, cartesian=b)
    opt = plan_trajectory(Unicycle(), [1, 1, np.pi / 2], goal, cartesian=b, timing="optimal")
    assert opt.duration < uni.duration
    smp = opt.sample(opt.timing.t[1:-1])          # exact at the grid points
    assert np.max(np.abs(smp.v)) <= 1.0 + 1e-9 and np.max(np.abs(smp.omega)) <= 1.0 + 1e-9
    # at every grid point one bound is active (velocity-only bounds: closed form), up to the
    # tightening that keeps the instants between grid points within the bounds
    act = np.maximum(np.abs(smp.v), np.abs(smp.omega))
    np.testing.assert_allclose(act, 1.0, atol=1e-3)
    dense = opt.peaks(n=40001)
    assert dense["v"] <= 1.0 + 1e-9 and dense["omega"] <= 1.0 + 1e-9


def test_acceleration_bounds_rest_to_rest():
    b = CartesianLimits(linear_velocity=1.0, angular_velocity=1.0, linear_acceleration=0.5, angular_acceleration=2.0)
    opt = plan_trajectory(Unicycle(), [1, 1, 0], [4, 4, 0], cartesian=b, timing="optimal")
    fast = plan_trajectory(Unicycle(), [1, 1, 0], [4, 4, 0],
                           cartesian=CartesianLimits(linear_velocity=1.0, angular_velocity=1.0), timing="optimal")
    assert opt.duration > fast.duration
    t = np.linspace(0, opt.duration, 40001)
    smp = opt.sample(t)
    assert abs(smp.v[0]) < 1e-12 and abs(smp.v[-1]) < 1e-12
    dt = t[1] - t[0]
    assert np.max(np.abs(np.diff(smp.v) / dt)) <= 0.5 * (1 + 1e-6)
    assert np.max(np.abs(np.diff(smp.omega) / dt)) <= 2.0 * (1 + 1e-6)
    assert np.max(np.abs(smp.v)) <= 1.0 + 1e-9


def test_uniform_with_acceleration_bound():
    path = plan_path(Unicycle(), [0, 0, 0], [2, 1, 0])
    law = uniform_timing(path, CartesianLimits(linear_velocity=100.0, angular_velocity=100.0, linear_acceleration=0.1))
    from motionstack.mobile import path_peaks

    assert law.duration == pytest.approx(np.sqrt(path_peaks(path)["dv"] / 0.1), rel=1e-9)


def test_car_yaw_rate_bound():
    car = CarLike(wheelbase=0.5)
    traj = plan_trajectory(car, [0, 0, 0, 0], [4, 2, 0, 0],
                           cartesian=CartesianLimits(linear_velocity=1.0, angular_velocity=0.3), steering_velocity=10.0)
    smp = traj.sample(np.linspace(0, traj.duration, 20001))
    yaw = smp.v * np.tan(smp.phi) / car.wheelbase
    assert np.max(np.abs(yaw)) == pytest.approx(0.3, rel=1e-5)


def test_car_yaw_acceleration_bound():
    """A car's yaw acceleration is the base's ``angular_acceleration``: |θ̈| = |θ″ṡ²| ≤ bound under s = t/T."""
    from motionstack.mobile import path_peaks

    car = CarLike(wheelbase=0.5)
    path = plan_path(car, [0, 0, 0, 0], [4, 2, 0, 0])
    law = uniform_timing(path, CartesianLimits(linear_velocity=100.0, angular_acceleration=0.05))
    assert law.duration == pytest.approx(np.sqrt(path_peaks(path)["dyaw_rate"] / 0.05), rel=1e-9)
    t = np.linspace(0, law.duration, 20001)
    s, sd, _ = law.evaluate(t)
    yaw = path.yaw_rate(s) * sd
    assert np.max(np.abs(np.diff(yaw) / np.diff(t))) == pytest.approx(0.05, rel=1e-3)


def test_car_without_a_steering_bound_is_timed_by_its_speed():
    car = CarLike(wheelbase=0.5)
    path = plan_path(car, [0, 0, 0, 0], [4, 2, 0, 0])
    from motionstack.mobile import path_peaks

    assert uniform_timing(path, CartesianLimits(linear_velocity=2.0)).duration == pytest.approx(
        path_peaks(path)["v"] / 2.0, rel=1e-12)


@pytest.mark.parametrize("kw, fragment", [
    ({"cartesian": CartesianLimits(linear_velocity=1.0), "steering_velocity": 0.0},
     "`steering_velocity` must be finite and > 0"),
    ({"cartesian": CartesianLimits(linear_velocity=1.0), "steering_velocity": float("nan")}, "must be finite"),
    ({"cartesian": {"linear_velocity": 1.0}}, "`cartesian` must be a CartesianLimits"),
])
def test_bad_limits(kw, fragment):
    with pytest.raises(InvalidInput) as exc:
        plan_trajectory(CarLike(), [0, 0, 0, 0], [2, 1, 0, 0], **kw)
    assert fragment in str(exc.value)


def test_steering_velocity_is_for_cars():
    with pytest.raises(InvalidInput, match="bounds a car's steering; a 'unicycle' has none"):
        plan_trajectory(Unicycle(), [0, 0, 0], [1, 0, 0], cartesian=CartesianLimits(linear_velocity=1.0),
                        steering_velocity=1.0)


def test_bad_timing_arguments():
    path = plan_path(Unicycle(), [0, 0, 0], [1, 0, 0])
    base = CartesianLimits(linear_velocity=1, angular_velocity=1)
    with pytest.raises(InvalidInput, match="`cartesian` must be a CartesianLimits"):
        uniform_timing(path, {"v_max": 1})
    with pytest.raises(InvalidInput, match="`samples` must be an integer"):
        time_optimal_timing(path, base, samples=3)
    with pytest.raises(InvalidInput, match="unknown `timing`"):
        plan_trajectory(Unicycle(), [0, 0, 0], [1, 0, 0], cartesian=base, timing="fast")
