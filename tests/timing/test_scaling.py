"""Kinematic scaling: REFERENCE §2 worked examples (000 pp. 60–62)."""

import math
import warnings

import numpy as np
import pytest

from motionstack import InvalidInput, JointLimits, LimitWarning
from motionstack.joint import point_to_point
from motionstack.limits import Binding
from motionstack.timing.scaling import minimum_duration

DEG = math.pi / 180
T_ATOL = 5e-4  # s: the table is printed to three decimals

# law: (T from velocity, T from acceleration, result) — REFERENCE §2 table
TABLE = {
    "cubic": (2.000, 1.732, 2.000),
    "quintic": (2.500, 1.699, 2.500),
    "harmonic": (2.094, 1.571, 2.094),
    "cycloidal": (2.667, 1.772, 2.667),
}


@pytest.mark.parametrize("law", list(TABLE))
def test_kinematic_scaling_table(law):
    """qi = 10°, qf = 50°, q̇max = 30°/s, q̈max = 80°/s² (REFERENCE §2)."""
    t_v, t_a, t = TABLE[law]
    r = minimum_duration(law, 40.0, velocity=30.0, acceleration=80.0)
    assert r.by_limit["velocity"][0] == pytest.approx(t_v, abs=T_ATOL)
    assert r.by_limit["acceleration"][0] == pytest.approx(t_a, abs=T_ATOL)
    assert r.duration == pytest.approx(t, abs=T_ATOL)
    assert r.binding == Binding("velocity", 1, 1.0)
    # the same through point_to_point in radians: the binding limit is touched exactly
    lim = JointLimits(velocity=[30 * DEG], acceleration=[80 * DEG])
    traj = point_to_point([10 * DEG], [50 * DEG], limits=lim, law=law)
    assert traj.duration == pytest.approx(t, abs=T_ATOL)
    assert traj.peak["velocity"][0] == pytest.approx(30 * DEG, rel=1e-6)
    assert traj.peak["acceleration"][0] <= 80 * DEG * (1 + 1e-9)


def test_acceleration_binds_for_short_moves():
    r = minimum_duration("cubic", 0.1, velocity=10.0, acceleration=1.0)
    assert r.binding == Binding("acceleration", 1, 1.0)
    assert r.duration == pytest.approx(math.sqrt(6 * 0.1 / 1.0), rel=1e-12)


def test_jerk_binds_and_law_with_steps_warns():
    r = minimum_duration("quintic", 1.0, velocity=100.0, acceleration=100.0, jerk=1.0)
    assert r.binding == Binding("jerk", 1, 1.0)
    assert r.duration == pytest.approx(60.0 ** (1 / 3), rel=1e-12)
    with pytest.warns(LimitWarning, match="steps the acceleration"):
        minimum_duration("cubic", 1.0, velocity=1.0, acceleration=1.0, jerk=1.0)


def test_multi_joint_picks_slowest_joint():
    r = minimum_duration("quintic", [1.0, -3.0], velocity=[1.0, 2.0], acceleration=[10.0, 10.0])
    assert r.binding == Binding("velocity", 2, 1.0)  # joints numbered from 1
    assert r.duration == pytest.approx(3.0 * 15 / 8 / 2.0, rel=1e-12)


def test_zero_motion_has_zero_duration():
    r = minimum_duration("cubic", [0.0, 0.0], velocity=1.0, acceleration=1.0)
    assert r.duration == 0.0 and r.binding is None
    with pytest.raises(TypeError):
        r.by_limit["velocity"] = r.by_limit["velocity"]  # a frozen result holds a read-only mapping
    with pytest.raises(ValueError):
        r.by_limit["velocity"][0] = 1.0


def test_bad_limit_named():
    with pytest.raises(InvalidInput, match=r"`acceleration\[0\]` must be finite and > 0, got -1.0"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            minimum_duration("cubic", [1.0], velocity=[1.0], acceleration=[-1.0])
    with pytest.raises(InvalidInput, match="`h\\[1\\]` must be finite"):
        minimum_duration("cubic", [1.0, np.nan], velocity=1.0, acceleration=1.0)
