"""JointLimits validation and the sample checker."""

import numpy as np
import pytest

from motionstack import InvalidInput, JointLimits, JointSamples, LimitViolation, MotionError
from motionstack.limits import check_samples, find_violations


def test_fields_become_read_only_arrays():
    lim = JointLimits(velocity=[1.0, 2.0], acceleration=3.0, position_min=[-1, -2], position_max=[1, 2])
    assert lim.dof == 2
    np.testing.assert_array_equal(lim.acceleration, [3.0, 3.0])
    with pytest.raises(ValueError):
        lim.velocity[0] = 5.0
    assert lim.jerk is None and lim.torque is None


@pytest.mark.parametrize(
    ("kwargs", "fragment"),
    [
        ({"velocity": [1.0, 0.0]}, "`velocity[1]` must be finite and > 0, got 0.0"),
        ({"acceleration": [-1.0]}, "`acceleration[0]` must be finite and > 0"),
        ({"jerk": [np.nan]}, "`jerk[0]` must be finite"),
        ({"torque": [np.inf, 1.0]}, "`torque[0]` must be finite"),
        ({"velocity": [1.0, 1.0], "acceleration": [1.0, 1.0, 1.0]}, "one value per joint"),
        ({"position_min": [0.0, 1.0], "position_max": [1.0, 1.0]}, "`position_min[1]` must be < `position_max[1]`"),
        ({"velocity": [[1.0]]}, "scalar or 1-D"),
        ({"velocity": ["a"]}, "must be numeric"),
    ],
)
def test_bad_limits_raise_invalid_input(kwargs, fragment):
    with pytest.raises(InvalidInput, match=None) as info:
        JointLimits(**kwargs)
    assert fragment in str(info.value)
    assert isinstance(info.value, MotionError) and isinstance(info.value, ValueError)


def test_broadcast_and_scaled():
    lim = JointLimits(velocity=2.0, acceleration=5.0)
    wide = lim.broadcast(3)
    assert wide.dof == 3
    np.testing.assert_array_equal(wide.scaled(velocity=0.5).velocity, [1.0, 1.0, 1.0])
    with pytest.raises(InvalidInput, match="limits are for 3 joints"):
        wide.broadcast(2)
    with pytest.raises(InvalidInput, match="scale must be finite and > 0"):
        wide.scaled(acceleration=0.0)
    with pytest.raises(InvalidInput, match="must give `jerk`"):
        wide.require("jerk")


def _samples(qd):
    qd = np.asarray(qd, dtype=float)
    z = np.zeros_like(qd)
    return JointSamples(np.arange(qd.shape[0]) * 0.1, z, qd, z, z)


def test_check_samples_names_joint_time_and_value():
    lim = JointLimits(velocity=[1.0, 1.0], acceleration=[1.0, 1.0])
    ok = _samples([[0.5, -1.0], [1.0, 0.2]])
    check_samples(ok, lim)
    bad = _samples([[0.5, -1.0], [0.2, -1.5]])
    with pytest.raises(LimitViolation, match=r"joint 2 velocity 1.5 exceeds its limit 1 at t = 0.1 s"):
        check_samples(bad, lim)
    assert find_violations(bad, lim)[0].joint == 2  # joints are numbered from 1


def test_position_limits_checked():
    lim = JointLimits(position_min=[-1.0], position_max=[1.0])
    z = np.zeros((2, 1))
    s = JointSamples(np.array([0.0, 1.0]), np.array([[0.0], [1.2]]), z, z, z)
    (v,) = find_violations(s, lim)
    assert v.quantity == "position" and v.value == pytest.approx(1.2)
