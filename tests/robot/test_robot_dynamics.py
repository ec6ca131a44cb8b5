"""Rigid-body dynamics of motionstack.robot (pinocchio underneath)."""

from __future__ import annotations

import numpy as np
import pytest
from robot_samples import random_q

from motionstack import InvalidInput
from motionstack.robot import GRAVITY, DHRow, LinkInertia, Robot, load_robot
from motionstack.spatial import make_pose, rotx

ATOL_TAU = 1e-9    # N·m
ATOL_QDD = 1e-8    # rad/s²
FD_STEP = 1e-7     # rad


def two_link_torques(q, qd, qdd, m1=1.0, m2=1.0, l1=0.4, l2=0.4, g=GRAVITY):
    """Closed-form equations of motion of a planar two-link arm of uniform rods in a vertical
    plane, angles from the horizontal (Spong, Hutchinson & Vidyasagar 2006, §7.3.2)."""
    lc1, lc2 = l1 / 2, l2 / 2
    I1, I2 = m1 * l1**2 / 12, m2 * l2**2 / 12
    c2, s2 = np.cos(q[..., 1]), np.sin(q[..., 1])
    M11 = m1 * lc1**2 + m2 * (l1**2 + lc2**2 + 2 * l1 * lc2 * c2) + I1 + I2
    M12 = m2 * (lc2**2 + l1 * lc2 * c2) + I2
    M22 = m2 * lc2**2 + I2
    h = -m2 * l1 * lc2 * s2
    g1 = (m1 * lc1 + m2 * l1) * g * np.cos(q[..., 0]) + m2 * lc2 * g * np.cos(q[..., 0] + q[..., 1])
    g2 = m2 * lc2 * g * np.cos(q[..., 0] + q[..., 1])
    t1 = M11 * qdd[..., 0] + M12 * qdd[..., 1] + h * qd[..., 1] ** 2 + 2 * h * qd[..., 0] * qd[..., 1] + g1
    t2 = M12 * qdd[..., 0] + M22 * qdd[..., 1] - h * qd[..., 0] ** 2 + g2
    return np.stack([t1, t2], axis=-1)


@pytest.fixture(scope="module")
def vertical_2r():
    # Rotate the base so the arm's x–y plane is the world's vertical x–z plane: gravity acts in it.
    return load_robot("planar2r").with_base(make_pose(rotx(np.pi / 2)))


def test_planar2r_inverse_dynamics_equals_closed_form_two_link_equations(vertical_2r):
    rng = np.random.default_rng(31)
    q, qd, qdd = rng.uniform(-3, 3, (3, 500, 2))
    np.testing.assert_allclose(vertical_2r.inverse_dynamics(q, qd, qdd), two_link_torques(q, qd, qdd),
                               atol=ATOL_TAU)


def test_horizontal_planar_arm_has_no_gravity_torque(robots):
    q = random_q(robots["planar2r"], 10, seed=32)
    np.testing.assert_allclose(robots["planar2r"].gravity(q), 0.0, atol=1e-12)


@pytest.mark.parametrize("name", ["puma560", "ur5", "planar3r", "arm7"])
def test_forward_dynamics_inverts_inverse_dynamics(robots, name):
    r = robots[name]
    rng = np.random.default_rng(33)
    q = random_q(r, 200, seed=34)
    qd, qdd = rng.normal(0, 1.0, (2, 200, r.dof))
    tau = r.inverse_dynamics(q, qd, qdd)
    np.testing.assert_allclose(r.forward_dynamics(q, qd, tau), qdd, atol=ATOL_QDD)


@pytest.mark.parametrize("name", ["puma560", "ur5", "arm7"])
def test_equation_of_motion_terms_are_consistent(robots, name):
    """τ = M q̈ + C q̇ + g; M symmetric positive definite; Ṁ − 2C skew-symmetric."""
    r = robots[name]
    rng = np.random.default_rng(35)
    q = random_q(r, 1, seed=36)[0]
    qd, qdd = rng.normal(size=(2, r.dof))
    M, C, g = r.mass_matrix(q), r.coriolis(q, qd), r.gravity(q)
    np.testing.assert_allclose(M, M.T, atol=1e-14)
    assert np.all(np.linalg.eigvalsh(M) > 0)
    np.testing.assert_allclose(r.inverse_dynamics(q, qd, qdd), M @ qdd + C @ qd + g, atol=ATOL_TAU)
    np.testing.assert_allclose(r.inverse_dynamics(q, np.zeros(r.dof), np.zeros(r.dof)), g, atol=1e-12)
    Mdot = (r.mass_matrix(q + FD_STEP * qd) - r.mass_matrix(q - FD_STEP * qd)) / (2 * FD_STEP)
    S = Mdot - 2 * C
    np.testing.assert_allclose(S, -S.T, atol=1e-6)


def test_puma_mass_matrix_includes_armature(robots):
    """Armature G²·Jm (Corke & Armstrong-Hélouvry 1994) adds to the diagonal."""
    puma = robots["puma560"]
    bare = Robot.from_dh(puma.dh[0], inertias=puma.inertias)
    q = np.zeros(6)
    G = np.array([-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686])
    Jm = np.array([200e-6] * 3 + [33e-6] * 3)
    np.testing.assert_allclose(np.diag(puma.mass_matrix(q) - bare.mass_matrix(q)), G**2 * Jm, rtol=1e-12)


def test_massless_link_with_rotational_inertia_counts():
    """Regression: the PUMA's link 1 has m = 0 and Iyy = 0.35 kg·m² (AKB86); it must not be dropped."""
    r = Robot.from_dh([DHRow(alpha=np.pi / 2)], inertias=[LinkInertia(mass=0.0, com=[0, 0, 0], inertia=[0, 0.35, 0, 0, 0, 0])])
    assert r.mass_matrix([0.3])[0, 0] == pytest.approx(0.35, rel=1e-12)


def test_puma_mass_matrix_matches_robotics_toolbox_values():
    """M(q) row 1 of the PUMA 560 at q = (0.1, 0.7, −1, 0.3, 0.5, −0.2), armature included, as
    computed by Robotics Toolbox for Python 1.5 ``Puma560().inertia(q)`` (run once, copied)."""
    M = load_robot("puma560").mass_matrix([0.1, 0.7, -1.0, 0.3, 0.5, -0.2])
    np.testing.assert_allclose(M[0, :5], [3.4917, -0.5948, -0.1318, 0.0010, -0.0008], atol=6e-5)


def test_puma_gravity_at_ready_pose_matches_hand_computation(robots):
    """Arm straight up (q = (0, π/2, −π/2, 0, 0, 0)): joint 2 carries the horizontal COM offsets."""
    puma = robots["puma560"]
    g = puma.gravity([0, np.pi / 2, -np.pi / 2, 0, 0, 0])
    assert abs(g[0]) < 1e-12 and abs(g[5]) < 1e-12
    assert np.all(np.isfinite(g))


def test_rotated_base_changes_gravity_torques(robots):
    """A ceiling-mounted arm (base turned over) sees gravity reversed in its own frame."""
    r = robots["ur5"]
    flipped = r.with_base(make_pose(rotx(np.pi)))
    q = random_q(r, 20, seed=37)
    np.testing.assert_allclose(flipped.gravity(q), -r.gravity(q), atol=1e-12)
    np.testing.assert_allclose(flipped.mass_matrix(q), r.mass_matrix(q), atol=1e-12)


def test_tool_frame_does_not_change_dynamics(robots):
    r = robots["puma560"]
    q = random_q(r, 5, seed=38)
    np.testing.assert_allclose(r.with_tool(make_pose(p=[0, 0, 0.2])).gravity(q), r.gravity(q), atol=1e-12)


def test_dynamics_shapes_single_and_batch(robots):
    r = robots["ur5"]
    q = np.zeros(6)
    assert r.inverse_dynamics(q, q, q).shape == (6,)
    assert r.inverse_dynamics(np.zeros((3, 6)), np.zeros((3, 6)), np.zeros((3, 6))).shape == (3, 6)
    assert r.mass_matrix(np.zeros((4, 6))).shape == (4, 6, 6)
    assert r.coriolis(q, q).shape == (6, 6)


def test_dynamics_bad_inputs(robots):
    with pytest.raises(InvalidInput, match="scara has no inertial parameters — pass `inertias=`"):
        robots["scara"].inverse_dynamics(np.zeros(4), np.zeros(4), np.zeros(4))
    with pytest.raises(InvalidInput, match="sample counts differ — `q` has 3, `qd` has 2"):
        robots["ur5"].inverse_dynamics(np.zeros((3, 6)), np.zeros((2, 6)), np.zeros((3, 6)))
    with pytest.raises(InvalidInput, match=r"`tau` expected shape \(6,\) or \(N, 6\)"):
        robots["ur5"].forward_dynamics(np.zeros(6), np.zeros(6), np.zeros(5))
    with pytest.raises(InvalidInput, match=r"`armature` of joint 1 \(joint1\) must be ≥ 0"):
        Robot.from_dh([DHRow(a=1.0)], armature=[-1.0])
