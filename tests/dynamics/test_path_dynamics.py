"""Path dynamics a(s), b(s), c(s) and the constraints' path forms, against direct evaluation."""

import numpy as np
import pytest
from dyn_paths import waypoint_spline

from motionstack import InvalidInput, JointSamples
from motionstack.dynamics import JointPath, path_dynamics
from motionstack.limits import JointDerivativeConstraint, JointTorqueConstraint, TcpConstraint


def test_torque_identity_matches_inverse_dynamics(ur5):
    """τ = a s̈ + b ṡ² + c equals RNEA at q̇ = q'ṡ, q̈ = q's̈ + q''ṡ² for random (ṡ, s̈)."""
    path = JointPath(waypoint_spline(1))
    s = np.linspace(0.0, 1.0, 37)
    pd = path_dynamics(ur5, path, s)
    rng = np.random.default_rng(2)
    sd, sdd = rng.uniform(0.0, 2.0, 37), rng.uniform(-3.0, 3.0, 37)
    q, dq, ddq, _ = path.derivatives(s)
    direct = ur5.inverse_dynamics(q, dq * sd[:, None], dq * sdd[:, None] + ddq * (sd ** 2)[:, None])
    np.testing.assert_allclose(pd.torque(sdd, sd), direct, rtol=1e-10, atol=1e-9)
    # a = M q' and c = g, from their own definitions
    M = ur5.mass_matrix(q)
    np.testing.assert_allclose(pd.a, np.einsum("nij,nj->ni", M, dq), rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(pd.c, ur5.gravity(q), rtol=1e-12, atol=1e-12)
    # b = M q'' + C(q, q') q'
    C = ur5.coriolis(q, dq)
    np.testing.assert_allclose(pd.b, np.einsum("nij,nj->ni", M, ddq) + np.einsum("nij,nj->ni", C, dq),
                               rtol=1e-9, atol=1e-8)


def test_torque_path_form_equals_path_dynamics(ur5):
    path = JointPath(waypoint_spline(3))
    s = np.linspace(0.0, 1.0, 11)
    form = JointTorqueConstraint(ur5, ur5.limits.torque).path_form(path.geometry(s))
    pd = path_dynamics(ur5, path, s)
    for name in ("a", "b", "c"):
        np.testing.assert_allclose(getattr(form, name), getattr(pd, name), rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(form.upper[0], ur5.limits.torque)


def test_kinematic_path_forms_reproduce_the_joint_derivatives(ur5):
    path = JointPath(waypoint_spline(4))
    s = np.linspace(0.0, 1.0, 9)
    geo = path.geometry(s, robot=ur5, tcp=True)
    sd, sdd, sddd = 1.3, -0.4, 2.0
    q, dq, ddq, dddq = geo.q, geo.dq, geo.ddq, geo.dddq
    qd, qdd = dq * sd, dq * sdd + ddq * sd ** 2
    vel = JointDerivativeConstraint("velocity", np.ones(6)).path_form(geo)
    np.testing.assert_allclose(vel.b * sd ** 2, qd ** 2, rtol=1e-12)
    assert vel.power == 2 and np.all(vel.a == 0.0)
    acc = JointDerivativeConstraint("acceleration", np.ones(6)).path_form(geo)
    np.testing.assert_allclose(acc.a * sdd + acc.b * sd ** 2 + acc.c, qdd, rtol=1e-12, atol=1e-12)
    jerk = JointDerivativeConstraint("jerk", np.ones(6)).path_form(geo)
    assert jerk.kind == "third-order"
    np.testing.assert_allclose(jerk.a * sddd + jerk.b * sd * sdd + jerk.c * sd ** 3,
                               dq * sddd + 3 * ddq * sd * sdd + dddq * sd ** 3, rtol=1e-12)
    tcp = TcpConstraint("TCP speed", 1.0).path_form(geo)
    v_tcp = np.einsum("nij,nj->ni", ur5.jacobian(q)[:, :3], qd)
    np.testing.assert_allclose(tcp.b[:, 0] * sd ** 2, np.sum(v_tcp ** 2, axis=1), rtol=1e-10)


def test_tcp_acceleration_has_no_linear_path_form():
    with pytest.raises(InvalidInput, match="no path form"):
        TcpConstraint("TCP acceleration", 1.0).path_form(object())


def test_path_dynamics_rejects_bad_grid(ur5):
    with pytest.raises(InvalidInput, match="range"):
        path_dynamics(ur5, waypoint_spline(0), [0.0, 2.0])
    with pytest.raises(InvalidInput, match="path"):
        path_dynamics(ur5, "not a path", [0.0])


def test_trajectory_and_ppoly_paths_agree():
    from motionstack.dynamics import identity_timing
    cs = waypoint_spline(5)
    traj = identity_timing(JointPath(cs))
    a, b = JointPath(cs), JointPath(traj)
    s = np.linspace(0, 1, 17)
    for x, y in zip(a.derivatives(s), b.derivatives(s), strict=True):
        np.testing.assert_allclose(x, y, rtol=1e-12, atol=1e-12)
    for nu, x in enumerate(a.derivatives(s)):
        np.testing.assert_allclose(x, cs(s, nu), rtol=1e-12, atol=1e-12)
    assert isinstance(traj.sample([0.1, 0.2]), JointSamples)
