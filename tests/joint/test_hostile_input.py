"""Hostile and extreme input (issue 11 §3, §6): refused when invalid, never refused when feasible."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import ruckig

from motionstack import JointLimits
from motionstack.errors import InvalidInput, LimitViolation
from motionstack.joint import interpolate, point_to_point, point_to_point_durations


# -- §6: feasible problems must not be refused ----------------------------------------
def test_huge_jerk_to_acceleration_ratio_is_timed():
    """A 1e-7 s jerk phase ending near t = 9.3 s: its length must not round up (acceleration overshoot)."""
    lim = JointLimits(velocity=[0.2672854231184717], acceleration=[1.140738915043065], jerk=[3117146.408818466])
    m = point_to_point([-1.9911869414920202], [-4.4880661282922265], limits=lim)
    inp = ruckig.InputParameter(1)
    inp.current_position, inp.target_position = [-1.9911869414920202], [-4.4880661282922265]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = lim.velocity.tolist(), lim.acceleration.tolist(), lim.jerk.tolist()
    traj = ruckig.Trajectory(1)
    ruckig.Ruckig(1).calculate(inp, traj)
    assert m.duration == pytest.approx(traj.duration, rel=1e-9)
    assert m.peak["acceleration"][0] <= lim.acceleration[0] * (1 + 1e-12)
    assert m.peak["velocity"][0] == pytest.approx(lim.velocity[0], rel=1e-12)
    t = np.linspace(0.0, m.duration, 100_001)
    assert np.max(np.abs(m.sample(t).qdd)) <= lim.acceleration[0] * (1 + 1e-12)


def test_tvp_without_times_reproducer():
    lim = JointLimits(velocity=[0.990902], acceleration=[17.541142])
    traj = interpolate([-0.62184, 0.201333, 0.192752, -0.121527], method="tvp", limits=lim)
    assert traj.peak["acceleration"][0] <= lim.acceleration[0] * (1 + 1e-9)
    assert traj.peak["velocity"][0] <= lim.velocity[0] * (1 + 1e-9)
    assert traj.duration == pytest.approx(1.3173660477443423, rel=1e-12)


def test_tvp_without_times_random_knot_sets():
    """400 seeded knot sets (1–3 joints, 3–6 knots): tvp from limits always succeeds, within limits."""
    rng = np.random.default_rng(11)
    for _ in range(400):
        n, dof = int(rng.integers(3, 7)), int(rng.integers(1, 4))
        q = rng.uniform(-1.0, 1.0, (n, dof))
        lim = JointLimits(velocity=rng.uniform(0.2, 3.0, dof), acceleration=rng.uniform(0.5, 30.0, dof))
        traj = interpolate(q, method="tvp", limits=lim)
        assert np.all(traj.peak["acceleration"] <= lim.acceleration * (1 + 1e-9))
        t = np.linspace(0.0, traj.duration, 4001)
        assert np.all(np.max(np.abs(traj.sample(t).qdd), axis=0) <= lim.acceleration * (1 + 1e-9))


def test_zero_length_pieces_are_not_part_of_the_trajectory():
    from motionstack.timing import PiecewisePolynomial

    # piece 1 lasts 0 s and is never sampled: its huge value is not an extremum
    pp = PiecewisePolynomial([0.0, 1.0, 1.0, 2.0], [[[0.0, 1.0], [99.0, 0.0], [1.0, 1.0]]])
    e = pp.extrema(0)
    assert e.high[0] == pytest.approx(2.0) and e.low[0] == 0.0
    assert pp.sample(1.0).q[0, 0] == pytest.approx(1.0)
    point = PiecewisePolynomial([0.0, 0.0], [[[3.0]]])  # a whole trajectory of one instant
    assert point.extrema(0).high[0] == 3.0


def test_limit_violation_hint_without_times_does_not_say_omit_times():
    from motionstack.timing.piecewise_extrema import verify_limits

    traj = interpolate([0.0, 1.0], method="spline", times=[0.0, 1.0])
    with pytest.raises(LimitViolation, match="omit `times`"):
        verify_limits(traj.piecewise, JointLimits(velocity=[0.1]), what="spline")


# -- §3: reject what is not a valid input ---------------------------------------------
@pytest.mark.parametrize(
    ("call", "fragment"),
    [
        (lambda: JointLimits(velocity=[]), "`velocity` is empty — give one value per joint"),
        (lambda: point_to_point([], [], duration=1.0), "`q0` must give at least one joint"),
        (lambda: point_to_point_durations(np.zeros((3, 0)), np.zeros((3, 0)), limits=JointLimits(velocity=1.0,
                                                                                            acceleration=1.0)),
         "at least one joint"),
        (lambda: point_to_point([0.0], [1.0], duration=True), "`duration` must be numeric, got a boolean True"),
        (lambda: point_to_point([0.0], [1.0], duration="1"), "`duration` must be numeric, got a string '1'"),
        (lambda: JointLimits(velocity=[True, 2.0]), "`velocity` must be numeric (booleans and strings are not limits)"),
        (lambda: point_to_point([0.0, "1"], [1.0, 1.0], duration=1.0), "`q0` must be numeric, got a string"),
        (lambda: point_to_point(np.array([0.0, 1.0]), np.array([True, False]), duration=1.0), "`q1` must be numeric"),
        (lambda: point_to_point([0.0], [1.0], duration=1.0, sync="PHASE"), "unknown `sync` 'PHASE'"),
        (lambda: point_to_point([0.0], [1.0], duration=1.0, law="double-s"), "unknown `law` 'double-s'"),
    ],
)
def test_invalid_values_are_refused(call, fragment):
    with pytest.raises(InvalidInput) as info:
        call()
    assert fragment in str(info.value)
    assert len(str(info.value)) < 300


@pytest.mark.parametrize(
    ("kwargs", "names"),
    [
        ({"q1": [1e308], "duration": 1.0, "law": "quintic"}, "`q1 − q0` is too large for `duration`"),
        ({"q1": [1.0], "duration": 1e-300, "law": "cubic"}, "`q1 − q0` is too large for `duration`"),
        ({"q1": [1.0], "duration": 1e-300, "law": "trapezoidal"}, "`duration` is too short for `q1 − q0`"),
        ({"q1": [1.0], "duration": 1e-300, "law": "double_s"}, "`duration` is too short for `q1 − q0`"),
        ({"q1": [1.0], "duration": 1e-300, "law": "quintic", "v0": [1.0]}, "too large for `duration`"),
        ({"q0": [-1e308], "q1": [1e308], "duration": 1.0}, "`q0`/`q1` are too far apart"),
    ],
)
def test_overflow_names_the_input(kwargs, names):
    q0 = kwargs.pop("q0", [0.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no RuntimeWarning leaks before the error
        with pytest.raises(InvalidInput) as info:
            point_to_point(q0, **kwargs)
    assert names in str(info.value)


def test_tiny_duration_that_stays_finite_is_accepted():
    m = point_to_point([0.0, 0.0], [1.0, 0.0], duration=1e-100, law="cubic")
    s = m.sample(np.linspace(0.0, 1e-100, 5))
    assert np.all(np.isfinite(s.qddd)) and m.peak["velocity"][0] == pytest.approx(1.5e100)
