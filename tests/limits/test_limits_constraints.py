"""The constraint layer: ratios to limits, first violation, uniform time scales."""

from types import SimpleNamespace

import numpy as np
import pytest

from motionstack import InvalidInput, JointLimits, JointSamples, LimitViolation
from motionstack.limits import (
    CartesianLimits,
    JointDerivativeConstraint,
    JointPositionConstraint,
    JointTorqueConstraint,
    TcpConstraint,
    UserConstraint,
    evaluate,
    joint_constraints,
    tcp_constraints,
    uniform_torque_scale,
    verify,
)
from motionstack.timing import PiecewisePolynomial

RTOL = 1e-12


def _stretched(pp: PiecewisePolynomial, k: float) -> PiecewisePolynomial:
    """``q(t / k)``: the same path over ``k`` times the duration (coefficients in ascending powers)."""
    c = pp.coeffs / k ** np.arange(pp.coeffs.shape[2])
    return PiecewisePolynomial(pp.breaks * k, c)


def _quintic() -> PiecewisePolynomial:
    # q(t) = 10t³ − 15t⁴ + 6t⁵ for two joints with amplitudes 1 and −2 over 1 s
    c = np.zeros((2, 1, 6))
    c[:, 0, 3:] = np.outer([1.0, -2.0], [10.0, -15.0, 6.0])
    return PiecewisePolynomial(np.array([[0.0, 1.0], [0.0, 1.0]]), c)


@pytest.mark.parametrize(("quantity", "order"), [("velocity", 1), ("acceleration", 2), ("jerk", 3)])
def test_uniform_scale_brings_the_peak_exactly_to_the_limit(quantity, order):
    """Velocity ratio r needs k = r, acceleration k = √r, jerk k = ∛r."""
    pp = _quintic()
    t = np.linspace(0.0, 1.0, 20001)
    peak = np.max(np.abs(getattr(pp.sample(t), {1: "qd", 2: "qdd", 3: "qddd"}[order])), axis=0)
    limit = peak / np.array([3.0, 1.5])          # joint 1 over by 3×, joint 2 by 1.5×
    c = JointDerivativeConstraint(quantity, limit)
    ev = c.evaluate(pp.sample(t))
    assert ev.worst == pytest.approx(3.0, rel=1e-9)
    assert ev.time_scale == pytest.approx(3.0 ** (1.0 / order), rel=1e-9)
    after = c.evaluate(_stretched(pp, ev.time_scale).sample(t * ev.time_scale))
    assert after.worst == pytest.approx(1.0, rel=1e-9)


def test_first_violation_is_the_earliest_and_joints_count_from_one():
    t = np.array([0.0, 0.1, 0.2])
    qd = np.array([[0.0, 0.0], [0.0, 1.2], [1.9, 0.0]])
    z = np.zeros_like(qd)
    report = evaluate(joint_constraints(JointLimits(velocity=[1.0, 1.0])), JointSamples(t, z, qd, z, z))
    v = report.first_violation()
    assert (v.joint, v.time, v.value, v.limit) == (2, 0.1, 1.2, 1.0)
    assert report.time_scale == pytest.approx(1.9)
    # one violation per constraint: the velocity constraint names its earliest joint
    with pytest.raises(LimitViolation, match=r"^move: joint 2 velocity 1.2 exceeds its limit 1 at t = 0.1 s$"):
        verify(joint_constraints(JointLimits(velocity=[1.0, 1.0])), JointSamples(t, z, qd, z, z), what="move")


def test_units_appear_in_messages_when_known():
    t = np.array([0.0])
    qd = np.array([[0.0, 0.3]])
    z = np.zeros_like(qd)
    cons = joint_constraints(JointLimits(velocity=[1.0, 0.25]), units=("rad", "m"))
    v = evaluate(cons, JointSamples(t, z, qd, z, z)).first_violation()
    assert v.describe() == "joint 2 velocity 0.3 m/s exceeds its limit 0.25 m/s at t = 0 s"


def test_position_ratio_and_exact_extrema():
    c = JointPositionConstraint([-1.0, 0.0], [1.0, 3.0])
    t = np.array([0.0, 1.0])
    q = np.array([[0.0, 1.0], [1.5, 2.0]])
    z = np.zeros_like(q)
    ev = c.evaluate(JointSamples(t, q, z, z, z))
    np.testing.assert_allclose(ev.peak_fraction, [1.25, 2.0 / 3.0], rtol=RTOL)  # 1 + 0.5/2 outside; 1 − 1/3 inside
    assert ev.time_scale == np.inf                                 # a stretch cannot move the path
    v = c.violation_of_extrema(np.array([-1.2, 0.5]), np.array([0.5, 2.0]), t_low=np.array([0.3, 0.0]),
                               t_high=np.array([0.0, 0.0]))
    assert v.describe() == "joint 1 position -1.2 is below its minimum -1 at t = 0.3 s"
    assert c.violation_of_extrema(np.array([-1.0, 0.0]), np.array([1.0, 3.0]), t_low=np.zeros(2), t_high=np.zeros(2)) is None


def test_peaks_without_times():
    c = JointDerivativeConstraint("acceleration", [2.0, 2.0])
    v = c.violation_of_peaks([1.0, 2.5])
    assert v.describe() == "joint 2 acceleration 2.5 exceeds its limit 2"
    assert c.violation_of_peaks([2.0, 2.0]) is None


def test_torque_scale_without_gravity_is_the_square_root_rule():
    """REFERENCE §3: without gravity k² = max(1, max |τᵢ|/Uᵢ)."""
    tau = np.array([[4.0, -1.0], [-9.0, 2.0]])
    U = np.array([2.0, 4.0])
    assert uniform_torque_scale(tau, np.zeros_like(tau), U) == pytest.approx(np.sqrt(4.5), rel=RTOL)
    assert uniform_torque_scale(tau / 10, np.zeros_like(tau), U) == 1.0


def test_torque_scale_with_gravity_touches_the_limit():
    """With gravity the smallest k gives |g + (τ − g)/k²| ≤ U with one torque on its limit."""
    rng = np.random.default_rng(3)
    g = rng.uniform(-1.5, 1.5, (50, 3))
    tau = g + rng.uniform(-8.0, 8.0, (50, 3))
    U = np.array([2.0, 3.0, 2.5])
    k = uniform_torque_scale(tau, g, U)
    scaled = g + (tau - g) / k**2
    assert k > 1.0
    assert np.max(np.abs(scaled) / U) == pytest.approx(1.0, rel=1e-12)
    assert np.max(np.abs(g + (tau - g) / (0.999 * k) ** 2) / U) > 1.0
    # gravity alone above the limit: no stretch helps
    assert uniform_torque_scale(np.array([[3.0]]), np.array([[2.5]]), np.array([2.0])) == np.inf


def test_torque_constraint_uses_the_dynamic_model():
    class PointMass:  # τ = m q̈ + m g, one prismatic joint
        def inverse_dynamics(self, q, qd, qdd):
            return 2.0 * np.asarray(qdd) + 2.0 * 9.81

        def gravity(self, q):
            return np.full(np.shape(q), 2.0 * 9.81)

    t = np.array([0.0, 0.5])
    qdd = np.array([[10.0], [-10.0]])
    z = np.zeros_like(qdd)
    c = JointTorqueConstraint(PointMass(), [30.0])
    ev = c.evaluate(JointSamples(t, z, z, qdd, z))
    np.testing.assert_allclose(ev.values[:, 0], [39.62, -0.38])
    # 19.62 + 20/k² = 30 → k² = 20/10.38
    assert ev.time_scale == pytest.approx(np.sqrt(20.0 / 10.38), rel=1e-12)
    assert ev.violation().describe() == "joint 1 torque 39.62 N·m exceeds its limit 30 N·m at t = 0 s"


def test_tcp_constraints_on_pose_samples():
    lim = CartesianLimits(linear_velocity=0.5, linear_acceleration=2.0, angular_velocity=1.0, angular_acceleration=4.0)
    ps = SimpleNamespace(
        t=np.array([0.0, 1.0]),
        velocity=np.array([[0.3, 0.4, 0.0], [0.0, 0.0, 0.1]]),
        acceleration=np.array([[0.0, 0.0, 8.0], [0.0, 0.0, 0.0]]),
        angular_velocity=np.zeros((2, 3)),
        angular_acceleration=np.zeros((2, 3)),
    )
    report = evaluate(tcp_constraints(lim), ps)
    assert report.time_scale == pytest.approx(2.0)      # acceleration ratio 4 → √4
    v = report.first_violation()
    assert v.joint is None and v.describe() == "TCP acceleration 8 m/s² exceeds its limit 2 m/s² at t = 0 s"


def test_user_constraint():
    c = UserConstraint("tool height", lambda s: 1.0 - s.q[:, :1], 0.5, order=None, per_joint=False, unit="m")
    t = np.array([0.0, 1.0])
    q = np.array([[0.8], [0.2]])
    z = np.zeros_like(q)
    v = c.evaluate(JointSamples(t, q, z, z, z)).violation()
    assert v.describe() == "tool height 0.8 m exceeds its limit 0.5 m at t = 1 s"
    with pytest.raises(InvalidInput, match="must be callable"):
        UserConstraint("x", 3.0, 1.0)
    with pytest.raises(InvalidInput, match="`order` must be a positive integer"):
        UserConstraint("x", lambda s: s.q, 1.0, order=0)
    bad = UserConstraint("x", lambda s: np.full((1, 1), np.nan), 1.0)
    with pytest.raises(InvalidInput, match="returned NaN"):
        bad.evaluate(JointSamples(np.zeros(1), np.zeros((1, 1)), np.zeros((1, 1)), np.zeros((1, 1)), np.zeros((1, 1))))


def test_bad_constraint_input():
    with pytest.raises(InvalidInput, match="`quantity` must be one of"):
        JointDerivativeConstraint("speed", [1.0])
    with pytest.raises(InvalidInput, match="finite and > 0"):
        JointDerivativeConstraint("velocity", [0.0])
    with pytest.raises(InvalidInput, match="unknown quantity 'snap'"):
        joint_constraints(JointLimits(velocity=[1.0]), quantities=("snap",))
    with pytest.raises(InvalidInput, match="`quantity` must be one of"):
        TcpConstraint("TCP jerk", 1.0)
    with pytest.raises(InvalidInput, match="needs `position_min` or `position_max`"):
        JointPositionConstraint(None, None)
