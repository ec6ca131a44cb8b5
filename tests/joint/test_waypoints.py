"""Jerk-limited motion through waypoints (issue 16): exact passes, limits, continuity, near-optimality."""

from __future__ import annotations

import numpy as np
import pytest

from motionstack import InvalidInput, JointLimits, LimitViolation
from motionstack.joint import point_to_point, through_waypoints, waypoint_lower_bound
from motionstack.joint.pass_states import PassStateSpace, optimise_pass_states, total_durations

PASS_ATOL = 1e-12  # rad, rad/s, rad/s²: state at a waypoint
LIMIT_RTOL = 1e-9  # relative slack on every limit
GAP_TO_REFERENCE = 0.01  # ours may be this much (relative) above the best of the expensive search
DT = 1e-3  # s, sampling step

LIM3 = JointLimits(velocity=[2.0, 1.5, 3.0], acceleration=[5.0, 4.0, 8.0], jerk=[50.0, 30.0, 80.0],
                   position_min=[-3.0] * 3, position_max=[3.0] * 3)
Q0 = np.array([0.0, 0.5, -1.0])
WPS = np.array([[0.8, 0.9, -0.2], [1.5, 0.2, 0.6], [1.2, -0.4, 1.4]])
Q1 = np.array([2.0, -1.0, 1.0])


@pytest.fixture(scope="module")
def free_motion():
    return through_waypoints(Q0, WPS, Q1, limits=LIM3)


def _left_states(m, times):
    """Position, velocity, acceleration just before ``times`` (from the pieces ending there)."""
    pp = m.trajectory
    b, c = pp.breaks, pp.coeffs
    out = np.empty((3, len(times), m.dof))
    for k in range(m.dof):
        for n, t in enumerate(times):
            p = int(np.searchsorted(b[k], t, side="left")) - 1
            while b[k, p + 1] - b[k, p] == 0.0 and p > 0:  # zero-length pieces: the last real one
                p -= 1
            dt = t - b[k, p]
            cc = c[k, p]
            out[0, n, k] = cc[0] + dt * (cc[1] + dt * (cc[2] + dt * cc[3]))
            out[1, n, k] = cc[1] + dt * (2 * cc[2] + 3 * dt * cc[3])
            out[2, n, k] = 2 * cc[2] + 6 * dt * cc[3]
    return out


def _random_problem(rng, dof, w, family="random"):
    lim = JointLimits(velocity=rng.uniform(1.0, 3.0, dof), acceleration=rng.uniform(3.0, 10.0, dof),
                      jerk=rng.uniform(20.0, 100.0, dof))
    if family == "random":
        pts = rng.uniform(-1.5, 1.5, (w + 2, dof))
    else:
        s = np.linspace(0.0, 1.0, w + 2)[:, None]
        pts = rng.uniform(0.3, 1.5, dof) * np.sin(2 * np.pi * rng.uniform(0.2, 0.9, dof) * s
                                                   + rng.uniform(0, 2 * np.pi, dof))
    return pts, lim


def test_passes_every_waypoint_exactly(free_motion):
    m = free_motion
    s = m.sample(m.waypoint_times)
    np.testing.assert_allclose(s.q, WPS, atol=PASS_ATOL, rtol=0)
    np.testing.assert_allclose(s.qd, m.pass_velocities, atol=PASS_ATOL, rtol=0)
    np.testing.assert_allclose(s.qdd, m.pass_accelerations, atol=PASS_ATOL, rtol=0)
    end = m.sample(m.duration)
    np.testing.assert_allclose(end.q[0], Q1, atol=PASS_ATOL, rtol=0)
    np.testing.assert_allclose(end.qd[0], 0.0, atol=PASS_ATOL)
    assert np.all(np.diff(m.waypoint_times) > 0) and m.waypoint_times[-1] < m.duration
    np.testing.assert_allclose(np.cumsum(m.segment_durations)[-1], m.duration, rtol=1e-14)


def test_continuous_at_waypoints(free_motion):
    m = free_motion
    left = _left_states(m, m.waypoint_times)
    np.testing.assert_allclose(left[0], WPS, atol=PASS_ATOL, rtol=0)
    np.testing.assert_allclose(left[1], m.pass_velocities, atol=1e-10, rtol=0)
    np.testing.assert_allclose(left[2], m.pass_accelerations, atol=1e-9, rtol=0)


def test_limits_held_at_every_sample_and_exactly(free_motion):
    m = free_motion
    s = m.sample(np.arange(0.0, m.duration, DT))
    for name, x in (("velocity", s.qd), ("acceleration", s.qdd), ("jerk", s.qddd)):
        assert np.all(np.abs(x) <= getattr(LIM3, name) * (1 + LIMIT_RTOL)), name
    peak = m.peak
    for name in ("velocity", "acceleration", "jerk"):
        assert np.all(peak[name] <= getattr(LIM3, name) * (1 + LIMIT_RTOL)), name
    e = m.extrema(0)
    assert np.all(e.low >= LIM3.position_min - 1e-12) and np.all(e.high <= LIM3.position_max + 1e-12)
    assert np.all(s.q >= LIM3.position_min - 1e-12) and np.all(s.q <= LIM3.position_max + 1e-12)
    assert np.any(peak["velocity"] >= LIM3.velocity * (1 - 1e-6)), "a time-optimal motion reaches a limit"


def test_given_pass_velocities_are_kept():
    vel = np.array([[0.5, np.nan, 0.0], [np.nan, -0.3, 1.0], [0.0, 0.0, np.nan]])
    m = through_waypoints(Q0, WPS, Q1, limits=LIM3, pass_velocities=vel)
    given = ~np.isnan(vel)
    np.testing.assert_array_equal(m.pass_velocities[given], vel[given])
    np.testing.assert_allclose(m.sample(m.waypoint_times).qd[given], vel[given], atol=PASS_ATOL, rtol=0)


def test_free_never_slower_than_stopping_or_given_zero_velocity(free_motion):
    z = np.zeros_like(WPS)
    stop = through_waypoints(Q0, WPS, Q1, limits=LIM3, pass_velocities=z, pass_accelerations=z)
    zero_v = through_waypoints(Q0, WPS, Q1, limits=LIM3, pass_velocities=z)
    assert free_motion.duration <= zero_v.duration * (1 + 1e-12) <= stop.duration * (1 + 1e-12)
    assert free_motion.duration < 0.9 * stop.duration
    # stopping at every waypoint is the sum of rest-to-rest point-to-point motions
    pts = np.concatenate([Q0[None], WPS, Q1[None]])
    legs = sum(point_to_point(pts[i], pts[i + 1], limits=LIM3).duration for i in range(len(pts) - 1))
    assert stop.duration == pytest.approx(legs, rel=1e-12)
    np.testing.assert_array_equal(stop.pass_velocities, 0.0)


def test_no_waypoints_equals_point_to_point():
    v0, v1 = np.array([0.3, -0.2, 0.0]), np.array([0.0, 0.5, -0.4])
    for kw in ({}, {"v0": v0, "v1": v1, "a1": [0.0, 1.0, 0.0]}):
        ref = point_to_point(Q0, Q1, limits=LIM3, **kw)
        m = point_to_point(Q0, Q1, limits=LIM3, waypoints=np.zeros((0, 3)), **kw)
        assert m.duration == pytest.approx(ref.duration, rel=1e-12)
        assert m.waypoint_times.shape == (0,)
        t = np.linspace(0.0, m.duration, 50)
        if kw:  # both are the same state-to-state plan
            np.testing.assert_allclose(m.sample(t).q, ref.sample(t).q, atol=1e-12)
        np.testing.assert_allclose(m.sample(m.duration).q[0], Q1, atol=PASS_ATOL)


def test_point_to_point_hook_returns_the_same_motion(free_motion):
    m = point_to_point(Q0, Q1, limits=LIM3, waypoints=WPS)
    assert m.duration == pytest.approx(free_motion.duration, rel=1e-12)
    np.testing.assert_allclose(m.waypoint_times, free_motion.waypoint_times, rtol=1e-12)


def test_zero_pass_accelerations_cost_time():
    """Free pass accelerations are never slower than zero ones (and usually faster)."""
    rng = np.random.default_rng(3)
    pts, lim = _random_problem(rng, 3, 4, family="path")
    zero = through_waypoints(pts[0], pts[1:-1], pts[-1], limits=lim, pass_accelerations=np.zeros((4, 3)))
    free = through_waypoints(pts[0], pts[1:-1], pts[-1], limits=lim)
    np.testing.assert_array_equal(zero.pass_accelerations, 0.0)
    assert free.duration <= zero.duration * (1 + 1e-12)


def test_lower_bound_holds_and_reference_search_within_gap():
    """Against a much more expensive search: random-restart local searches from 12 random
    pass states on the exact objective; and the valid lower bound is never exceeded."""
    rng = np.random.default_rng(16)
    for family in ("random", "path"):
        for _ in range(2):
            pts, lim = _random_problem(rng, 3, 3, family)
            w = pts.shape[0] - 2
            z = np.zeros(3)
            space = PassStateSpace(np.diff(pts, axis=0), (z, z), (z, z), np.full((w, 3), np.nan),
                                   np.full((w, 3), np.nan), lim.velocity, lim.acceleration, lim.jerk)
            _, ours = optimise_pass_states(space)
            ref = min(optimise_pass_states(space, starts=rng.uniform(-1, 1, (1, w, 3, 2)))[1] for _ in range(12))
            assert ours <= ref * (1 + GAP_TO_REFERENCE)
            cloud = total_durations(space, rng.uniform(-1, 1, (2000, w, 3, 2)))
            assert ours <= cloud.min() * (1 + 1e-12)
            lb = waypoint_lower_bound(pts[0], pts[1:-1], pts[-1], limits=lim)
            assert 0.0 < lb <= min(ours, ref, cloud.min())


def test_lower_bound_textbook_value():
    """1 joint out 2 rad and back (v = a = 1): A(2) + B(2) = (2 + 1/2) + (2 + 1) s."""
    lim = JointLimits(velocity=[1.0], acceleration=[1.0])
    assert waypoint_lower_bound([0.0], [[2.0]], [0.0], limits=lim) == pytest.approx(5.5, rel=1e-15)
    # a monotone pass: from rest, 1 rad + 1 rad to rest: B(2) = 3 s (stop-free)
    assert waypoint_lower_bound([0.0], [[1.0]], [2.0], limits=lim) == pytest.approx(3.0, rel=1e-15)


def test_position_limits_are_held_near_the_range_end():
    lim = JointLimits(velocity=[2.0], acceleration=[5.0], jerk=[50.0], position_min=[-1.0], position_max=[1.0])
    m = through_waypoints([0.0], [[1.0], [0.2]], [0.9], limits=lim)
    e = m.extrema(0)
    assert e.high[0] <= 1.0 + 1e-12 and e.low[0] >= -1.0 - 1e-12
    np.testing.assert_allclose(m.sample(m.waypoint_times).q[:, 0], [1.0, 0.2], atol=PASS_ATOL)


@pytest.mark.parametrize(("kwargs", "exc", "fragment"), [
    ({"waypoints": [[0.1, 0.2]]}, InvalidInput, "expected shape (W, 3)"),
    ({"waypoints": [[0.1, np.nan, 0.0]]}, InvalidInput, "waypoints"),
    ({"waypoints": [[0.1, 0.2, 0.3]], "pass_velocities": [[0.0, 0.0]]}, InvalidInput, "pass_velocities"),
    ({"waypoints": [[0.1, 0.2, 0.3]], "pass_velocities": [[0.0, 1.6, 0.0]]}, InvalidInput,
     "waypoint 1, joint 2"),
    ({"waypoints": [[0.1, 0.2, 0.3]], "pass_accelerations": [[0.0, 0.0, 9.0]]}, InvalidInput,
     "acceleration limit"),
    ({"waypoints": [[0.1, 0.2, 0.3]], "pass_velocities": [[1.9, 0, 0]], "pass_accelerations": [[4.0, 0, 0]]},
     InvalidInput, "cannot be passed inside the limits"),
    ({"waypoints": [[0.1, 0.2, 0.3]], "pass_velocities": [[np.inf, 0, 0]]}, InvalidInput, "finite or NaN"),
    ({"waypoints": [[0.1, 0.2, 0.3]], "pass_velocities": [[True, 0, 0]]}, InvalidInput, "numeric"),
    ({"waypoints": [[0.1, 4.0, 0.3]]}, LimitViolation, "waypoint 1 of joint 2"),
    ({"waypoints": [[0.1, 0.2, 0.3]], "duration": 5.0}, InvalidInput, "no `duration`"),
    ({"waypoints": [[0.1, 0.2, 0.3]], "law": "quintic"}, InvalidInput, "'double_s'"),
    ({"pass_velocities": [[0.0, 0.0, 0.0]]}, InvalidInput, "need `waypoints`"),
])
def test_bad_input(kwargs, exc, fragment):
    with pytest.raises(exc, match=None) as info:
        point_to_point(Q0, Q1, limits=LIM3, **kwargs)
    assert fragment in str(info.value)


def test_needs_jerk_limit():
    lim = JointLimits(velocity=[1.0], acceleration=[1.0])
    with pytest.raises(InvalidInput, match="jerk"):
        through_waypoints([0.0], [[1.0]], [2.0], limits=lim)
    with pytest.raises(InvalidInput, match="JointLimits"):
        through_waypoints([0.0], [[1.0]], [2.0], limits=None)


def test_seeded_random_problems_hold_everything():
    """7 joints, 3 waypoints, random limits: passes, limits (1 ms samples), never slower than stopping."""
    rng = np.random.default_rng(7)
    for family in ("random", "path"):
        pts, lim = _random_problem(rng, 7, 3, family)
        m = through_waypoints(pts[0], pts[1:-1], pts[-1], limits=lim)
        np.testing.assert_allclose(m.sample(m.waypoint_times).q, pts[1:-1], atol=PASS_ATOL, rtol=0)
        s = m.sample(np.arange(0.0, m.duration, DT))
        for name, x in (("velocity", s.qd), ("acceleration", s.qdd), ("jerk", s.qddd)):
            assert np.all(np.abs(x) <= getattr(lim, name) * (1 + LIMIT_RTOL)), name
        z = np.zeros((3, 7))
        stop = through_waypoints(pts[0], pts[1:-1], pts[-1], limits=lim, pass_velocities=z, pass_accelerations=z)
        assert m.duration <= stop.duration * (1 + 1e-12)
        assert np.all(np.isfinite(s.q))


def test_asymmetric_limits_plan_with_the_signed_bounds():
    """Signed bounds: each side held at every 1 ms sample and exactly, and faster than the
    symmetric bound inside them (the segments plan with the signed bounds)."""
    lim = JointLimits(velocity_min=[-0.5, -2.0], velocity_max=[2.0, 2.0], acceleration_min=[-5.0, -5.0],
                      acceleration_max=[2.0, 5.0], jerk=[50.0, 50.0])
    wps = [[0.8, 0.9], [1.5, 0.2]]
    m = point_to_point([0.0, 0.5], [2.0, -1.0], limits=lim, waypoints=wps)
    s = m.sample(np.arange(0.0, m.duration, DT))
    for x, lo, hi in ((s.qd, lim.velocity_min, lim.velocity_max), (s.qdd, lim.acceleration_min, lim.acceleration_max)):
        assert np.all(x >= lo * (1 + LIMIT_RTOL)) and np.all(x <= hi * (1 + LIMIT_RTOL))
    for order, lo, hi in ((1, lim.velocity_min, lim.velocity_max), (2, lim.acceleration_min, lim.acceleration_max)):
        e = m.extrema(order)
        assert np.all(e.low >= lo * (1 + LIMIT_RTOL)) and np.all(e.high <= hi * (1 + LIMIT_RTOL))
    inside = JointLimits(velocity=lim.velocity, acceleration=lim.acceleration, jerk=lim.jerk)
    assert m.duration < 0.8 * point_to_point([0.0, 0.5], [2.0, -1.0], limits=inside, waypoints=wps).duration
    np.testing.assert_allclose(m.sample(m.waypoint_times).q, wps, atol=1e-12)
