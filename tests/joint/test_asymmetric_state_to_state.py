"""Jerk-limited point-to-point motion under asymmetric limits (issue 16), against Ruckig.

``JointLimits(velocity_min=…, velocity_max=…, acceleration_min=…, acceleration_max=…)``
plans law ``double_s`` with the signed bounds (Ruckig's ``min_velocity``/``min_acceleration``)
through the state-to-state planner, rest to rest included. Seeded random problems with
random per-joint asymmetric limits: durations equal Ruckig's to 1e-9 s (none refused that
Ruckig solves), the boundary states are reached, and each side of every limit holds at
every 1 ms sample and at the exact extrema. A hand-derived reference for one axis rest to
rest, and the batch durations equal the per-problem ones.
"""

from __future__ import annotations

import contextlib

import numpy as np
import pytest

from motionstack import JointLimits, LimitViolation, LimitWarning
from motionstack.joint import point_to_point, point_to_point_durations

ruckig = pytest.importorskip("ruckig")
from ruckig_reference import ruckig_duration  # noqa: E402 (after the skip)

DT_TOL = 1e-9  # s, duration agreement with Ruckig
LIMIT_RTOL = 1e-9  # limits held (relative)
STATE_TOL = 1e-12  # boundary states reached (rad, rad/s, rad/s²); measured worst 3e-13 (acceleration)


def random_limits(rng, dof):
    return JointLimits(velocity_max=rng.uniform(0.5, 3.0, dof), velocity_min=-rng.uniform(0.5, 3.0, dof),
                       acceleration_max=rng.uniform(1.0, 8.0, dof), acceleration_min=-rng.uniform(1.0, 8.0, dof),
                       jerk=rng.uniform(10.0, 80.0, dof))


def problems(kind, n, dof, seed):
    """(q0, q1, v0, a0, v1, a1, limits) with random asymmetric limits per problem."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        lim = random_limits(rng, dof)
        q0, q1 = rng.uniform(-3, 3, dof), rng.uniform(-3, 3, dof)
        z = np.zeros(dof)
        v0, a0, v1, a1 = z, z, z, z
        vlo, vhi, alo, ahi = lim.velocity_min, lim.velocity_max, lim.acceleration_min, lim.acceleration_max
        if kind in ("start", "state"):
            v0, a0 = rng.uniform(vlo, vhi), rng.uniform(alo, ahi)
        if kind == "state":
            v1, a1 = rng.uniform(vlo, vhi), rng.uniform(alo, ahi)
        if kind == "brake":  # beyond the limits on either side
            v0, a0 = rng.uniform(1.6 * vlo, 1.6 * vhi), rng.uniform(1.6 * alo, 1.6 * ahi)
        yield q0, q1, v0, a0, v1, a1, lim


def starts_outside(v0, a0, lim):
    """Ruckig's brake condition: the start state (or where its acceleration takes it) is outside."""
    v_stop = v0 + a0 * np.abs(a0) / (2 * lim.jerk)
    return bool(np.any((v0 > lim.velocity_max) | (v0 < lim.velocity_min) | (a0 > lim.acceleration_max)
                       | (a0 < lim.acceleration_min) | (v_stop > lim.velocity_max) | (v_stop < lim.velocity_min)))


def assert_within_signed_limits(m, lim):
    """Each side of each bound at every 1 ms sample and at the exact extrema."""
    smp = m.sample(np.arange(0.0, m.duration, 1e-3))
    assert np.all(np.abs(smp.qddd) <= lim.jerk * (1 + LIMIT_RTOL))
    for order, values, lo, hi in ((1, smp.qd, lim.velocity_min, lim.velocity_max),
                                  (2, smp.qdd, lim.acceleration_min, lim.acceleration_max)):
        assert np.all(values <= hi * (1 + LIMIT_RTOL) + 1e-12)
        assert np.all(values >= lo * (1 + LIMIT_RTOL) - 1e-12)
        ext = m.extrema(order)
        assert np.all(ext.high <= hi * (1 + LIMIT_RTOL) + 1e-12)
        assert np.all(ext.low >= lo * (1 + LIMIT_RTOL) - 1e-12)


@pytest.mark.parametrize("kind", ["rest", "start", "state", "brake"])
def test_durations_equal_ruckig_with_asymmetric_limits(kind):
    dof = 3
    solved = 0
    seed = {"rest": 21, "start": 22, "state": 23, "brake": 24}[kind]
    for q0, q1, v0, a0, v1, a1, lim in problems(kind, 60, dof, seed):
        ref = ruckig_duration(q0, q1, v0, a0, v1, a1, lim)
        if ref is None:
            with pytest.raises(LimitViolation):
                point_to_point(q0, q1, limits=lim, v0=v0, a0=a0, v1=v1, a1=a1)
            continue
        solved += 1
        m = point_to_point(q0, q1, limits=lim, v0=v0, a0=a0, v1=v1, a1=a1)
        assert m.duration == pytest.approx(ref, abs=DT_TOL)
        assert m.law == "double_s" and m.sync == "time"
        s = m.sample(np.array([0.0, m.duration]))
        np.testing.assert_allclose(s.q, [q0, q1], rtol=0, atol=STATE_TOL)
        np.testing.assert_allclose(s.qd, [v0, v1], rtol=0, atol=STATE_TOL)
        np.testing.assert_allclose(s.qdd, [a0, a1], rtol=0, atol=STATE_TOL)
        if not starts_outside(v0, a0, lim):
            assert_within_signed_limits(m, lim)
    assert solved >= 40


# --- a reference derived by hand ------------------------------------------------------

def _ramp_time(vp, a, j):
    """Time of the fastest jerk-limited change 0 → vp at zero end accelerations (rest to cruise)."""
    return vp / a + a / j if vp >= a * a / j else 2.0 * np.sqrt(vp / j)


def reference_duration(h, v_max, v_min, a_max, a_min, j):
    """One axis rest to rest: accelerate with the limit on the motion's side, cruise at the
    velocity limit on that side (if reached), decelerate with the other acceleration limit.

    Each ramp (trapezoidal or triangular acceleration) covers ``vp·T_ramp/2``; the peak
    velocity ``vp`` of a profile without cruise is found by bisection (the distance is
    increasing in ``vp``).
    """
    if h < 0:  # the mirror image: −h under the negated, swapped limits
        return reference_duration(-h, -v_min, -v_max, -a_min, -a_max, j)

    def dist(vp):
        return 0.5 * vp * (_ramp_time(vp, a_max, j) + _ramp_time(vp, -a_min, j))

    if dist(v_max) <= h:
        return _ramp_time(v_max, a_max, j) + _ramp_time(v_max, -a_min, j) + (h - dist(v_max)) / v_max
    lo, hi = 0.0, v_max
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if dist(mid) < h else (lo, mid)
    vp = 0.5 * (lo + hi)
    return _ramp_time(vp, a_max, j) + _ramp_time(vp, -a_min, j)


@pytest.mark.parametrize("h", [3.0, -3.0, 0.4, -0.4, 0.02, -0.02])
def test_single_axis_rest_to_rest_equals_the_hand_derived_duration(h):
    # cruise (|h| = 3), trapezoidal accelerations without cruise (0.4), triangular ones (0.02)
    lim = JointLimits(velocity_min=[-0.8], velocity_max=[2.0], acceleration_min=[-6.0], acceleration_max=[1.5],
                      jerk=[40.0])
    m = point_to_point([0.0], [h], limits=lim)
    ref = reference_duration(h, 2.0, -0.8, 1.5, -6.0, 40.0)
    assert m.duration == pytest.approx(ref, rel=1e-12, abs=1e-12)
    assert m.duration == pytest.approx(ruckig_duration([0.0], [h], [0.0], [0.0], [0.0], [0.0], lim), abs=DT_TOL)
    assert_within_signed_limits(m, lim)
    symmetric = point_to_point([0.0], [h], limits=JointLimits(velocity=lim.velocity, acceleration=lim.acceleration,
                                                                jerk=lim.jerk))
    assert m.duration < symmetric.duration  # the wider side is used, not only the conservative bound


def test_the_hand_derived_reference_is_right_for_symmetric_limits():
    """Cross-check of the reference itself: symmetric limits go through the rest-to-rest path."""
    lim = JointLimits(velocity=[2.0], acceleration=[5.0], jerk=[50.0])
    for h in (3.0, 0.4, 0.02, -1.0):
        ref = reference_duration(h, 2.0, -2.0, 5.0, -5.0, 50.0)
        assert point_to_point([0.0], [h], limits=lim).duration == pytest.approx(ref, rel=1e-12)


# --- batch, other laws, boundary checks ----------------------------------------------------

@pytest.mark.parametrize("kind", ["rest", "state", "brake"])
def test_batch_durations_equal_per_problem_durations(kind):
    dof, n = 5, 40
    lim = random_limits(np.random.default_rng(41), dof)
    rng = np.random.default_rng(42)
    q0, q1 = rng.uniform(-3, 3, (n, dof)), rng.uniform(-3, 3, (n, dof))
    z = np.zeros((n, dof))
    v0, a0, v1, a1 = z, z, z, z
    if kind == "state":
        v0, v1 = (rng.uniform(lim.velocity_min, lim.velocity_max, (n, dof)) for _ in range(2))
        a0, a1 = (rng.uniform(lim.acceleration_min, lim.acceleration_max, (n, dof)) for _ in range(2))
    if kind == "brake":
        v0 = rng.uniform(1.5 * lim.velocity_min, 1.5 * lim.velocity_max, (n, dof))
    ref = np.array([ruckig_duration(q0[i], q1[i], v0[i], a0[i], v1[i], a1[i], lim) or np.nan for i in range(n)])
    ok = np.isfinite(ref)  # some random target states are unreachable (Ruckig refuses them too)
    assert ok.sum() >= n // 2
    q0, q1, v0, a0, v1, a1, ref = (x[ok] for x in (q0, q1, v0, a0, v1, a1, ref))
    kw = {} if kind == "rest" else dict(v0=v0, a0=a0, v1=v1, a1=a1)
    batch = point_to_point_durations(q0, q1, limits=lim, **kw)
    single = np.array([point_to_point(q0[i], q1[i], limits=lim, v0=v0[i], a0=a0[i], v1=v1[i], a1=a1[i]).duration
                       for i in range(q0.shape[0])])
    np.testing.assert_allclose(batch, single, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(batch, ref, rtol=0, atol=DT_TOL)


@pytest.mark.parametrize("law", ["trapezoidal", "quintic", "cycloidal"])
def test_other_laws_plan_with_the_conservative_symmetric_bounds(law):
    lim = JointLimits(velocity_min=[-1.0, -2.0], velocity_max=[2.0, 2.0], acceleration_min=[-3.0, -3.0],
                      acceleration_max=[6.0, 2.0], jerk=[60.0, 60.0])
    conservative = JointLimits(velocity=[1.0, 2.0], acceleration=[3.0, 2.0], jerk=[60.0, 60.0])
    assert lim.velocity.tolist() == [1.0, 2.0] and lim.acceleration.tolist() == [3.0, 2.0]
    with pytest.warns(LimitWarning) if law == "trapezoidal" else contextlib.nullcontext():
        m = point_to_point([0.0, 0.0], [2.0, -1.0], limits=lim, law=law)
        ref = point_to_point([0.0, 0.0], [2.0, -1.0], limits=conservative, law=law)
    assert m.duration == pytest.approx(ref.duration, rel=1e-14)
    batch = point_to_point_durations([[0.0, 0.0]], [[2.0, -1.0]], limits=lim, law=law)
    assert batch[0] == pytest.approx(m.duration, rel=1e-12)


def test_boundary_states_are_checked_against_each_side():
    lim = JointLimits(velocity_min=[-3.0, -1.0], velocity_max=[3.0, 2.0], acceleration_min=[-5.0, -5.0],
                      acceleration_max=[5.0, 1.0], jerk=[50.0, 50.0])
    m = point_to_point([0.0, 0.0], [1.0, 1.0], limits=lim, v1=[0.0, 1.5])  # 1.5 > the symmetric 1.0: fine
    np.testing.assert_allclose(m.sample(np.array([m.duration])).qd[0], [0.0, 1.5], atol=STATE_TOL)
    with pytest.raises(LimitViolation, match=r"`v1` of joint 2 = -1.5 rad/s is below `velocity_min` = -1.0 rad/s"):
        point_to_point([0.0, 0.0], [1.0, 1.0], limits=lim, v1=[0.0, -1.5])
    with pytest.raises(LimitViolation, match=r"`a1` of joint 2 = 2.0 rad/s² is above `acceleration_max` = 1.0"):
        point_to_point([0.0, 0.0], [1.0, 1.0], limits=lim, a1=[0.0, 2.0])
    with pytest.raises(LimitViolation, match=r"problem 1: `v1` of joint 2 = -1.5 is below its minimum -1.0"):
        point_to_point_durations([[0.0, 0.0]], [[1.0, 1.0]], limits=lim, v1=[[0.0, -1.5]])
    # a law planned with the symmetric bounds checks boundary velocities against them
    with pytest.raises(LimitViolation, match=r"`v0` of joint 2 = 1.5 exceeds the symmetric \(min\(max, −min\)\) "
                                             r"velocity limit 1.0"):
        point_to_point([0.0, 0.0], [1.0, 1.0], limits=lim, v0=[0.0, 1.5], law="trapezoidal")


def test_a_given_duration_with_asymmetric_limits():
    lim = JointLimits(velocity_min=[-1.0, -2.0], velocity_max=[2.0, 1.0], acceleration_min=[-3.0, -3.0],
                      acceleration_max=[6.0, 2.0], jerk=[60.0, 60.0])
    fastest = point_to_point([0.0, 0.0], [2.0, -1.0], limits=lim)
    slower = point_to_point([0.0, 0.0], [2.0, -1.0], limits=lim, duration=fastest.duration * 1.5)
    assert slower.duration == pytest.approx(fastest.duration * 1.5, rel=1e-12) and slower.binding is None
    assert_within_signed_limits(slower, lim)
    np.testing.assert_allclose(slower.sample(np.array([slower.duration])).q[0], [2.0, -1.0], atol=STATE_TOL)
    with pytest.raises(LimitViolation, match="shorter than"):
        point_to_point([0.0, 0.0], [2.0, -1.0], limits=lim, duration=fastest.duration * 0.9)
