"""Numeric inverse kinematics: damped least squares / CLIK with restarts and null space."""

from __future__ import annotations

import numpy as np
import pytest
from robot_samples import random_q

from motionstack import InvalidInput, Unreachable
from motionstack.robot import IKStatus
from motionstack.robot.numeric_ik import IKModel, solve
from motionstack.spatial import make_pose, pose_distance

TOL_M = 1e-9      # m
TOL_RAD = 1e-9    # rad
SUCCESS_RATE = 0.995


@pytest.mark.parametrize(("name", "n"), [("ur5", 300), ("arm7", 300), ("puma560", 200)])
def test_numeric_ik_succeeds_on_reachable_random_poses(robots, name, n):
    """≥ 99.5 % of poses reached from random configurations within limits, from random seeds."""
    r = robots[name]
    T = r.fk(random_q(r, n, seed=21))
    seeds = random_q(r, n, seed=22)
    ok = 0
    for k in range(n):
        res = r.ik_numeric(T[k], seeds[k])
        if res.status is IKStatus.CONVERGED:
            ok += 1
            d, a = pose_distance(r.fk(res.q), T[k])
            assert d <= TOL_M * 1.01 and a <= TOL_RAD * 1.01
            assert r.within_limits(res.q)
    assert ok / n >= SUCCESS_RATE


@pytest.mark.parametrize("name", ["ur5", "arm7"])
def test_batch_numeric_ik_matches_tolerances(robots, name):
    r = robots[name]
    n = 400
    T = r.fk(random_q(r, n, seed=23))
    b = r.ik_numeric_batch(T, random_q(r, n, seed=24))
    assert b.success_rate >= SUCCESS_RATE
    d, a = pose_distance(r.fk(b.q[b.converged]), T[b.converged])
    assert d.max() <= TOL_M * 1.01 and a.max() <= TOL_RAD * 1.01
    assert np.all(r.within_limits(b.q))
    assert np.all(b.position_error[b.converged] <= TOL_M)


def test_position_only_mode_ignores_orientation(robots):
    r = robots["arm7"]
    q = random_q(r, 1, seed=25)[0]
    T = r.fk(q)
    T_rotated = T.copy()
    T_rotated[:3, :3] = np.eye(3)     # an orientation the arm need not reach
    res = r.ik_numeric(T_rotated, np.zeros(7), mode="position")
    assert res.status is IKStatus.CONVERGED and res.orientation_error == 0.0
    assert np.linalg.norm(r.fk(res.q)[:3, 3] - T[:3, 3]) <= TOL_M * 1.01


def test_planar_arm_full_pose_and_seed_near_solution(robots):
    r = robots["planar3r"]
    q = np.array([0.4, 1.2, -0.7])
    res = r.ik_numeric(r.fk(q), q + 0.05)
    assert res.status is IKStatus.CONVERGED and res.restarts == 0
    np.testing.assert_allclose(res.q, q, atol=1e-8)
    assert res.iterations < 15


def test_null_space_joint_limit_avoidance_centres_the_redundant_arm(robots):
    """The secondary task moves the 7-DOF arm toward its range centres without losing the pose.

    The arm has one redundant degree of freedom (a 1-D self-motion), so the gain per pose is
    bounded by where that self-motion can go; it must never make things worse.
    """
    r = robots["arm7"]
    lim = r.limits
    mid, half = (lim.position_min + lim.position_max) / 2, (lim.position_max - lim.position_min) / 2
    plain, centred = [], []
    for q in random_q(r, 12, seed=26):
        T = r.fk(q)
        a = r.ik_numeric(T, q * 0.9, max_iterations=300)
        b = r.ik_numeric(T, q * 0.9, secondary="joint_limits", max_iterations=300)
        assert a.status is IKStatus.CONVERGED and b.status is IKStatus.CONVERGED
        d, ang = pose_distance(r.fk(b.q), T)
        assert d <= TOL_M * 1.01 and ang <= TOL_RAD * 1.01
        plain.append(np.sum(((a.q - mid) / half) ** 2))
        centred.append(np.sum(((b.q - mid) / half) ** 2))
    assert np.all(np.array(centred) <= np.array(plain) + 1e-9)
    assert np.mean(centred) < 0.9 * np.mean(plain)


def test_null_space_manipulability_increases_it(robots):
    r = robots["arm7"]
    gains = []
    for q in random_q(r, 6, seed=27):
        T = r.fk(q)
        a = r.ik_numeric(T, q)      # converged at once: the seed itself
        b = r.ik_numeric(T, q, secondary="manipulability", max_iterations=150)
        assert b.status is IKStatus.CONVERGED
        gains.append(r.manipulability(b.q) - r.manipulability(a.q))
    assert min(gains) > -1e-9 and np.mean(gains) > 0


def test_unreachable_pose_reports_not_converged_and_unwrap_raises(robots):
    r = robots["ur5"]
    res = r.ik_numeric(make_pose(p=[2.0, 0.0, 0.3]), np.zeros(6), restarts=2)
    assert res.status is IKStatus.NOT_CONVERGED
    assert res.position_error > 0.9
    with pytest.raises(Unreachable, match="numeric IK did not converge after .* best position error") as exc:
        res.unwrap()
    assert exc.value.result is res
    with pytest.raises(TypeError, match="no truth value"):
        bool(res.status)
    with pytest.raises(TypeError, match=r"NumericIKResult has no truth value: test `res.status is IKStatus.CONVERGED`"):
        bool(res)
    good = r.ik_numeric(r.fk(r.home), r.home)
    assert good.unwrap() is good.q      # unwrap(): the payload, the joint vector


def test_numeric_ik_is_reproducible(robots):
    r = robots["puma560"]
    T = r.fk(random_q(r, 1, seed=28)[0])
    a = r.ik_numeric(T, np.zeros(6), seed=5)
    b = r.ik_numeric(T, np.zeros(6), seed=5)
    np.testing.assert_array_equal(a.q, b.q)


def test_numeric_ik_bad_options(robots):
    r = robots["ur5"]
    with pytest.raises(InvalidInput, match="unknown `mode` 'orientation'; choose one of: pose, position"):
        r.ik_numeric(np.eye(4), np.zeros(6), mode="orientation")
    with pytest.raises(InvalidInput, match="unknown `secondary` 'comfort'"):
        r.ik_numeric(np.eye(4), np.zeros(6), secondary="comfort")
    with pytest.raises(InvalidInput, match=r"`q_seed` must have shape \(6,\)"):
        r.ik_numeric(np.eye(4), np.zeros((2, 6)))
    with pytest.raises(InvalidInput, match="`tol_position` must be finite and > 0"):
        r.ik_numeric(np.eye(4), np.zeros(6), tol_position=0.0)
    with pytest.raises(InvalidInput, match="`restarts` must be an integer ≥ 0"):
        r.ik_numeric(np.eye(4), np.zeros(6), restarts=-1)
    with pytest.raises(InvalidInput, match="wrong argument size: `q_seed` has 3 rows for 2 poses"):
        r.ik_numeric_batch(np.stack([np.eye(4)] * 2), np.zeros((3, 6)))


@pytest.mark.parametrize(("name", "mode"), [("ur5", "pose"), ("arm7", "pose"), ("puma560", "pose"),
                                            ("arm7", "position"), ("planar3r", "pose")])
def test_lean_loop_takes_the_same_steps_as_the_general_loop(robots, name, mode):
    """Regression for the issue-4 fast path: without a secondary objective the lean loop
    must reproduce the general loop (same status, iterations, restarts, solution)."""
    r = robots[name]
    model = IKModel.from_robot(r)
    T = r.fk(random_q(r, 40, seed=31))
    seeds = random_q(r, 40, seed=32)
    for k in range(40):
        fast = solve(model, T[k], seeds[k], mode=mode, restarts=3)
        ref = solve(model, T[k], seeds[k], mode=mode, restarts=3, _general=True)
        assert fast.status is ref.status
        assert (fast.iterations, fast.restarts) == (ref.iterations, ref.restarts)
        np.testing.assert_allclose(fast.q, ref.q, rtol=0, atol=1e-9)
        assert fast.position_error == pytest.approx(ref.position_error, rel=1e-6, abs=1e-15)


def test_lean_loop_validates_like_as_pose(robots):
    """The cheap pose check falls back to `as_pose`, so bad poses raise its messages."""
    r = robots["ur5"]
    bad = np.eye(4)
    bad[3, 0] = 0.5
    with pytest.raises(InvalidInput, match="bottom row must be"):
        r.ik_numeric(bad, np.zeros(6))
    bad = np.eye(4)
    bad[:3, :3] = np.diag([1.0, 1.0, -1.0])
    with pytest.raises(InvalidInput, match="is not a rotation matrix"):
        r.ik_numeric(bad, np.zeros(6))
    bad = np.eye(4)
    bad[0, 3] = np.nan
    with pytest.raises(InvalidInput, match="must be finite"):
        r.ik_numeric(bad, np.zeros(6))
    with pytest.raises(InvalidInput, match=r"`T` must be one pose of shape \(4, 4\)"):
        r.ik_numeric(np.stack([np.eye(4)] * 2), np.zeros(6))
    res = r.ik_numeric(r.fk(np.full(6, 0.3)).tolist(), np.full(6, 0.3))   # a list goes the slow way
    assert res.status is IKStatus.CONVERGED
