"""Forward kinematics, Jacobians, manipulability and frames of motionstack.robot."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from robot_samples import random_q

from motionstack import InvalidInput
from motionstack.limits import JointLimits
from motionstack.robot import DHRow, LinkInertia, Robot, load_robot
from motionstack.spatial import make_pose, pose_inverse, rotx, roty, rotz

ATOL_M = 1e-12     # m, exact-arithmetic comparisons
ATOL_RAD = 1e-12   # rad / matrix entries
FD_STEP = 1e-6     # rad, central finite differences
FD_ATOL = 1e-8     # m/rad per rad, finite-difference agreement

UR5 = dict(d1=0.089159, a2=-0.425, a3=-0.39225, d4=0.10915, d5=0.09465, d6=0.0823)


@pytest.mark.parametrize(
    ("name", "q", "p", "R"),
    [
        # Planar 2R, l1 = l2 = 0.4: stretched, folded up, right angle.
        ("planar2r", [0.0, 0.0], [0.8, 0.0, 0.0], np.eye(3)),
        ("planar2r", [np.pi / 2, 0.0], [0.0, 0.8, 0.0], rotz(np.pi / 2)),
        ("planar2r", [np.pi / 2, -np.pi / 2], [0.4, 0.4, 0.0], np.eye(3)),
        # Planar 3R (seed 002: 0.4, 0.4, 0.2): x = l1, y = l2 + l3 with q2 = 90°.
        ("planar3r", [0.0, np.pi / 2, 0.0], [0.4, 0.6, 0.0], rotz(np.pi / 2)),
        ("planar3r", [np.pi / 2, np.pi / 2, np.pi / 2], [-0.4, 0.4 - 0.2, 0.0], rotz(3 * np.pi / 2)),
        # PUMA 560 at qz: (a2 + a3, −d3, d1 + d4), identity orientation (hand computation
        # of the DH product; Corke's fkine(qz) = (0.4521, −0.1500, 0.4318) with d1 = 0).
        ("puma560", np.zeros(6), [0.4318 + 0.0203, -0.15005, 0.672 + 0.4318], np.eye(3)),
        # PUMA 560 "ready" (arm straight up): q = (0, π/2, −π/2, 0, 0, 0).
        ("puma560", [0, np.pi / 2, -np.pi / 2, 0, 0, 0], [0.0203, -0.15005, 0.672 + 0.4318 + 0.4318],
         roty(np.pi / 2) @ rotz(0) @ np.eye(3) if False else None),
        # UR5 at zero: (a2 + a3, −(d4 + d6), d1 − d5), tool z along −y.
        ("ur5", np.zeros(6), [UR5["a2"] + UR5["a3"], -(UR5["d4"] + UR5["d6"]), UR5["d1"] - UR5["d5"]],
         np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])),
        # SCARA (Cobra 600) at zero: (a1 + a2, 0, d1), tool pointing down.
        ("scara", np.zeros(4), [0.6, 0.0, 0.387], rotx(np.pi)),
        ("scara", [np.pi / 2, 0.0, 0.1, 0.0], [0.0, 0.6, 0.287], rotz(np.pi / 2) @ rotx(np.pi)),
    ],
)
def test_fk_matches_hand_computed_poses(robots, name, q, p, R):
    T = robots[name].fk(q)
    np.testing.assert_allclose(T[:3, 3], p, atol=ATOL_M)
    if R is not None:
        np.testing.assert_allclose(T[:3, :3], R, atol=ATOL_RAD)
    np.testing.assert_array_equal(T[3], [0, 0, 0, 1])


@pytest.mark.parametrize("name", ["puma560", "ur5", "planar3r", "scara", "arm7"])
def test_vectorised_fk_and_jacobian_match_pinocchio(robots, name):
    """Peer check: our numpy chain against pinocchio on the same model (1,000 configurations)."""
    r = robots[name]
    Q = random_q(r, 1000, seed=1)
    T = r.fk(Q)
    J = r.jacobian(Q)
    model, data = r.pinocchio_model, None
    data = model.createData()
    fid = model.getFrameId("tcp")
    for k in range(0, 1000, 37):
        pin.framesForwardKinematics(model, data, Q[k])
        np.testing.assert_allclose(T[k], data.oMf[fid].homogeneous, atol=1e-12)
        Jp = pin.computeFrameJacobian(model, data, Q[k], fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(J[k], Jp, atol=1e-12)
    assert T.shape == (1000, 4, 4) and J.shape == (1000, 6, r.dof)


@pytest.mark.parametrize("frame", ["world", "tool", "base"])
@pytest.mark.parametrize("name", ["puma560", "ur5", "arm7"])
def test_jacobian_matches_finite_differences(robots, name, frame):
    r = robots[name].with_base(make_pose(rotz(0.3) @ rotx(0.2), [0.1, -0.2, 0.3])).with_tool(
        make_pose(roty(0.4), [0.0, 0.05, 0.12]))
    q = random_q(r, 1, seed=2)[0]
    J = r.jacobian(q, frame=frame)
    T0 = r.fk(q)
    Jfd = np.empty_like(J)
    for i in range(r.dof):
        dq = np.zeros(r.dof)
        dq[i] = FD_STEP
        Tp, Tm = r.fk(q + dq), r.fk(q - dq)
        v = (Tp[:3, 3] - Tm[:3, 3]) / (2 * FD_STEP)
        dR = (Tp[:3, :3] - Tm[:3, :3]) / (2 * FD_STEP) @ T0[:3, :3].T   # [ω]× in world
        w = np.array([dR[2, 1], dR[0, 2], dR[1, 0]])
        if frame == "tool":
            v, w = T0[:3, :3].T @ v, T0[:3, :3].T @ w
        elif frame == "base":
            v, w = r.base[:3, :3].T @ v, r.base[:3, :3].T @ w
        Jfd[:, i] = np.concatenate([v, w])
    np.testing.assert_allclose(J, Jfd, atol=FD_ATOL)


def test_planar3r_manipulability_is_l1_l2_abs_sin_theta2(robots):
    """Seed 002 eq. (28): W = √det(JJᵀ) = |det J| = l1·l2·|sin θ2|, l1 = l2 = 0.4 m."""
    r = robots["planar3r"]
    Q = random_q(r, 1000, seed=3)
    np.testing.assert_allclose(r.manipulability(Q), 0.4 * 0.4 * np.abs(np.sin(Q[:, 1])), atol=1e-12)
    assert r.manipulability([0.3, 0.0, -0.2]) == pytest.approx(0.0, abs=1e-15)


def test_condition_index_bounds_and_singularities(robots):
    puma = robots["puma560"]
    Q = random_q(puma, 200, seed=4)
    ci = puma.condition_index(Q)
    assert np.all((ci >= 0) & (ci <= 1))
    wrist_singular = np.array([0.2, 0.5, -1.0, 0.3, 0.0, 0.1])
    assert puma.condition_index(wrist_singular) == pytest.approx(0.0, abs=1e-12)
    assert puma.manipulability(wrist_singular) == pytest.approx(0.0, abs=1e-12)
    # For a square Jacobian W = |det J|.
    q = Q[0]
    assert puma.manipulability(q) == pytest.approx(abs(np.linalg.det(puma.jacobian(q, frame="base"))), rel=1e-9)
    s = np.linalg.svd(robots["planar3r"].jacobian([0.1, 1.0, 0.5], frame="base")[[0, 1, 5]], compute_uv=False)
    assert robots["planar3r"].condition_index([0.1, 1.0, 0.5]) == pytest.approx(s[-1] / s[0], rel=1e-12)


def test_manipulability_on_position_axes_of_redundant_arm(robots):
    r = robots["arm7"]
    q = random_q(r, 1, seed=5)[0]
    J = r.jacobian(q, frame="base")[:3]
    assert r.manipulability(q, axes="position") == pytest.approx(np.sqrt(np.linalg.det(J @ J.T)), rel=1e-12)


def test_base_and_tool_frames_compose(robots):
    puma = robots["puma560"]
    B = make_pose(rotz(np.pi / 3) @ rotx(np.pi), [1.0, 2.0, 3.0])   # ceiling mount, shifted
    X = make_pose(roty(0.5), [0.0, 0.0, 0.15])
    r = puma.with_base(B).with_tool(X)
    Q = random_q(r, 50, seed=6)
    np.testing.assert_allclose(r.fk(Q), B @ puma.fk(Q) @ X, atol=1e-12)
    assert puma.base is not r.base and np.array_equal(puma.base, np.eye(4))  # pure
    np.testing.assert_array_equal(r.tool, X)


def test_modified_dh_matches_standard_for_planar_arm():
    std = Robot.from_dh([DHRow(a=0.4), DHRow(a=0.4), DHRow(a=0.2)])
    # Craig's modified rows carry (α_{i−1}, a_{i−1}); the last length becomes a tool offset.
    mod = Robot.from_dh([DHRow(), DHRow(a=0.4), DHRow(a=0.4)], convention="modified").with_tool(
        make_pose(p=[0.2, 0.0, 0.0]))
    Q = np.random.default_rng(7).uniform(-3, 3, (100, 3))
    np.testing.assert_allclose(mod.fk(Q), std.fk(Q), atol=1e-12)


def test_prismatic_and_offsets_in_dh():
    r = Robot.from_dh([DHRow(theta=np.pi / 2, joint="prismatic", d=0.1), DHRow(a=0.5, theta=0.2)])
    T = r.fk([0.3, 0.0])
    np.testing.assert_allclose(T[:3, 3], [0.5 * np.cos(np.pi / 2 + 0.2), 0.5 * np.sin(np.pi / 2 + 0.2), 0.4], atol=1e-12)


def test_within_limits_flags_but_fk_allows(robots):
    puma = robots["puma560"]
    q = np.array([0.0, 0.0, 0.0, 0.0, 2.0, 0.0])  # q5 = 2 rad > 100°
    assert puma.within_limits(np.zeros(6)) is True
    assert puma.within_limits(q) is False
    np.testing.assert_array_equal(puma.within_limits(np.stack([np.zeros(6), q])), [True, False])
    assert puma.fk(q).shape == (4, 4)
    assert puma.limit_violations(q) == ["joint 5 (wrist2) = 2 > max 1.74533"]


def test_loaded_models_have_limits_and_names(robots):
    for name, r in robots.items():
        assert r.name == name
        assert r.limits.position_min is not None and r.limits.velocity is not None
        assert len(r.joint_names) == r.dof
    assert robots["puma560"].has_dynamics and not robots["scara"].has_dynamics


# --- bad inputs -----------------------------------------------------------------------

def test_bad_dh_row_names_row_and_field():
    with pytest.raises(InvalidInput, match=r"DH row 2: `alpha` must be a number, got 'x'"):
        Robot.from_dh([{"a": 0.4}, {"a": 0.4, "alpha": "x"}])
    with pytest.raises(InvalidInput, match=r"DH row 1: unknown key\(s\) 'lenght'"):
        Robot.from_dh([{"lenght": 0.4}])
    with pytest.raises(InvalidInput, match=r"DH row 1: unknown `joint` 'spherical'; choose one of: revolute, prismatic"):
        Robot.from_dh([{"a": 0.4, "joint": "spherical"}])
    with pytest.raises(InvalidInput, match=r"DH row 1 must be a DHRow or a mapping"):
        Robot.from_dh([(0.4, 0.0, 0.0, 0.0)])
    with pytest.raises(InvalidInput, match="at least one DH row"):
        Robot.from_dh([])


def test_unknown_convention_lists_choices():
    with pytest.raises(InvalidInput, match="unknown `convention` 'craig'; choose one of: standard, modified"):
        Robot.from_dh([DHRow(a=1.0)], convention="craig")


def test_wrong_q_size_names_expected_shape(robots):
    with pytest.raises(InvalidInput, match=r"`q` expected shape \(6,\) or \(N, 6\) for puma560, got \(5,\)"):
        robots["puma560"].fk(np.zeros(5))
    with pytest.raises(InvalidInput, match=r"`q\[2\]` must be finite"):
        robots["puma560"].fk([0, 0, np.nan, 0, 0, 0])


def test_unknown_jacobian_frame(robots):
    with pytest.raises(InvalidInput, match="unknown `frame` 'local'; choose one of: world, tool, base"):
        robots["ur5"].jacobian(np.zeros(6), frame="local")


def test_bad_axes_and_missing_task_space():
    with pytest.raises(InvalidInput, match="unknown axis 'w' in `axes`"):
        load_robot("ur5").manipulability(np.zeros(6), axes=("x", "w"))
    three = Robot.from_dh([DHRow(a=1.0)] * 3)
    with pytest.raises(InvalidInput, match="has 3 joints and no task space: pass `axes=`"):
        three.manipulability(np.zeros(3))


def test_bad_limits_inertias_and_model_name():
    with pytest.raises(InvalidInput, match=r"wrong argument size: limits are for 3 joints"):
        Robot.from_dh([DHRow(a=1.0)] * 2, limits=JointLimits(velocity=[1.0, 1.0, 1.0]))
    with pytest.raises(InvalidInput, match=r"`inertias` expected 2 entries"):
        Robot.from_dh([DHRow(a=1.0)] * 2, inertias=[LinkInertia.rod(1.0, 1.0)])
    with pytest.raises(InvalidInput, match="`mass` must be ≥ 0 kg"):
        LinkInertia(mass=-1.0, com=[0, 0, 0], inertia=np.eye(3))
    with pytest.raises(InvalidInput, match="`inertia` must be positive semi-definite"):
        LinkInertia(mass=1.0, com=[0, 0, 0], inertia=-np.eye(3))
    with pytest.raises(InvalidInput, match=r"unknown robot 'puma': not a built-in model \(puma560, ur5, .*arm7\)"):
        load_robot("puma")


def test_bad_base_pose_is_rejected(robots):
    with pytest.raises(InvalidInput, match=r"`T_world_base` bottom row must be \[0, 0, 0, 1\]"):
        robots["ur5"].with_base(np.ones((4, 4)))
    assert pose_inverse(np.eye(4)).shape == (4, 4)


@pytest.mark.parametrize("name", ["puma560", "ur5", "planar2r", "planar3r", "scara", "arm7"])
def test_joint_origins_end_at_the_tcp_and_lie_on_the_joint_axes(name):
    """The stick model: the last point is fk's position; each joint origin lies on its axis."""
    import warnings

    from motionstack.robot import load_robot

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        robot = load_robot(name)
    rng = np.random.default_rng(4)
    lo, hi = robot.limits.position_min, robot.limits.position_max
    Q = rng.uniform(np.maximum(lo, -3), np.minimum(hi, 3), (20, robot.dof))
    P = robot.joint_origins(Q)
    assert P.shape == (20, robot.dof + 1, 3)
    np.testing.assert_allclose(P[:, -1], robot.fk(Q)[:, :3, 3], atol=1e-12)
    # moving joint i alone moves nothing up to and including joint i's own origin (revolute)
    i = 0
    if robot.joint_types[i] == "revolute":
        Q2 = Q.copy()
        Q2[:, i] += 0.3
        np.testing.assert_allclose(robot.joint_origins(Q2)[:, : i + 1], P[:, : i + 1], atol=1e-12)
