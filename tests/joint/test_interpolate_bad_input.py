"""Bad input: the exception type and a fragment of the message, for every raise."""

import numpy as np
import pytest

from motionstack import InvalidInput, JointLimits, LimitViolation
from motionstack.joint import interpolate
from motionstack.joint.travel_time import min_time_spline

T = [0.0, 2.0, 4.0, 8.0, 10.0]
Q = np.radians([10.0, 20.0, 0.0, 30.0, 40.0])
LIM = JointLimits(velocity=1.0, acceleration=2.0)


@pytest.mark.parametrize(
    ("kwargs", "fragment"),
    [
        ({"times": [0, 2, 4, 4, 10]}, r"strictly increasing, but knot 3 has times\[3\] = 4.0 <= times\[2\] = 4.0"),
        ({"times": [0, 2, 1, 8, 10]}, r"knot 2 has times\[2\] = 1.0"),
        ({"times": [0, 2, 4, 8]}, r"wrong argument size: `times` has 4 entries but `points` has 5 rows"),
        ({"times": [0, 2, np.nan, 8, 10]}, r"`times\[2\]` \(knot 2\) must be finite"),
        ({"times": [[0, 2, 4, 8, 10]]}, r"`times` must be 1-D"),
        ({"points": [1.0]}, r"at least 2 knots"),
        ({"points": [[0.0, 1.0]]}, r"at least 2 knots"),
        ({"points": [0.1, 0.2, np.nan, 0.3, 0.4]}, r"`points\[2\]` \(knot 2\) must be finite, got nan"),
        ({"points": np.c_[Q, [0, 0, 0, np.inf, 0]]}, r"`points\[3, 1\]` \(knot 3, joint 2\) must be finite, got inf"),
        ({"points": np.zeros((5, 2, 2))}, r"`points` must have shape \(n, dof\)"),
        ({"points": ["a", "b"]}, r"`points` must be numeric"),
        ({"method": "akima"}, r"unknown `method` 'akima'; choose one of: polynomial, cubic, spline, lspb, tvp, 353, 434"),
        ({"method": "spline", "bc": "not-a-knot"}, r"unknown `bc` 'not-a-knot'; choose one of: clamped, natural, periodic"),
        ({"method": "spline", "velocities": [0] * 5}, r"method 'spline' takes no option `velocities`; its options are: `bc`, `v0`, `v1`"),
        ({"method": "polynomial", "acceleration": 1.0}, r"method 'polynomial' takes no option `acceleration`; its options are: none"),
        ({"method": "spline", "bc": "periodic"}, r"periodic ends need the last point equal to the first, but joint 1 has points\[0, 0\]"),
        ({"method": "spline", "bc": "natural", "v0": 1.0}, r"`v0` only apply to bc='clamped'"),
        ({"method": "spline", "v0": [0.0, 0.0]}, r"`v0` expected a scalar or 1 values"),
        ({"method": "cubic", "velocities": [0.0, 0.0, 0.0]}, r"`velocities` expected shape \(5, 1\)"),
        ({"method": "cubic", "velocities": [0.0, np.inf, 0.0, 0.0, 0.0]}, r"`velocities\[1\]` must be finite"),
        ({"method": "lspb", "acceleration": -1.0}, r"`acceleration\[0\]` must be finite and > 0"),
        ({"method": "lspb", "exact_via": "yes"}, r"`exact_via` must be True or False"),
        ({"method": "tvp", "accel_time": 0.0}, r"`accel_time` must be finite and > 0"),
        ({"method": "tvp", "accel_time": 5.0}, r"`accel_time` = 5.0 s is longer than these knot times allow"),
        ({"method": "tvp", "accel_time": 0.5, "acceleration": 1.0}, r"give `accel_time` or `acceleration`, not both"),
        ({"method": "353"}, r"method '353' needs exactly 4 knots \(start, lift-off, set-down, goal\), got 5"),
        ({"method": "434", "points": Q[:3], "times": T[:3]}, r"method '434' needs exactly 4 knots"),
        ({"times": None}, r"`times` may be omitted only when `limits` give `velocity` and `acceleration`"),
        ({"limits": {"velocity": 1.0}}, r"`limits` must be a motionstack.JointLimits, got dict"),
        ({"limits": JointLimits(velocity=[1.0, 1.0])}, r"limits are for 2 joints, the motion has 1"),
    ],
)
def test_invalid_input(kwargs, fragment):
    args = {"times": T, "points": Q, "method": "spline", **kwargs}
    with pytest.raises(InvalidInput, match=fragment):
        interpolate(args.pop("points"), method=args.pop("method"), times=args.pop("times"), **args)


@pytest.mark.parametrize(
    ("method", "options", "fragment"),
    [
        ("cubic", {"velocities": [0.0, 2.0, 0.0, 0.0, 0.0]}, r"`velocities\[1, 0\]` = 2.0 \(knot 1, joint 1\) exceeds the velocity limit 1.0, so no timing can meet"),
        ("spline", {"v1": -3.0}, r"`v1\[0\]` = -3.0 \(joint 1\) exceeds the velocity limit"),
        ("353", {"a0": 5.0}, r"`a0\[0\]` = 5.0 \(joint 1\) exceeds the acceleration limit 2.0"),
        ("lspb", {"acceleration": 3.0}, r"`acceleration\[0\]` = 3.0 \(joint 1\) exceeds the acceleration limit"),
    ],
)
def test_limits_no_timing_can_meet(method, options, fragment):
    q = Q[[0, 1, 3, 4]] if method == "353" else Q
    for times in (None, [0, 2, 8, 10] if method == "353" else T):
        with pytest.raises(InvalidInput, match=fragment):
            interpolate(q, method=method, limits=LIM, times=times, **options)


def test_point_outside_the_joint_range():
    lim = JointLimits(velocity=1.0, acceleration=2.0, position_min=-1.0, position_max=0.6)
    with pytest.raises(InvalidInput, match=r"`points\[4, 0\]` = 0.698.* \(knot 4, joint 1\) is above `limits.position_max\[0\]` = 0.6"):
        interpolate(Q, method="spline", limits=lim)


def test_repeated_point_without_times():
    with pytest.raises(InvalidInput, match=r"`points` rows 1 and 2 are equal, so segment 1 has no motion"):
        interpolate([0.0, 1.0, 1.0, 2.0], method="spline", limits=LIM)
    with pytest.raises(InvalidInput, match=r"rows 1 and 2 are equal, so move 1 has no motion"):
        interpolate([0.0, 1.0, 1.0, 2.0], method="tvp", limits=LIM)


def test_tvp_accel_time_needs_times():
    with pytest.raises(InvalidInput, match=r"`accel_time` needs `times`"):
        interpolate(Q, method="tvp", limits=LIM, accel_time=0.5)


def test_lspb_blends_that_do_not_fit():
    with pytest.raises(LimitViolation, match=r"blends of joint 1 do not fit in segment \d with acceleration 0.01; these knot times need at least \d+\.\d+ — hint: raise `acceleration\[0\]`"):
        interpolate(Q, method="lspb", acceleration=0.01, times=T)


def test_lspb_exact_via_blends_that_do_not_fit():
    with pytest.raises(LimitViolation, match=r"around a via point|do not fit"):
        interpolate(Q, method="lspb", acceleration=0.06, exact_via=True, times=T)


def test_tvp_acceleration_bound_unreachable():
    with pytest.raises(LimitViolation, match=r"tvp: joint 1 needs acceleration .* even with the longest ramp"):
        interpolate(Q, method="tvp", acceleration=1e-3, times=T)


@pytest.mark.parametrize(
    ("kwargs", "fragment"),
    [
        ({"limits": JointLimits(velocity=1.0)}, r"JointLimits must give `acceleration`"),
        ({"limits": "fast"}, r"`limits` must be a motionstack.JointLimits, got str"),
        ({"bc": "free"}, r"unknown `bc` 'free'"),
        ({"bc": "natural", "v1": 0.0}, r"only apply to bc='clamped'"),
        ({"v0": 2.0}, r"`v0\[0\]` = 2.0 exceeds the velocity limit 1.0"),
        ({"times": [0, 1, 1, 2, 3]}, r"knot 2 has times\[2\] = 1.0 <= times\[1\] = 1.0"),
        ({"points": [[0.0]]}, r"at least 2 knots"),
        ({"bc": "periodic"}, r"periodic ends need the last point equal to the first"),
        ({"max_iterations": -1}, r"`max_iterations` must be >= 0"),
    ],
)
def test_min_time_spline_invalid_input(kwargs, fragment):
    args = {"points": Q, "limits": LIM, **kwargs}
    with pytest.raises(InvalidInput, match=fragment):
        min_time_spline(args.pop("points"), args.pop("limits"), **args)
