"""Missing acceleration/jerk limits get documented defaults (issue 10 #4, robot side)."""

from __future__ import annotations

import json
import warnings

import numpy as np
import pytest
from typer.testing import CliRunner

from motionstack import InvalidInput, LimitWarning
from motionstack.cli.app import app
from motionstack.limits import JointLimits
from motionstack.robot import Robot, load_robot
from motionstack.robot.assumed_limits import (
    ACCELERATION_CAP_PER_VELOCITY,
    ACCELERATION_PER_VELOCITY,
    JERK_PER_ACCELERATION,
)


def _worst_inertia_by_brute_force(r: Robot, n: int = 4000) -> np.ndarray:
    box = np.stack([r.limits.position_min, r.limits.position_max])
    Q = np.random.default_rng(123).uniform(box[0], box[1], (n, r.dof))
    return np.max(np.diagonal(r.mass_matrix(Q), axis1=1, axis2=2), axis=0)


def test_arm7_acceleration_is_effort_over_worst_case_inertia():
    with pytest.warns(LimitWarning, match=r"arm7: assumed joint limits .*acceleration = effort / worst-case joint inertia"):
        r = load_robot("arm7")
    assert r.assumed_limits == ("acceleration", "jerk")
    lim = r.limits
    # an independent sample 8x larger finds (nearly) the same worst-case inertia; joints whose
    # effort-based value exceeds the cap (light wrists: no armature in the model) get the cap
    by_effort = lim.torque / _worst_inertia_by_brute_force(r)
    cap = ACCELERATION_CAP_PER_VELOCITY * lim.velocity
    assert np.any(by_effort > 10 * cap)                     # light wrists: no armature in the model
    ratio = lim.acceleration / np.minimum(by_effort, cap)
    assert np.all(ratio > 1.0 - 1e-12) and np.all(ratio < 1.05)
    np.testing.assert_allclose(lim.jerk, JERK_PER_ACCELERATION * lim.acceleration, rtol=1e-15)


def test_armature_enters_the_worst_case_inertia(tmp_path):
    """Joint 1 of a one-link URDF: M_11 is constant, so a = effort / M_11 exactly."""
    p = tmp_path / "one.urdf"
    p.write_text("""<robot name="one"><link name="base"/>
      <link name="l1"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
        <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/></inertial></link>
      <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
        <limit lower="-3" upper="3" velocity="2" effort="10"/></joint></robot>""")
    with pytest.warns(LimitWarning):
        r = Robot.from_urdf(p)
    inertia = 0.02 + 2 * 0.5**2
    np.testing.assert_allclose(r.limits.acceleration, [10 / inertia], rtol=1e-12)


def test_fallback_without_effort_or_dynamics(tmp_path):
    p = tmp_path / "massless.urdf"
    p.write_text("""<robot name="m"><link name="base"/><link name="l1"/>
      <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
        <limit lower="-3" upper="3" velocity="2" effort="10"/></joint></robot>""")
    with pytest.warns(LimitWarning, match="5/s × velocity limit"):
        r = Robot.from_urdf(p)
    np.testing.assert_allclose(r.limits.acceleration, [ACCELERATION_PER_VELOCITY * 2.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        plain = Robot.from_urdf(p, assume_limits=False)
    assert plain.limits.acceleration is None and plain.assumed_limits == ()


def test_with_limits_replaces_given_fields_and_clears_assumed():
    with pytest.warns(LimitWarning):
        r = load_robot("arm7")
    given = r.with_limits(JointLimits(acceleration=[5.0] * 7))
    np.testing.assert_array_equal(given.limits.acceleration, [5.0] * 7)
    np.testing.assert_array_equal(given.limits.velocity, r.limits.velocity)       # kept
    np.testing.assert_array_equal(given.limits.jerk, [50.0] * 7)                  # follows, still assumed
    assert given.assumed_limits == ("jerk",)
    both = given.with_limits(JointLimits(jerk=[80.0] * 7))
    assert both.assumed_limits == () and np.all(both.limits.jerk == 80.0)
    with pytest.raises(InvalidInput, match="limits are for 3 joints"):
        r.with_limits(JointLimits(velocity=[1.0, 1.0, 1.0]))


def test_builtin_dh_models_assume_nothing():
    for name in ("puma560", "ur5", "planar2r", "planar3r", "scara"):
        with warnings.catch_warnings():
            warnings.simplefilter("error", LimitWarning)
            assert load_robot(name).assumed_limits == ()


def test_cli_robots_shows_assumed_values():
    res = CliRunner().invoke(app, ["robots", "--json"])
    assert res.exit_code == 0, res.output
    rows = {r["name"]: r for r in json.loads(res.stdout)}
    assert rows["arm7"]["assumed_limits"] == ["acceleration", "jerk"]
    assert rows["arm7"]["acceleration"][0] == pytest.approx(load_quiet("arm7").limits.acceleration[0], abs=1e-3)
    assert rows["puma560"]["assumed_limits"] == []
    table = CliRunner().invoke(app, ["robots"])
    assert "(assumed)" in table.stdout and "LimitWarning" not in table.output


def load_quiet(name: str) -> Robot:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LimitWarning)
        return load_robot(name)
