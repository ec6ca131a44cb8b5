"""Position limits planned, not just checked (issue 16): double-S state-to-state motions stay in range.

Seeded random single- and multi-joint problems whose time-optimal profile (Ruckig's)
leaves the range — a start velocity/acceleration toward a limit, a target near it —
are replanned: the range holds at every 1 ms sample and at the exact extrema, the
boundary states are reached to 1e-12, the velocity/acceleration/jerk limits hold, and
the single-joint duration is checked against a brute-force reference (a linear
programme over piecewise-constant jerk on a fine grid, bisected on the duration). A
start no brake keeps inside raises ``LimitViolation`` naming the joint; where the range
is not touched the durations stay Ruckig's.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linprog

from motionstack import JointLimits, LimitViolation
from motionstack.joint import point_to_point
from motionstack.limits import Binding
from motionstack.timing.position_excursion import excursion
from motionstack.timing.position_limited import brake_reach
from motionstack.timing.state_profiles import MAX_PROFILES, WORK_SIZE
from motionstack.timing.state_sync import axis_solution

V, A, J = 2.0, 5.0, 50.0
STATE_TOL = 1e-12  # boundary states (rad, rad/s, rad/s²)
LIMIT_RTOL = 1e-9  # velocity/acceleration/jerk limits (relative)
RANGE_TOL = 1e-10  # position range, as a share of the span (the planner's slack)
LP_STEPS = 120  # grid of the brute-force reference
LP_GAP = 0.03  # relative: the reference's grid costs it at most this much time here


def _limits(dof: int, p_min, p_max) -> JointLimits:
    return JointLimits(velocity=[V] * dof, acceleration=[A] * dof, jerk=[J] * dof, position_min=p_min,
                       position_max=p_max)


def overshooting(seed: int, n: int, *, rest: bool):
    """Single-joint problems whose time-optimal profile overshoots ``p_max`` though some motion stays below it.

    ``p_max`` is drawn between the least reach any motion has (the hardest brakes from the
    start state and, backwards, into the target state) and the time-optimal overshoot.
    """
    rng = np.random.default_rng(seed)
    scratch = (np.empty(3), np.empty((MAX_PROFILES, 7)), np.empty((MAX_PROFILES, 7)), np.empty(MAX_PROFILES),
               np.empty(5), np.empty(WORK_SIZE))
    while n:
        pd = rng.uniform(-1, 1) * rng.choice([0.01, 0.1, 1.0])
        v0, vf = rng.uniform(-V, V, 2)
        a0, af = rng.uniform(-A, A, 2)
        if rest:
            vf = af = 0.0
        if abs(v0 + a0 * abs(a0) / (2 * J)) > V - 0.05:  # keep clear of brake-first starts (the LP cannot start there)
            continue
        _, best = axis_solution(pd, v0, a0, vf, af, V, -V, A, -A, J, *scratch)  # Ruckig's time-optimal profile
        if best < 0:
            continue
        brk, out_t, out_j = scratch[0], scratch[1], scratch[2]
        seg = np.concatenate([[brk[0], brk[2]], out_t[best]])
        _, high, _ = excursion(v0, a0, seg, np.concatenate([[brk[1], 0.0], out_j[best]]), 9)
        least = max(0.0, pd, brake_reach(v0, a0, A, -A, J, 1.0), pd + brake_reach(-vf, af, A, -A, J, 1.0))
        if high - least < 3e-4 * max(1.0, abs(pd)):
            continue
        n -= 1
        p0 = rng.uniform(-0.5, 0.5)
        yield p0, v0, a0, p0 + pd, vf, af, p0 + least + rng.uniform(0.3, 0.9) * (high - least), float(seg.sum())


def _lp_feasible(big_t, p0, v0, a0, pf, vf, af, p_min, p_max, *, tight: bool, n=LP_STEPS) -> bool:
    """Is there a piecewise-constant jerk on ``n`` equal steps lasting ``big_t`` from start to target?

    The state at the grid nodes is linear in the jerks. ``tight``: the limits are
    tightened by what a cubic can overshoot between nodes (``a dt²/8 + j dt³/6`` in
    position, ``j dt²/8`` in velocity), so a feasible answer is a motion that truly
    holds every limit; otherwise they hold at the nodes only.
    """
    dt = big_t / n
    tk = dt * np.arange(1, n + 1)
    tau = tk[:, None] - dt * np.arange(n)[None, :]
    on = tau > 0
    t1 = np.clip(tau, 0, None)
    t2 = np.clip(tau - dt, 0, None)
    ma = np.where(on, np.minimum(t1, dt), 0.0)
    mv = np.where(on, 0.5 * (t1**2 - t2**2), 0.0)
    mp = np.where(on, (t1**3 - t2**3) / 6.0, 0.0)
    base_a, base_v, base_p = a0 + 0 * tk, v0 + a0 * tk, p0 + v0 * tk + 0.5 * a0 * tk**2
    sp = A * dt**2 / 8 + J * dt**3 / 6 if tight else 0.0
    sv = J * dt**2 / 8 if tight else 0.0
    rows, rhs = [], []
    for m, b, lo, hi in ((ma, base_a, -A, A), (mv, base_v, -V + sv, V - sv), (mp, base_p, p_min + sp, p_max - sp)):
        rows += [m[:-1], -m[:-1]]
        rhs += [hi - b[:-1], b[:-1] - lo]
    a_ub, b_ub = np.concatenate(rows), np.concatenate(rhs)
    s = np.abs(a_ub).max(axis=1)
    a_eq = np.stack([ma[-1], mv[-1], mp[-1]])
    b_eq = np.array([af - base_a[-1], vf - base_v[-1], pf - base_p[-1]])
    se = np.abs(a_eq).max(axis=1)
    res = linprog(np.zeros(n), A_ub=a_ub / s[:, None], b_ub=b_ub / s, A_eq=a_eq / se[:, None], b_eq=b_eq / se,
                  bounds=[(-J, J)] * n, method="highs")
    return res.status == 0


def _check_motion(m, q0, q1, v0, a0, v1, a1, p_min, p_max) -> None:
    """Range at 1 ms samples and exact extrema; boundary states; velocity/acceleration/jerk limits."""
    p_min, p_max = np.asarray(p_min, float), np.asarray(p_max, float)
    slack = RANGE_TOL * np.maximum(1.0, p_max - p_min)
    ext = m.extrema(0)
    assert np.all(ext.high <= p_max + slack) and np.all(ext.low >= p_min - slack)
    smp = m.sample(np.arange(0.0, m.duration, 1e-3))
    assert np.all(smp.q <= p_max + slack) and np.all(smp.q >= p_min - slack)
    assert np.all(np.abs(smp.qd) <= V * (1 + LIMIT_RTOL))
    assert np.all(np.abs(smp.qdd) <= A * (1 + LIMIT_RTOL))
    assert np.all(np.abs(smp.qddd) <= J * (1 + LIMIT_RTOL))
    assert np.all(m.peak["velocity"] <= V * (1 + LIMIT_RTOL))
    assert np.all(m.peak["acceleration"] <= A * (1 + LIMIT_RTOL))
    ends = m.sample(np.array([0.0, m.duration]))
    np.testing.assert_allclose(ends.q, [q0, q1], rtol=0, atol=STATE_TOL)
    np.testing.assert_allclose(ends.qd, [v0, v1], rtol=0, atol=STATE_TOL)
    np.testing.assert_allclose(ends.qdd, [a0, a1], rtol=0, atol=STATE_TOL)


@pytest.mark.parametrize("rest", [True, False], ids=["to-rest", "to-state"])
def test_single_joint_stays_in_range(rest):
    for p0, v0, a0, pf, vf, af, p_max, t_free in overshooting(11 + rest, 25, rest=rest):
        lim = _limits(1, [p0 - 5.0], [p_max])
        m = point_to_point([p0], [pf], limits=lim, v0=[v0], a0=[a0], v1=[vf], a1=[af])
        _check_motion(m, [p0], [pf], [v0], [a0], [vf], [af], [p0 - 5.0], [p_max])
        assert m.duration > t_free  # the time-optimal profile was out of range: staying in costs time
        assert m.binding == Binding("position", 1)  # the joint (from 1) whose range set the duration
        assert m.min_durations[0] == pytest.approx(m.duration, rel=1e-12)


@pytest.mark.parametrize("rest", [True, False], ids=["to-rest", "to-state"])
def test_single_joint_fastest_against_brute_force(rest):
    """No piecewise-constant-jerk motion on a 120-step grid holding every limit is faster, and the
    fastest one is within 3 % (the grid's cost); with the limits held at the nodes only, nothing
    3 % faster exists either."""
    for p0, v0, a0, pf, vf, af, p_max, _ in overshooting(21 + rest, 4, rest=rest):
        p_min = p0 - 5.0
        m = point_to_point([p0], [pf], limits=_limits(1, [p_min], [p_max]), v0=[v0], a0=[a0], v1=[vf], a1=[af])
        big_t = m.duration
        args = (p0, v0, a0, pf, vf, af, p_min, p_max)
        assert not _lp_feasible(big_t * (1 - LP_GAP), *args, tight=False)
        # the smallest grid duration that holds every limit: bisection from above (feasible) to ours
        hi = big_t * (1 + LP_GAP)
        assert _lp_feasible(hi, *args, tight=True)
        lo = big_t * (1 - 1e-9)
        assert not _lp_feasible(lo, *args, tight=True)  # the grid is never faster than ours
        for _ in range(12):
            mid = 0.5 * (lo + hi)
            lo, hi = (lo, mid) if _lp_feasible(mid, *args, tight=True) else (mid, hi)
        assert big_t <= hi and (hi - big_t) / big_t <= LP_GAP


def test_multi_joint_synchronised_in_range():
    rng = np.random.default_rng(5)
    src = overshooting(31, 60, rest=False)
    for _ in range(12):
        rows = [next(src) for _ in range(2)]
        q0 = [r[0] for r in rows] + [rng.uniform(-1, 1)]
        q1 = [r[3] for r in rows] + [rng.uniform(-1, 1)]
        v0 = [r[1] for r in rows] + [rng.uniform(-1, 1)]
        a0 = [r[2] for r in rows] + [rng.uniform(-2, 2)]
        v1 = [r[4] for r in rows] + [0.0]
        a1 = [r[5] for r in rows] + [0.0]
        p_max = [r[6] for r in rows] + [max(q0[2], q1[2]) + 0.5]
        p_min = [min(a, b) - 5.0 for a, b in zip(q0, q1, strict=True)]
        lim = _limits(3, p_min, p_max)
        m = point_to_point(q0, q1, limits=lim, v0=v0, a0=a0, v1=v1, a1=a1)
        _check_motion(m, q0, q1, v0, a0, v1, a1, p_min, p_max)
        free = point_to_point(q0, q1, limits=JointLimits(velocity=[V] * 3, acceleration=[A] * 3, jerk=[J] * 3),
                              v0=v0, a0=a0, v1=v1, a1=a1)
        assert np.all(m.min_durations[:2] > free.min_durations[:2])  # the two overshooting joints
        assert m.duration >= np.max(m.min_durations) * (1 - 1e-12)
        assert m.duration >= free.duration * (1 - 1e-12)


def test_given_duration_lasted_in_range():
    p0, v0, a0, pf, vf, af, p_max, _ = next(overshooting(41, 1, rest=True))
    lim = _limits(1, [p0 - 5.0], [p_max])
    fastest = point_to_point([p0], [pf], limits=lim, v0=[v0], a0=[a0])
    for stretch in (1.001, 1.3, 2.5):
        m = point_to_point([p0], [pf], limits=lim, v0=[v0], a0=[a0], duration=fastest.duration * stretch)
        assert m.duration == pytest.approx(fastest.duration * stretch, rel=1e-12)
        _check_motion(m, [p0], [pf], [v0], [a0], [0.0], [0.0], [p0 - 5.0], [p_max])
    with pytest.raises(LimitViolation, match="shorter than"):
        point_to_point([p0], [pf], limits=lim, v0=[v0], a0=[a0], duration=fastest.duration * 0.999)


def test_hardest_brake_overshoot_names_the_joint():
    # joint 2 moves at 2 rad/s toward position_max 0.4 rad away; its hardest brake needs 0.4979 rad
    lim = _limits(2, [-1.0, -1.0], [1.0, 0.4])
    with pytest.raises(LimitViolation, match=r"joint 2: even the hardest brake .* reaches 0\.497916667, 0\.0979 beyond "
                                             r"position_max = 0\.4 — hint: lower the start velocity"):
        point_to_point([0.0, 0.0], [0.5, 0.1], limits=lim, v0=[0.0, 2.0])
    # toward position_min, with a start acceleration toward it
    lim = _limits(1, [-0.1], [1.0])
    with pytest.raises(LimitViolation, match="joint 1: even the hardest brake .* beyond position_min = -0.1"):
        point_to_point([0.0], [0.5], limits=lim, v0=[-1.0], a0=[-3.0])
    # a target state that can only be approached from beyond the range
    lim = _limits(1, [-1.0], [0.3])
    with pytest.raises(LimitViolation, match=r"joint 1: the target state .* only be reached from beyond "
                                             r"position_max = 0\.3 .* hint: move the target"):
        point_to_point([0.0], [0.25], limits=lim, v1=[-1.5])


def test_start_or_goal_outside_range_still_raises():
    lim = _limits(1, [-1.0], [1.0])
    with pytest.raises(LimitViolation, match="`q0` of joint 1 = 1.5 lies outside the joint range"):
        point_to_point([1.5], [0.0], limits=lim, v0=[-0.5])
    with pytest.raises(LimitViolation, match="`q1` of joint 1 = -2.0 lies outside the joint range"):
        point_to_point([0.0], [-2.0], limits=lim, v0=[0.5])


def test_durations_unchanged_where_the_range_is_not_touched():
    """Ranges that contain the time-optimal motion change nothing: Ruckig's durations, to 1e-9 s."""
    ruckig = pytest.importorskip("ruckig")
    rng = np.random.default_rng(7)
    free_lim = JointLimits(velocity=[V] * 3, acceleration=[A] * 3, jerk=[J] * 3)
    checked = 0
    for _ in range(60):
        q0, q1 = rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 3)
        v0, v1 = rng.uniform(-V, V, 3), rng.uniform(-V, V, 3) * (rng.random() < 0.5)
        a0, a1 = rng.uniform(-A, A, 3), rng.uniform(-A, A, 3) * (rng.random() < 0.5)
        try:
            free = point_to_point(q0, q1, limits=free_lim, v0=v0, a0=a0, v1=v1, a1=a1)
        except LimitViolation:
            continue
        ext = free.extrema(0)
        lim = _limits(3, ext.low - rng.uniform(0, 0.01, 3), ext.high + rng.uniform(0, 0.01, 3))
        m = point_to_point(q0, q1, limits=lim, v0=v0, a0=a0, v1=v1, a1=a1)
        inp = ruckig.InputParameter(3)
        inp.current_position, inp.target_position = list(q0), list(q1)
        inp.current_velocity, inp.target_velocity = list(v0), list(v1)
        inp.current_acceleration, inp.target_acceleration = list(a0), list(a1)
        inp.max_velocity, inp.max_acceleration, inp.max_jerk = [V] * 3, [A] * 3, [J] * 3
        traj = ruckig.Trajectory(3)
        ruckig.Ruckig(3).calculate(inp, traj)
        assert m.duration == pytest.approx(traj.duration, abs=1e-9)
        assert m.duration == free.duration and m.binding == free.binding
        np.testing.assert_array_equal(m.sample(np.linspace(0, m.duration, 50)).q,
                                      free.sample(np.linspace(0, m.duration, 50)).q)
        checked += 1
    assert checked >= 40


def test_brake_reach_closed_form():
    """Hardest brake from 2 rad/s (a_max 5, j 50): 0.1 s of jerk (0.2 − 50·0.1³/6 rad, 1.75 rad/s left),
    then 1.75²/(2·5) rad at −5 rad/s²."""
    assert brake_reach(2.0, 0.0, A, -A, J, 1.0) == pytest.approx(0.2 - 50 * 0.1**3 / 6 + 1.75**2 / 10, rel=1e-14)
    assert brake_reach(-2.0, 0.0, A, -A, J, -1.0) == pytest.approx(-(0.2 - 50 * 0.1**3 / 6 + 1.75**2 / 10), rel=1e-14)
    # never reaching the acceleration limit: a0 = 1, v0 = 0.01: jerk −50 until v = 0
    t = (1.0 + np.sqrt(1.0 + 2 * 50 * 0.01)) / 50
    assert brake_reach(0.01, 1.0, A, -A, J, 1.0) == pytest.approx(0.01 * t + 0.5 * t**2 - 50 * t**3 / 6, rel=1e-12)
    assert brake_reach(-0.5, -1.0, A, -A, J, 1.0) == 0.0  # moving away: no excursion


def test_excursion_matches_dense_sampling():
    rng = np.random.default_rng(3)
    for _ in range(20):
        t = rng.uniform(0, 0.2, 9) * (rng.random(9) < 0.8)
        jk = rng.choice([-J, 0.0, J], 9)
        v0, a0 = rng.uniform(-1, 1), rng.uniform(-3, 3)
        lo, hi, end = excursion(v0, a0, t, jk, 9)
        # dense reference: integrate each segment on a fine grid
        p, v, a, samples = 0.0, v0, a0, [0.0]
        for ti, ji in zip(t, jk, strict=True):
            s = np.linspace(0, ti, 2001)
            samples.extend(p + s * (v + s * (0.5 * a + s * ji / 6)))
            p, v, a = p + ti * (v + ti * (0.5 * a + ti * ji / 6)), v + ti * (a + 0.5 * ti * ji), a + ti * ji
        assert end == pytest.approx(p, abs=1e-14)
        assert lo <= min(samples) + 1e-15 and hi >= max(samples) - 1e-15
        assert lo == pytest.approx(min(samples), abs=1e-7) and hi == pytest.approx(max(samples), abs=1e-7)
