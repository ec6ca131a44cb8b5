"""Closed-form inverse kinematics of the built-in models (motionstack.robot)."""

from __future__ import annotations

import re
from collections.abc import Sequence

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from robot_samples import MODELS_WITH_CLOSED_FORM, random_q

from motionstack import InvalidInput, Unreachable
from motionstack.robot import Configuration, DHRow, IKSolutions, Puma, Robot
from motionstack.spatial import make_pose, pose_distance, rotx, roty, rotz

POSE_TOL_M = 1e-9     # m: every solution reproduces the target position
POSE_TOL_RAD = 1e-9   # rad: ... and orientation
SAME_Q_TOL = 1e-7     # rad/m: the original configuration is among the solutions
N_RANDOM = 1000
EXPECTED_BRANCHES = {"puma560": 8, "ur5": 8, "planar2r": 2, "planar3r": 2, "scara": 2}


def turn_distance(robot, a, b):
    """|a − b| per joint, modulo whole turns for revolute joints."""
    d = a - b
    rev = np.array([t == "revolute" for t in robot.joint_types])
    d[..., rev] = (d[..., rev] + np.pi) % (2 * np.pi) - np.pi
    return np.abs(d)


@pytest.mark.parametrize("name", MODELS_WITH_CLOSED_FORM)
def test_every_solution_reproduces_pose_and_original_is_found(robots, name):
    """1,000 seeded configurations within limits: each returned solution reproduces the pose
    to 1e-9 m / 1e-9 rad, and the configuration the pose came from is one of them (issue 4)."""
    r = robots[name]
    Q = random_q(r, N_RANDOM, seed=11)
    T = r.fk(Q)
    batch = r.ik_batch(T)
    assert batch.q.shape == (N_RANDOM, EXPECTED_BRANCHES[name], r.dof)
    ok = batch.valid
    Tq = r.fk(batch.q.reshape(-1, r.dof)).reshape(batch.q.shape[:2] + (4, 4))
    d, ang = pose_distance(Tq, T[:, None])
    assert d[ok].max() < POSE_TOL_M
    if r.closed_form.full_pose:
        assert ang[ok].max() < POSE_TOL_RAD
    assert np.all(batch.within_limits[ok]) and np.all(r.within_limits(batch.q[ok]))
    close = (turn_distance(r, batch.q, Q[:, None]).max(axis=2) < SAME_Q_TOL) & ok
    assert close.any(axis=1).all()
    # The branch holding the original configuration is the one `configuration()` names.
    idx = np.argmax(close, axis=1)
    names = [str(c) for c in r.configuration(Q)]
    assert names == [str(batch.configs[i]) for i in idx]


@pytest.mark.parametrize("name", MODELS_WITH_CLOSED_FORM)
def test_ik_list_api_matches_batch_and_reports_residuals(robots, name):
    r = robots[name]
    for q in random_q(r, 20, seed=12):
        sols = r.ik(r.fk(q))
        assert 1 <= len(sols) <= EXPECTED_BRANCHES[name]
        assert len({str(s.config) for s in sols}) == len(sols)
        for s in sols:
            assert s.position_error < POSE_TOL_M and s.orientation_error < POSE_TOL_RAD
            assert r.within_limits(s.q)
            assert str(r.configuration(s.q)) == str(s.config)
        assert min(turn_distance(r, s.q, q).max() for s in sols) < SAME_Q_TOL


def test_puma_all_eight_configurations_for_a_central_pose(robots):
    unlimited = Robot.from_dh(robots["puma560"].dh[0], closed_form=Puma)   # no joint limits
    q = np.array([0.3, 0.6, -1.9, 0.4, 0.8, -0.5])
    sols = unlimited.ik(unlimited.fk(q))
    assert len(sols) == 8
    assert {s.config.pdl2 for s in sols} == {"", "W", "E", "E W", "S", "S W", "S E", "S E W"}


@pytest.mark.parametrize("name", ["puma560", "ur5"])
def test_config_selection_returns_only_that_branch(robots, name):
    r = robots[name]
    q = random_q(r, 1, seed=13)[0]
    want = r.configuration(q)
    sols = r.ik(r.fk(q), config=want.pdl2 if want.pdl2 else "right up noflip")
    assert len(sols) == 1 and str(sols[0].config) == str(want)
    assert turn_distance(r, sols[0].q, q).max() < SAME_Q_TOL
    partial = r.ik(r.fk(q), config="S" if want.shoulder == "left" else "right")
    assert all(s.config.shoulder == want.shoulder for s in partial)


def test_near_picks_whole_turn_equivalent_inside_limits(robots):
    ur5 = robots["ur5"]
    q = np.array([4.0, -1.0, 1.2, -5.5, 1.0, 5.9])   # beyond ±π but inside ±2π
    sols = ur5.ik(ur5.fk(q), near=q)
    assert min(np.abs(s.q - q).max() for s in sols) < SAME_Q_TOL
    wrapped = ur5.ik(ur5.fk(q))
    assert all(np.all(np.abs(s.q) <= np.pi + 1e-12) for s in wrapped)


def test_out_of_limit_solutions_are_dropped(robots):
    puma = robots["puma560"]
    q = random_q(puma, 200, seed=14)
    counts = [len(puma.ik(T)) for T in puma.fk(q)]
    assert min(counts) >= 1 and max(counts) <= 8 and np.mean(counts) < 8


def test_wrist_singularity_is_flagged_and_solutions_still_returned(robots):
    puma = robots["puma560"]
    q = np.array([0.2, 0.5, -1.0, 0.3, 0.0, 0.1])   # q5 = 0: q4 and q6 are not determined
    sols = puma.ik(puma.fk(q))
    # Exactly the branches that keep q5 = 0 (the original elbow) are singular; the other
    # elbow branch bends the wrist and is regular.
    assert [s.singular for s in sols] == [abs(np.sin(s.q[4])) < 1e-6 for s in sols]
    # Only q4 + q6 is determined there; the solver puts it all in q4.
    assert any(s.singular and np.abs(s.q[:3] - q[:3]).max() < 1e-7 and abs(s.q[3] + s.q[5] - 0.4) < 1e-7
               for s in sols)
    assert any(not s.singular for s in sols)
    assert all(s.position_error < POSE_TOL_M and s.orientation_error < POSE_TOL_RAD for s in sols)
    ur5 = robots["ur5"]
    qu = np.array([0.4, -1.2, 1.0, 0.3, 0.0, -0.7])
    solu = ur5.ik(ur5.fk(qu))
    assert any(s.singular for s in solu)
    assert all(s.position_error < POSE_TOL_M and s.orientation_error < POSE_TOL_RAD for s in solu)


def test_planar2r_boundary_singularity(robots):
    r = robots["planar2r"]
    sols = r.ik(make_pose(p=[0.8, 0.0, 0.0]))
    assert len(sols) == 2 and all(s.singular for s in sols)
    np.testing.assert_allclose(sols[0].q, [0.0, 0.0], atol=1e-12)


def test_planar_and_scara_with_tool_and_base(robots):
    base = make_pose(rotz(0.4), [0.1, 0.2, 0.0])
    tool = make_pose(rotz(0.3), [0.05, 0.02, 0.0])
    for name in ("planar2r", "planar3r", "scara", "puma560", "ur5"):
        r = robots[name].with_base(base).with_tool(tool)
        for q in random_q(r, 30, seed=15):
            sols = r.ik(r.fk(q))
            assert min(turn_distance(r, s.q, q).max() for s in sols) < SAME_Q_TOL
            assert max(s.position_error for s in sols) < POSE_TOL_M


def test_vertical_plane_robot_ik_through_rotated_base(robots):
    r = robots["planar3r"].with_base(make_pose(rotx(np.pi / 2)))
    q = np.array([0.3, 1.1, -0.6])
    sols = r.ik(r.fk(q))
    assert min(np.abs(s.q - q).max() for s in sols) < SAME_Q_TOL


@settings(max_examples=200, deadline=None, derandomize=True)
@given(st.lists(st.floats(-1.0, 1.0), min_size=6, max_size=6))
def test_property_fk_of_ik_is_identity_on_puma(robots, u):
    """Property (hypothesis, deterministic profile): fk(ik(x)) == x for reachable x."""
    puma = robots["puma560"]
    lim = puma.limits
    q = lim.position_min + (np.array(u) + 1.0) / 2.0 * (lim.position_max - lim.position_min)
    T = puma.fk(q)
    for s in puma.ik(T):
        d, a = pose_distance(puma.fk(s.q), T)
        assert d < POSE_TOL_M and a < POSE_TOL_RAD


# --- unreachable and bad input --------------------------------------------------------

def _assert_no_solution(sols, pattern):
    """ik() returns no solution and says why; the single-answer form raises that reason,
    and the error carries the result."""
    assert isinstance(sols, IKSolutions) and len(sols) == 0
    assert re.search(pattern, sols.reason), sols.reason
    with pytest.raises(Unreachable, match=pattern) as exc:
        sols.unwrap()
    assert exc.value.result is sols


def test_unreachable_says_how_far(robots):
    _assert_no_solution(robots["planar2r"].ik(make_pose(p=[1.0, 0.0, 0.0])), r"lies 0\.2 m outside the workspace")
    _assert_no_solution(robots["planar3r"].ik(make_pose(p=[1.1, 0.0, 0.0])), r"lies 0\.1 m outside the workspace")
    _assert_no_solution(robots["puma560"].ik(make_pose(p=[2.0, 0.0, 0.5])), "outside the workspace")
    _assert_no_solution(robots["ur5"].ik(make_pose(p=[0.0, 0.0, 1.5])), "outside the workspace")


def test_pose_out_of_plane_is_unreachable_for_planar_arm(robots):
    _assert_no_solution(robots["planar3r"].ik(make_pose(roty(0.1), [0.5, 0.2, 0.0])),
                        r"departs by 0\.1 .* from the poses a planar 3R arm can take")
    # tool pointing up
    _assert_no_solution(robots["scara"].ik(make_pose(np.eye(3), [0.4, 0.2, 0.3])), "SCARA arm can take")


def test_all_solutions_out_of_limits_raises_with_violations(robots):
    scara = robots["scara"]
    T = scara.fk([0.3, 0.5, 0.1, 0.2])
    T[2, 3] = 0.5   # above the quill's top: q3 = d1 − z < 0
    _assert_no_solution(scara.ik(T),
                        r"every solution violates the joint limits — .*joint 3 \(j3\) = -0\.113 < min 0")


def test_config_not_available_lists_reachable_ones(robots):
    puma = robots["puma560"]
    q = random_q(puma, 1, seed=16)[0]
    T = puma.fk(q)
    # A configuration whose solution violates the limits at this pose, or is absent.
    valid = {str(c) for c, v in zip(puma.ik_batch(T).configs, puma.ik_batch(T).valid[0], strict=True) if v}
    missing = next(str(c) for c in puma.ik_batch(T).configs if str(c) not in valid)
    _assert_no_solution(puma.ik(T, config=missing), "in configuration")


def test_bad_config_strings():
    with pytest.raises(InvalidInput, match="unknown configuration token 'X' in `config` 'S X'; valid tokens: S, E, W"):
        Configuration.parse("S X")
    with pytest.raises(InvalidInput, match="sets the elbow flag twice"):
        Configuration.parse("up down")
    with pytest.raises(InvalidInput, match="unknown `wrist` flag 'flipped'"):
        Configuration(wrist="flipped")
    assert Configuration.parse("left, down flip").pdl2 == "S E W"
    assert str(Configuration.parse("")) == "any"


def test_no_closed_form_and_bad_pose(robots):
    with pytest.raises(InvalidInput, match="has no closed-form inverse kinematics — use `robot.ik_numeric"):
        robots["arm7"].ik(np.eye(4))
    with pytest.raises(InvalidInput, match=r"`T` must be one pose of shape \(4, 4\)"):
        robots["ur5"].ik(np.stack([np.eye(4)] * 2))
    with pytest.raises(InvalidInput, match="is not a rotation matrix"):
        robots["ur5"].ik(np.diag([1.0, 2.0, 1.0, 1.0]))


def test_closed_form_structure_is_checked():
    rows = [DHRow(d=0.672, alpha=np.pi / 2), DHRow(a=0.4318), DHRow(d=0.15, a=0.02, alpha=-np.pi / 2),
            DHRow(d=0.43, alpha=np.pi / 2), DHRow(alpha=-np.pi / 2), DHRow(alpha=0.1)]
    with pytest.raises(InvalidInput, match=r"needs DH row 6 `alpha` = 0\.0, got 0\.1 — use `ik_numeric`"):
        Robot.from_dh(rows, closed_form=Puma)      # rows numbered from 1, like the joints
    rows[5] = DHRow(alpha=0.1, name="flange_roll")
    with pytest.raises(InvalidInput, match=r"needs DH row 6 \(flange_roll\) `alpha` = 0\.0, got 0\.1"):
        Robot.from_dh(rows, closed_form=Puma)


def test_batch_select_follows_one_configuration(robots):
    """A Cartesian path inverted on one branch: select() gives (N, dof) and a validity mask."""
    ur5 = robots["ur5"]
    q0 = np.array([0.3, -1.2, 1.4, -0.8, 1.1, 0.2])
    Q = q0 + np.linspace(0, 0.3, 50)[:, None] * np.array([1, 0.5, -0.5, 0.2, 0.1, 0.3])
    want = ur5.configuration(q0)
    q, valid = ur5.ik_batch(ur5.fk(Q), near=Q).select(want)
    assert valid.all()
    np.testing.assert_allclose(q, Q, atol=SAME_Q_TOL)


def test_reach_estimates(robots):
    assert robots["planar2r"].reach() == pytest.approx(0.8, abs=1e-4)
    assert robots["planar3r"].reach() == pytest.approx(1.0, abs=1e-3)
    with pytest.raises(InvalidInput, match="`samples` must be a positive integer"):
        robots["ur5"].reach(samples=0)


def test_ur5_exact_wrist_singularity_uses_near_for_the_free_joint(robots):
    """Regression: at q5 = 0 exactly the UR's q6 is free; with near= the path keeps it."""
    ur5 = robots["ur5"]
    q = np.array([0.4, -1.2, 1.0, 0.3, 0.0, -0.7])
    sols = ur5.ik(ur5.fk(q), near=q)
    assert any(np.abs(s.q - q).max() < SAME_Q_TOL and s.singular for s in sols)
    assert all(s.position_error < POSE_TOL_M and s.orientation_error < POSE_TOL_RAD for s in sols)


@pytest.mark.parametrize("name", MODELS_WITH_CLOSED_FORM)
def test_ik_residuals_and_condition_index_match_fk_and_the_robot(robots, name):
    """Regression for the issue-4 single-pose path (residuals and condition index from
    pinocchio per solution): they agree with the robot's own fk / condition_index, also
    with a base and a tool, and `ik` returns the valid columns of `ik_batch` in order."""
    base = make_pose(rotz(0.4) @ rotx(0.1 if name in ("puma560", "ur5") else 0.0), [0.1, 0.2, 0.0])
    tool = make_pose(rotz(0.3), [0.05, 0.02, 0.0])
    for r in (robots[name], robots[name].with_base(base).with_tool(tool)):
        for q in random_q(r, 10, seed=16):
            T = r.fk(q)
            sols = r.ik(T)
            b = r.ik_batch(T)
            cols = np.flatnonzero(b.valid[0])
            assert [str(s.config) for s in sols] == [str(b.configs[c]) for c in cols]
            for s, c in zip(sols, cols, strict=True):
                np.testing.assert_array_equal(s.q, b.q[0, c])
                d, a = pose_distance(r.fk(s.q), T)
                assert s.position_error == pytest.approx(float(d), abs=1e-12)
                if r.closed_form.full_pose:
                    assert s.orientation_error == pytest.approx(float(a), abs=1e-12)
                if r.task_axes is not None:
                    assert s.condition_index == pytest.approx(r.condition_index(s.q), rel=1e-9, abs=1e-12)


# --- one rule for ik(): return what exists, with a reason; unwrap() is the raising form ---

def test_readme_tour_line_puma_ik_with_config_works():
    """Issue 10 #11: `puma.ik(T, config="S E")` returns (no longer raises)."""
    puma = load_puma()
    T = puma.fk([0.3, 0.6, -1.9, 0.4, 0.8, -0.5])
    sols = puma.ik(T, config="S E")
    assert isinstance(sols, IKSolutions)
    everything = puma.ik(T)
    assert [str(s.config) for s in everything] == ["right up noflip", "right down noflip"]
    assert len(sols) == 0 and "'left down noflip'" in sols.reason and "joint 1 (waist)" in sols.reason
    on_e = puma.ik(T, config="E")
    assert [str(s.config) for s in on_e] == ["right down noflip"] and on_e.reason is None
    np.testing.assert_array_equal(on_e.unwrap(), everything[1].q)   # unwrap(): the payload, q


def load_puma():
    from motionstack.robot import load_robot

    return load_robot("puma560")


@pytest.mark.parametrize("name", MODELS_WITH_CLOSED_FORM)
def test_ik_with_and_without_config_follow_the_same_rule(robots, name):
    """For every branch of random poses: ik(T, config=c) == the c-entries of ik(T); never raises."""
    r = robots[name]
    for q in random_q(r, 6, seed=31):
        T = r.fk(q)
        every = r.ik(T)
        assert len(every) > 0 and every.reason is None
        for c in r.closed_form.configs:
            one = r.ik(T, config=c)
            expected = [s for s in every if s.config == c]
            assert [s.config for s in one] == [s.config for s in expected]
            for a, b in zip(one, expected, strict=True):
                np.testing.assert_array_equal(a.q, b.q)
            assert (one.reason is None) == (len(one) > 0)


def test_ik_solutions_requires_reason_exactly_when_empty():
    with pytest.raises(InvalidInput, match=r"give a `reason` exactly when there is no solution \(got 0 solutions"):
        IKSolutions([])
    assert repr(IKSolutions([], "far away")) == "IKSolutions([], reason='far away')"


def test_ik_solutions_is_an_immutable_sequence_without_truth_value(robots):
    """Issue 23: a tuple-backed Sequence (not a list), no truth value, unwrap() -> q."""
    puma = robots["puma560"]
    q = np.array([0.1, 0.7, -2.0, 0.3, 0.5, -0.2])
    sols = puma.ik(puma.fk(q))
    assert isinstance(sols, Sequence) and not isinstance(sols, list)
    assert isinstance(sols.solutions, tuple) and len(sols) == len(sols.solutions) == 3
    assert sols[-1] is sols.solutions[-1] and sols[1:] == sols.solutions[1:]
    assert [s.config for s in reversed(sols)] == [s.config for s in sols.solutions[::-1]]
    assert sols.index(sols[2]) == 2 and sols[0] in sols
    with pytest.raises(TypeError, match=r"IKSolutions has no truth value: test `len\(sols\) == 0`"):
        bool(sols)
    with pytest.raises(TypeError, match="no truth value"):
        bool(IKSolutions([], "far away"))
    with pytest.raises(AttributeError):
        sols.reason = "changed"   # frozen
    with pytest.raises((AttributeError, TypeError)):
        sols.append(sols[0])  # type: ignore[attr-defined]
    np.testing.assert_allclose(sols.unwrap(), q, atol=SAME_Q_TOL)
    assert sols.unwrap() is sols[0].q
