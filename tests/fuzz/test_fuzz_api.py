"""The Python API under hostile arguments: a finite result or a one-line MotionError.

Entry points: ``JointLimits``, ``point_to_point``, ``interpolate``, ``Line``/``Arc``/
``Polyline``, ``Robot.fk/ik/ik_numeric``, ``load_limits``, the mobile planners and
``time_optimal``. Arguments are drawn from hostile values (NaN, ±inf, 1e308, 5e-324,
bools, strings, empty and ragged lists, 0-d and 3-d arrays).
"""

from __future__ import annotations

import numpy as np
import pytest
from fuzz_harness import HOSTILE_FLOATS, api
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from motionstack.cartesian import Arc, Line, Polyline
from motionstack.dynamics import time_optimal
from motionstack.joint import interpolate, point_to_point
from motionstack.limits import CartesianLimits, JointLimits
from motionstack.mobile import make_model, plan_path, plan_trajectory
from motionstack.robot import load_robot

_SCALARS = st.one_of(st.sampled_from(HOSTILE_FLOATS), st.floats(), st.booleans(),
                     st.sampled_from(["1", "abc", "", None, [], {}, object()]), st.integers(-10**30, 10**30))
_VECTORS = st.one_of(
    st.lists(st.sampled_from(HOSTILE_FLOATS), min_size=0, max_size=4),
    st.lists(st.floats(-10, 10), min_size=1, max_size=4),
    st.lists(_SCALARS, max_size=3),
    st.sampled_from([[[1.0, 2.0], [3.0]], np.zeros((2, 2, 2)), np.float64(1.0), "1,2", b"\x00"]),
)
_ARG = st.one_of(_SCALARS, _VECTORS)
_FEW = settings(database=None, max_examples=40, suppress_health_check=[HealthCheck.too_slow])
_MANY = settings(database=None, max_examples=500, suppress_health_check=[HealthCheck.too_slow])


def _limits(v, a, j):
    return JointLimits(velocity=v, acceleration=a, jerk=j)


CASES = {
    "JointLimits": lambda d: JointLimits(velocity=d.draw(_ARG), acceleration=d.draw(_ARG), jerk=d.draw(_ARG),
                                         position_min=d.draw(_ARG), position_max=d.draw(_ARG)),
    "point_to_point": lambda d: point_to_point(d.draw(_VECTORS), d.draw(_VECTORS), duration=d.draw(_SCALARS),
                                               law=d.draw(st.sampled_from(["quintic", "double_s", "trapezoidal", "x"]))),
    "point_to_point-limits": lambda d: point_to_point([0.0], d.draw(_VECTORS), limits=_limits([1.0], [2.0], [10.0]),
                                                      v0=d.draw(st.one_of(st.none(), _VECTORS))),
    "interpolate": lambda d: interpolate(d.draw(_VECTORS),
                                         method=d.draw(st.sampled_from(["spline", "cubic", "lspb", "tvp", "polynomial"])),
                                         times=d.draw(st.one_of(st.none(), _VECTORS)),
                                         limits=JointLimits(velocity=[1.0], acceleration=[2.0])),
    "Line": lambda d: Line(d.draw(_VECTORS), d.draw(_VECTORS)),
    "Arc": lambda d: Arc(d.draw(_VECTORS), d.draw(_VECTORS), d.draw(_SCALARS), d.draw(_VECTORS), d.draw(_SCALARS)),
    "Polyline": lambda d: Polyline(d.draw(st.one_of(_VECTORS, st.lists(_VECTORS, max_size=4))), blend=d.draw(_SCALARS)),
    "make_model": lambda d: make_model(d.draw(st.sampled_from(["car", "unicycle", "tank", "", "CAR"])),
                                       **({"wheelbase": d.draw(_SCALARS)} if d.draw(st.booleans()) else {})),
    "plan_path": lambda d: plan_path(make_model("car"), d.draw(_VECTORS), d.draw(_VECTORS),
                                     gains=d.draw(st.one_of(st.none(), _SCALARS))),
    "plan_trajectory": lambda d: plan_trajectory(make_model("unicycle"), [0, 0, 0], d.draw(_VECTORS),
                                                 cartesian=CartesianLimits(linear_velocity=1.0, angular_velocity=1.0),
                                                 timing=d.draw(st.sampled_from(["uniform", "optimal"]))),
    "mobile-limits": lambda d: plan_trajectory(make_model("car"), [0, 0, 0, 0], [2, 1, 0, 0],
                                               cartesian=CartesianLimits(linear_velocity=d.draw(_SCALARS),
                                                                         angular_velocity=d.draw(_SCALARS)),
                                               steering_velocity=d.draw(_SCALARS)),
}


_OWNED_ELSEWHERE = {
}
NAMES = [pytest.param(n, marks=_OWNED_ELSEWHERE[n]) if n in _OWNED_ELSEWHERE else n for n in sorted(CASES)]


@pytest.mark.parametrize("name", NAMES)
def test_hostile_arguments(name):
    @_FEW
    @given(data=st.data())
    def run(data):
        api(lambda: CASES[name](data))

    run()


@pytest.mark.slow
@pytest.mark.parametrize("name", NAMES)
def test_hostile_arguments_long(name):
    @_MANY
    @given(data=st.data())
    def run(data):
        api(lambda: CASES[name](data))

    run()


# -- the robot: fk / ik / ik_numeric -------------------------------------------------------

@pytest.fixture(scope="module")
def puma():
    return load_robot("puma560")


_POSES = st.one_of(
    st.sampled_from([np.full((4, 4), np.nan), np.eye(4) * 1e308, np.zeros((4, 4)), np.eye(3), np.eye(5),
                     np.diag([1.0, 1.0, -1.0, 1.0]), "eye", None, np.ones((2, 4, 4)), [[1, 2], [3, 4]]]),
    st.lists(st.sampled_from(HOSTILE_FLOATS), min_size=16, max_size=16).map(lambda v: np.reshape(v, (4, 4))),
)


@_FEW
@given(q=_VECTORS)
def test_fk_hostile_joints(puma, q):
    api(puma.fk, q)


@_FEW
@given(T=_POSES, config=st.sampled_from([None, "S E W", "", "X Y Z", "s e w", 7]))
def test_ik_hostile_poses(puma, T, config):
    api(lambda: puma.ik(T, config=config), check_result=False)


@_FEW
@given(T=_POSES, seed=_VECTORS)
def test_ik_numeric_hostile(puma, T, seed):
    api(lambda: puma.ik_numeric(T, seed), check_result=False)


# -- the named cases of the issue ----------------------------------------------------------

NAMED = [
    pytest.param(lambda: JointLimits(velocity=[]), id="limits-empty"),
    pytest.param(lambda: JointLimits(velocity=[True, 2.0]), id="limits-bool"),
    pytest.param(lambda: JointLimits(velocity=["1", 2.0]), id="limits-str"),
    pytest.param(lambda: point_to_point([], [], duration=1.0), id="ptp-dof-0"),
    pytest.param(lambda: point_to_point([0.0], [1.0], duration=True), id="ptp-duration-bool"),
    pytest.param(lambda: point_to_point([0.0], [1.0], duration="1"), id="ptp-duration-str"),
    pytest.param(lambda: point_to_point([0.0], [1e308], duration=1.0, law="quintic"), id="ptp-overflow"),
    pytest.param(lambda: Line([0, 0, 1e308], [0, 0, -1e308]), id="line-overflow"),
    pytest.param(lambda: Line([0, 0, 0], [0, 0, 0]), id="line-zero-length"),
    pytest.param(lambda: Arc([0, 0, 0], [0, 0, 0], 1.0, [1, 0, 0], 1.0), id="arc-zero-axis"),
    pytest.param(lambda: Arc([0, 0, 0], [0, 0, 1], 1e308, [1, 0, 0], 1e308), id="arc-huge"),
    pytest.param(lambda: Polyline([[0, 0, 0]]), id="polyline-one-point"),
    pytest.param(lambda: Polyline([[0, 0, 0], [0, 0, 0], [1, 0, 0]]), id="polyline-repeated-point"),
    pytest.param(lambda: Polyline([[0, 0, 0], [1e308, 0, 0], [-1e308, 0, 0]]), id="polyline-overflow"),
    pytest.param(lambda: time_optimal(np.array([[0.0, 0.0], [np.nan, 1.0]]), JointLimits(velocity=[1, 1], acceleration=[1, 1])),
                 id="time-optimal-nan-path"),
    pytest.param(lambda: time_optimal(np.array([[0.0], [1.0]]), JointLimits(velocity=[1.0], acceleration=[1.0]), grid=10**9),
                 id="time-optimal-grid-1e9"),
    pytest.param(lambda: time_optimal(np.array([[0.0], [1.0]]), JointLimits(velocity=[1e-12], acceleration=[1e-12])),
                 id="time-optimal-tiny-limits"),
    pytest.param(lambda: plan_trajectory(make_model("car"), [0, 0, 0], [1e308, 0, 0],
                                         cartesian=CartesianLimits(linear_velocity=1.0), steering_velocity=1.0),
                 id="mobile-plan-overflow"),
    pytest.param(lambda: plan_trajectory(make_model("car"), [0, 0, 0], [1, 0, 0],
                                         cartesian=CartesianLimits(linear_velocity=1e-300), steering_velocity=1.0),
                 id="mobile-plan-tiny-speed"),
]


@pytest.mark.parametrize("call", NAMED)
def test_named_hostile_calls(call):
    api(call)


def test_issue_feasible_point_to_point_is_not_refused():
    """Issue 11 §6: a feasible move at a huge jerk/acceleration ratio must be timed."""
    res = point_to_point([-1.9911869414920202], [-4.4880661282922265],
                         limits=JointLimits(velocity=[0.2672854231184717], acceleration=[1.140738915043065],
                                            jerk=[3117146.408818466]))
    assert res.duration > 0
