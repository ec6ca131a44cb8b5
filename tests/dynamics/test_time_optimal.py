"""time_optimal: limits held at dense samples, toppra's durations, convergence, infeasibility."""

import numpy as np
import pytest
from dyn_paths import UR5_A, UR5_V, waypoint_spline
from scipy.interpolate import CubicSpline

from motionstack import InvalidInput, JointLimits, LimitViolation, Trajectory
from motionstack.dynamics import scale_uniform, time_optimal
from motionstack.dynamics.path import JointPath
from motionstack.dynamics.retimed import identity_timing
from motionstack.limits import (
    JointDerivativeConstraint,
    JointTorqueConstraint,
    TcpConstraint,
    evaluate,
    joint_constraints,
)

DENSE_RTOL = 1e-6


def _toppra_duration(cs, vlim, alim, N, torque=None):
    ta = pytest.importorskip("toppra")
    import toppra.algorithm as algo
    import toppra.constraint as constraint
    ta.setup_logging("WARNING")
    path = ta.SplineInterpolator(cs.x, cs(cs.x))
    cons = [constraint.JointVelocityConstraint(np.c_[-vlim, vlim])]
    if alim is not None:
        cons.append(constraint.JointAccelerationConstraint(np.c_[-alim, alim]))
    if torque is not None:
        inv_dyn, lim = torque
        cons.append(constraint.JointTorqueConstraint(inv_dyn, np.c_[-lim, lim], np.zeros(len(lim))))
    inst = algo.TOPPRA(cons, path, gridpoints=np.linspace(0, 1, N + 1), parametrizer="ParametrizeConstAccel")
    return inst.compute_trajectory().duration


def _dense_worst(res, constraints):
    t = np.linspace(0.0, res.duration, int(res.duration / 2e-4) + 2)
    return evaluate(constraints, res.trajectory.sample(t)).worst


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_velocity_acceleration_against_toppra(seed):
    cs = waypoint_spline(seed)
    lim = JointLimits(velocity=UR5_V, acceleration=UR5_A)
    res = time_optimal(cs, lim, grid=1000)
    theirs = _toppra_duration(cs, UR5_V, UR5_A, 1000)
    assert abs(res.duration / theirs - 1.0) < 1e-3
    assert _dense_worst(res, joint_constraints(lim)) <= 1.0 + DENSE_RTOL
    assert res.report.violations() == []
    spans = res.binding_spans                      # contiguous runs covering the whole path, in order
    assert spans[0].s0 == 0.0 and spans[-1].s1 == 1.0
    assert all(a.s1 == b.s0 for a, b in zip(spans, spans[1:], strict=False))
    assert all(a.binding.label != b.binding.label for a, b in zip(spans, spans[1:], strict=False))
    fractions = np.array([sp.binding.fraction for sp in spans])
    assert np.all(fractions <= 1.0 + 1e-6)
    assert np.all(fractions > 0.99)                # something binds on every run: it is time-optimal
    assert all(sp.binding.quantity in ("velocity", "acceleration") and 1 <= sp.binding.joint <= 6 for sp in spans)
    assert res.report.binding.fraction == pytest.approx(1.0, abs=1e-6)
    assert res.warnings == ()


def test_torque_against_toppra(ur5):
    pin = pytest.importorskip("pinocchio")
    cs = waypoint_spline(7)
    model = ur5.pinocchio_model
    data = model.createData()

    def inv_dyn(q, v, a):
        return pin.rnea(model, data, np.asarray(q, float), np.asarray(v, float), np.asarray(a, float))

    U = ur5.limits.torque * 0.45
    lim = JointLimits(velocity=UR5_V, torque=U)
    res = time_optimal(cs, lim, robot=ur5, grid=1000)
    theirs = _toppra_duration(cs, UR5_V, None, 1000, torque=(inv_dyn, U))
    assert abs(res.duration / theirs - 1.0) < 1e-3
    cons = (JointDerivativeConstraint("velocity", UR5_V), JointTorqueConstraint(ur5, U))
    assert _dense_worst(res, cons) <= 1.0 + DENSE_RTOL
    assert any(sp.binding.quantity == "torque" for sp in res.binding_spans)


def test_the_result_is_its_trajectory():
    """A timed result samples like a trajectory (the contract's results rule) and is frozen."""
    cs = waypoint_spline(3)
    res = time_optimal(cs, JointLimits(velocity=UR5_V, acceleration=UR5_A), grid=200)
    assert isinstance(res, Trajectory) and res.dof == 6 and res.duration == res.trajectory.duration
    t = np.linspace(0.0, res.duration, 57)
    ours, theirs = res.sample(t), res.trajectory.sample(t)
    for name in ("q", "qd", "qdd", "qddd"):
        np.testing.assert_array_equal(getattr(ours, name), getattr(theirs, name))
    with pytest.raises(AttributeError):
        res.repairs = 0
    assert isinstance(res.binding_spans, tuple) and isinstance(res.warnings, tuple)


def test_duration_converges_with_the_grid():
    cs = waypoint_spline(11)
    lim = JointLimits(velocity=UR5_V, acceleration=UR5_A)
    d = [time_optimal(cs, lim, grid=n).duration for n in (125, 250, 500, 1000)]
    gaps = np.abs(np.diff(d))
    assert np.all(gaps[1:] < gaps[:-1])          # successive refinements change less and less
    assert abs(d[-1] / d[-2] - 1.0) < 1e-3


def test_nonzero_end_speeds():
    cs = waypoint_spline(12)
    lim = JointLimits(velocity=UR5_V, acceleration=UR5_A)
    res = time_optimal(cs, lim, grid=400, sd0=0.05, sd1=0.1)
    assert res.sd[0] == pytest.approx(0.05, rel=1e-9) and res.sd[-1] == pytest.approx(0.1, rel=1e-9)
    smp = res.trajectory.sample([0.0, res.duration])
    np.testing.assert_allclose(smp.qd[0], cs(0.0, 1) * 0.05, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(smp.qd[1], cs(1.0, 1) * 0.1, rtol=1e-9, atol=1e-12)
    assert _dense_worst(res, joint_constraints(lim)) <= 1.0 + DENSE_RTOL
    with pytest.raises(LimitViolation, match="sd0"):
        time_optimal(cs, lim, grid=200, sd0=50.0)


def test_tcp_speed_constraint(ur5):
    cs = waypoint_spline(13, scale=0.3)
    cons = [JointDerivativeConstraint("velocity", UR5_V), JointDerivativeConstraint("acceleration", UR5_A),
            TcpConstraint("TCP speed", 0.25)]
    res = time_optimal(cs, cons, robot=ur5, grid=500)
    t = np.linspace(0.0, res.duration, 4001)
    smp = res.trajectory.sample(t)
    v = np.einsum("nij,nj->ni", ur5.jacobian(smp.q)[:, :3], smp.qd)
    assert np.linalg.norm(v, axis=1).max() <= 0.25 * (1 + DENSE_RTOL)
    assert "TCP speed" in {sp.binding.label for sp in res.binding_spans}


def test_uniform_scaling_never_beats_time_optimal(ur5):
    """The uniformly stretched trajectory is one admissible timing of the same path."""
    for seed in (20, 21):
        cs = waypoint_spline(seed, scale=0.4)
        traj = identity_timing(JointPath(cs))            # the path timed with t = s (1 s)
        U = ur5.limits.torque * 0.45
        uni = scale_uniform(ur5, traj, torque=U)
        opt = time_optimal(cs, [JointTorqueConstraint(ur5, U)], robot=ur5, grid=1000)
        assert opt.duration <= uni.duration * (1 + 1e-6)


def test_gravity_above_the_limit_is_located(ur5):
    q = np.zeros(6)
    q[1] = -np.pi / 2 + 1.2                       # shoulder: the arm stretches out horizontally
    cs = CubicSpline([0.0, 1.0], np.vstack([q - 0.3, q + 0.3]))
    g = np.abs(ur5.gravity(q))
    U = np.maximum(g * 0.8, 1.0)                  # joint 2 cannot even hold the arm
    with pytest.raises(LimitViolation, match=r"s = .*gravity torque of joint 2.*torque limit"):
        time_optimal(cs, JointLimits(velocity=UR5_V, torque=U), robot=ur5, grid=200)


def test_bad_arguments(ur5):
    cs = waypoint_spline(0)
    lim = JointLimits(velocity=UR5_V, acceleration=UR5_A)
    with pytest.raises(InvalidInput, match="grid"):
        time_optimal(cs, lim, grid=1)
    with pytest.raises(InvalidInput, match="sd1"):
        time_optimal(cs, lim, sd1=-1.0)
    with pytest.raises(InvalidInput, match=r"`verify_period` must be in \(0, 0.1\] s"):
        time_optimal(cs, lim, verify_period=0.5)
    with pytest.raises(InvalidInput, match="robot"):
        time_optimal(cs, JointLimits(velocity=UR5_V, torque=np.ones(6)))
    with pytest.raises(InvalidInput, match="jerk limit alone"):
        time_optimal(cs, [JointDerivativeConstraint("jerk", np.ones(6))])
    with pytest.raises(InvalidInput, match="joints"):
        time_optimal(cs, [JointDerivativeConstraint("velocity", np.ones(3))])
    with pytest.raises(InvalidInput, match="path"):
        time_optimal([1, 2, 3], lim)


def test_torque_speed_curve(ur5):
    """The falling part of the curve binds: slower than the flat torque limit, exact curve held densely."""
    from motionstack.dynamics import TorqueSpeedCurve

    cs = waypoint_spline(7)
    U = ur5.limits.torque * 0.45
    curve = TorqueSpeedCurve(ur5, U, knee_speed=np.full(6, 0.8), max_speed=np.full(6, 3.2))
    base = [JointDerivativeConstraint("velocity", UR5_V), JointDerivativeConstraint("acceleration", UR5_A)]
    flat = time_optimal(cs, [*base, JointTorqueConstraint(ur5, U)], robot=ur5, grid=500)
    res = time_optimal(cs, [*base, curve], robot=ur5, grid=500)
    assert res.duration > flat.duration
    t = np.linspace(0.0, res.duration, int(res.duration / 2e-4) + 2)
    ev = curve.evaluate(res.trajectory.sample(t))
    assert ev.worst <= 1.0 + DENSE_RTOL
    assert ev.worst > 0.999                                  # it binds
    assert any("speed-dependent torque" in sp.binding.quantity for sp in res.binding_spans)
    smp = res.trajectory.sample(t)
    assert np.abs(smp.qd).max() <= 3.2
