"""Asymmetric velocity/acceleration limits (issue 16): JointLimits' signed bounds and the
constraint checks against them (the planner side: tests/joint/test_asymmetric_state_to_state.py)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from motionstack import InvalidInput, JointLimits, JointSamples, LimitViolation
from motionstack.limits import (
    JointDerivativeConstraint,
    check_samples,
    find_violations,
    joint_constraints,
)


def _samples(qd, qdd=None):
    qd = np.atleast_2d(np.asarray(qd, dtype=float))
    z = np.zeros_like(qd)
    return JointSamples(np.arange(qd.shape[0]) * 0.1, z, qd, z if qdd is None else np.atleast_2d(qdd), z)


# --- validation ---------------------------------------------------------------------------

@pytest.mark.parametrize("kwargs, message", [
    (dict(velocity_min=[-1.0, 0.5]), r"`velocity_min` of joint 2 must be < 0 .*got 0.5"),
    (dict(velocity_min=[0.0]), r"`velocity_min` of joint 1 must be < 0"),
    (dict(velocity_max=[1.0, -1.0]), r"`velocity_max` of joint 2 must be > 0 .*got -1.0"),
    (dict(acceleration_max=[0.0]), r"`acceleration_max` of joint 1 must be > 0 .*rad/s²"),
    (dict(acceleration_min=[2.0]), r"`acceleration_min` of joint 1 must be < 0"),
    (dict(velocity_max=[np.nan]), r"`velocity_max.*finite"),
    (dict(acceleration_min=[-np.inf]), r"`acceleration_min.*finite"),
    (dict(velocity_max=[1.0, 1e-13]), r"`velocity_max` of joint 2 = 1e-13 is below 1e-12"),
    (dict(velocity_min=[-1e-13]), r"`velocity_min` of joint 1 = 1e-13 is below 1e-12"),
    (dict(velocity_min=[-1.0, -1.0], velocity_max=[1.0, 1.0, 1.0]), r"`velocity_min` has 2, `velocity_max` has 3"),
    (dict(velocity=[1.0, 1.0], acceleration_max=[1.0, 1.0, 1.0]), r"one value per joint"),
    (dict(velocity_max=[True]), r"booleans and strings are not limits"),
    (dict(acceleration_min="-1"), r"booleans and strings are not limits"),
    (dict(velocity_max=[[1.0]]), r"scalar or 1-D"),
    (dict(velocity_min=[]), r"empty"),
    # both forms and they disagree: ambiguous
    (dict(velocity=[1.0], velocity_max=[2.0]), r"`velocity` and `velocity_min`/`velocity_max` disagree for joint 1: "
                                                r"1.0 vs \[-2.0, 2.0\] \(ambiguous\) — hint: give one form, not both"),
    (dict(acceleration=[1.0, 3.0], acceleration_min=[-1.0, -2.0], acceleration_max=[1.0, 5.0]),
     r"disagree for joint 2: 3.0 vs \[-2.0, 5.0\]"),
])
def test_invalid_signed_bounds_are_refused(kwargs, message):
    with pytest.raises(InvalidInput, match=message):
        JointLimits(**kwargs)


def test_symmetric_and_signed_forms_that_agree_are_accepted():
    lim = JointLimits(velocity=[1.0, 2.0], velocity_min=[-1.0, -2.0], velocity_max=[3.0, 2.0])
    np.testing.assert_array_equal(lim.velocity, [1.0, 2.0])
    np.testing.assert_array_equal(lim.velocity_max, [3.0, 2.0])
    assert repr(lim) == ("JointLimits(velocity=[1., 2.], velocity_min=[-1., -2.], velocity_max=[3., 2.])")
    lim = JointLimits(acceleration=[4.0], acceleration_max=[4.0])  # the missing side mirrors: [-4, 4]
    assert not lim.is_asymmetric


# --- derived fields -----------------------------------------------------------------------

def test_symmetric_limits_give_signed_bounds():
    lim = JointLimits(velocity=[2.0, 3.0], acceleration=[5.0, 6.0], jerk=[50.0, 60.0])
    np.testing.assert_array_equal(lim.velocity_max, [2.0, 3.0])
    np.testing.assert_array_equal(lim.velocity_min, [-2.0, -3.0])
    np.testing.assert_array_equal(lim.acceleration_max, [5.0, 6.0])
    np.testing.assert_array_equal(lim.acceleration_min, [-5.0, -6.0])
    assert not lim.is_asymmetric and not lim.asymmetric("velocity")
    assert repr(lim) == "JointLimits(velocity=[2., 3.], acceleration=[5., 6.], jerk=[50., 60.])"
    assert lim.given_fields().keys() == {"velocity", "acceleration", "jerk"}
    for name in ("velocity_min", "velocity_max", "acceleration_min", "acceleration_max"):
        assert not getattr(lim, name).flags.writeable


def test_signed_bounds_give_the_conservative_symmetric_bound():
    lim = JointLimits(velocity_min=[-1.0, -4.0], velocity_max=[2.0, 3.0], acceleration_max=[5.0, 7.0])
    np.testing.assert_array_equal(lim.velocity, [1.0, 3.0])  # min(max, −min)
    np.testing.assert_array_equal(lim.acceleration, [5.0, 7.0])
    np.testing.assert_array_equal(lim.acceleration_min, [-5.0, -7.0])  # mirrors the given side
    assert lim.asymmetric("velocity") and not lim.asymmetric("acceleration") and lim.is_asymmetric
    assert lim.dof == 2 and lim.jerk is None
    assert repr(lim) == "JointLimits(velocity_min=[-1., -4.], velocity_max=[2., 3.], acceleration_max=[5., 7.])"
    only_min = JointLimits(velocity_min=-1.5)
    assert only_min.velocity_max.tolist() == [1.5] and only_min.velocity.tolist() == [1.5]
    with pytest.raises(InvalidInput, match="`quantity` must be one of 'velocity', 'acceleration'"):
        lim.asymmetric("jerk")


def test_broadcast_scaled_replace_and_updated_keep_the_signed_bounds():
    one = JointLimits(velocity_min=-1.0, velocity_max=2.0, acceleration=4.0, jerk=40.0)
    three = one.broadcast(3)
    assert three.dof == 3 and three.velocity_min.tolist() == [-1.0] * 3 and three.velocity.tolist() == [1.0] * 3
    assert repr(three) == ("JointLimits(acceleration=[4., 4., 4.], jerk=[40., 40., 40.], velocity_min=[-1., -1., -1.], "
                           "velocity_max=[2., 2., 2.])")
    half = one.scaled(velocity=0.5, acceleration=0.25, jerk=0.5)
    assert half.velocity_min.tolist() == [-0.5] and half.velocity_max.tolist() == [1.0]
    assert half.acceleration_min.tolist() == [-1.0] and half.jerk.tolist() == [20.0]
    # dataclasses.replace passes every field back in: derived ones are re-derived, not kept
    sym = JointLimits(velocity=[1.0, 2.0])
    r = dataclasses.replace(sym, velocity=[3.0, 4.0])
    assert r.velocity_min.tolist() == [-3.0, -4.0] and repr(r) == "JointLimits(velocity=[3., 4.])"
    assert dataclasses.replace(sym, velocity=None).velocity_max is None
    r = dataclasses.replace(one, velocity_max=5.0)
    assert r.velocity.tolist() == [1.0] and r.velocity_max.tolist() == [5.0]
    assert dataclasses.replace(one, jerk=10.0).velocity.tolist() == [1.0]
    with pytest.raises(InvalidInput, match="ambiguous"):
        dataclasses.replace(one, velocity=3.0)  # a new symmetric bound beside the given signed ones
    # updated: one form of a quantity replaces all its forms
    u = one.updated(velocity=3.0)
    assert not u.is_asymmetric and u.velocity_min.tolist() == [-3.0] and u.jerk.tolist() == [40.0]
    u = sym.updated(acceleration_min=[-1.0, -2.0], velocity=None)
    assert u.velocity is None and u.acceleration.tolist() == [1.0, 2.0] and u.acceleration_max.tolist() == [1.0, 2.0]
    with pytest.raises(InvalidInput, match="unknown JointLimits field 'speed'"):
        sym.updated(speed=1.0)
    rebuilt = JointLimits(**one.given_fields())
    assert repr(rebuilt) == repr(one)


def test_within_position_is_unchanged_by_signed_bounds():
    lim = JointLimits(position_min=[-1.0], position_max=[1.0], velocity_min=[-1.0], velocity_max=[2.0])
    assert lim.within_position([0.5]).tolist() == [True] and lim.within_position([1.5]).tolist() == [False]


# --- constraint checks --------------------------------------------------------------------

def test_checks_use_the_bound_of_each_side_and_name_it():
    lim = JointLimits(velocity_min=[-3.0, -1.0], velocity_max=[3.0, 2.0], acceleration_min=[-4.0, -4.0],
                      acceleration_max=[1.0, 4.0])
    check_samples(_samples([[2.9, 1.9], [-2.9, -0.99]]), lim)  # inside each side (|1.9| > symmetric 1.0)
    with pytest.raises(LimitViolation, match=r"joint 2 velocity -1.5 is below its minimum -1 at t = 0.1 s"):
        check_samples(_samples([[0.0, 1.9], [0.0, -1.5]]), lim)
    (v,) = find_violations(_samples([[0.0, 2.5], [0.0, 0.0]]), lim)
    assert (v.joint, v.side, v.value, v.limit) == (2, "max", 2.5, 2.0)
    assert v.describe() == "joint 2 velocity 2.5 exceeds its maximum 2 at t = 0 s"
    (v,) = find_violations(_samples([[0.0, 0.0]], qdd=[[1.5, 0.0]]), lim, quantities=("acceleration",))
    assert (v.joint, v.side, v.describe()) == (1, "max", "joint 1 acceleration 1.5 exceeds its maximum 1 at t = 0 s")
    # symmetric limits keep their message
    (v,) = find_violations(_samples([[0.0, -1.5]]), JointLimits(velocity=[3.0, 1.0]))
    assert v.side is None and v.describe() == "joint 2 velocity 1.5 exceeds its limit 1 at t = 0 s"


def test_derivative_constraint_extrema_and_path_form_per_side():
    c = JointDerivativeConstraint("velocity", [2.0, 1.0], lower=[-1.0, -1.0])
    assert c.signed and "lower=[-1., -1.]" in repr(c)
    np.testing.assert_allclose(c.ratio_of_extrema([-0.5, -1.0], [2.0, 0.5]), [1.0, 1.0])
    np.testing.assert_allclose(c.ratio_of_extrema([0.2, -2.0], [1.0, -0.5]), [0.5, 2.0])  # one-signed ranges
    np.testing.assert_allclose(c.ratio_of_peaks([2.0, 1.0]), [2.0, 1.0])  # sign unknown: the smaller magnitude
    v = c.violation_of_extrema([-1.2, 0.0], [1.0, 0.5], t_low=[0.3, 0.0], t_high=[0.1, 0.0])
    assert (v.joint, v.side, v.value, v.limit, v.time) == (1, "min", -1.2, -1.0, 0.3)
    assert c.violation_of_extrema([-1.0, -1.0], [2.0, 1.0]) is None
    geometry = type("G", (), {"dq": np.array([[1.0, -1.0], [-2.0, 0.5]]), "ddq": np.zeros((2, 2))})()
    form = c.path_form(geometry)  # q'²ṡ² ≤ v², v the bound on the side q' points to (ṡ ≥ 0)
    np.testing.assert_array_equal(form.upper, [[4.0, 1.0], [1.0, 1.0]])
    acc = JointDerivativeConstraint("acceleration", [3.0, 3.0], lower=[-1.0, -2.0]).path_form(geometry)
    np.testing.assert_array_equal(acc.lower, [[-1.0, -2.0], [-1.0, -2.0]])
    np.testing.assert_array_equal(acc.upper, [[3.0, 3.0], [3.0, 3.0]])
    with pytest.raises(InvalidInput, match="must be finite and > 0"):
        JointDerivativeConstraint("velocity", [1.0], lower=[0.5])
    (vc,) = joint_constraints(JointLimits(velocity_min=[-1.0], velocity_max=[2.0]))
    assert vc.limit.tolist() == [2.0] and vc.lower.tolist() == [-1.0]


def test_robot_with_limits_takes_signed_bounds():
    from motionstack import LimitWarning
    from motionstack.robot import load_robot

    with pytest.warns(LimitWarning):
        r = load_robot("arm7")  # acceleration and jerk assumed
    assert set(r.assumed_limits) == {"acceleration", "jerk"}
    asym = r.with_limits(JointLimits(acceleration_min=[-2.0] * 7, acceleration_max=[6.0] * 7))
    assert asym.limits.acceleration_min.tolist() == [-2.0] * 7 and asym.limits.acceleration.tolist() == [2.0] * 7
    assert asym.assumed_limits == ("jerk",) and asym.limits.jerk.tolist() == [20.0] * 7  # follows the symmetric bound
    np.testing.assert_array_equal(asym.limits.velocity, r.limits.velocity)
    sym = asym.with_limits(JointLimits(velocity=[1.0] * 7))
    assert sym.limits.velocity_min.tolist() == [-1.0] * 7 and sym.limits.acceleration_max.tolist() == [6.0] * 7
    back = asym.with_limits(JointLimits(acceleration=[3.0] * 7))  # one form replaces all of them
    assert not back.limits.is_asymmetric and back.limits.acceleration_min.tolist() == [-3.0] * 7
