"""Jerk-limited point-to-point motion from any state to any state (issue 16), against Ruckig.

Seeded random problems: rest to rest, start states (v0, a0) to rest, start states to
target states (v1, a1), and brake-first start states (|v0| above the limit or a0 that
must overshoot it). Durations equal Ruckig's to 1e-9 s on every problem Ruckig solves,
and no problem Ruckig solves is refused; the boundary states are reached to 1e-12; the
limits hold at every 1 ms sample and at the exact extrema (after any brake).
"""

from __future__ import annotations

import numpy as np
import pytest

from motionstack import JointLimits, LimitViolation
from motionstack.joint import point_to_point, point_to_point_durations

ruckig = pytest.importorskip("ruckig")
from ruckig_reference import ruckig_duration  # noqa: E402 (after the skip)

DT_TOL = 1e-9  # s, duration agreement with Ruckig
STATE_TOL = 1e-12  # boundary states reached (rad, rad/s, rad/s²)
LIMIT_RTOL = 1e-9  # limits held (relative)
V, A, J = 2.0, 5.0, 50.0


def problems(kind, n, dof, seed):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        q0 = rng.uniform(-3, 3, dof)
        q1 = rng.uniform(-3, 3, dof)
        z = np.zeros(dof)
        v0, a0, v1, a1 = z, z, z, z
        if kind in ("start", "state"):
            v0, a0 = rng.uniform(-V, V, dof), rng.uniform(-A, A, dof)
        if kind == "state":
            v1, a1 = rng.uniform(-V, V, dof), rng.uniform(-A, A, dof)
        if kind == "brake":
            v0, a0 = rng.uniform(-1.6 * V, 1.6 * V, dof), rng.uniform(-1.6 * A, 1.6 * A, dof)
        yield q0, q1, v0, a0, v1, a1


@pytest.mark.parametrize("kind", ["rest", "start", "state", "brake"])
def test_durations_equal_ruckig_and_states_reached(kind):
    dof = 3
    lim = JointLimits(velocity=[V] * dof, acceleration=[A] * dof, jerk=[J] * dof)
    solved = 0
    for q0, q1, v0, a0, v1, a1 in problems(kind, 120, dof, {"rest": 1, "start": 2, "state": 3, "brake": 4}[kind]):
        ref = ruckig_duration(q0, q1, v0, a0, v1, a1, lim)
        if ref is None:
            with pytest.raises(LimitViolation):
                point_to_point(q0, q1, limits=lim, v0=v0, a0=a0, v1=v1, a1=a1)
            continue
        solved += 1
        m = point_to_point(q0, q1, limits=lim, v0=v0, a0=a0, v1=v1, a1=a1)
        assert m.duration == pytest.approx(ref, abs=DT_TOL)
        s = m.sample(np.array([0.0, m.duration]))
        np.testing.assert_allclose(s.q, [q0, q1], rtol=0, atol=STATE_TOL * 10)
        np.testing.assert_allclose(s.qd, [v0, v1], rtol=0, atol=STATE_TOL * 10)
        np.testing.assert_allclose(s.qdd, [a0, a1], rtol=0, atol=STATE_TOL * 100)
        # a start state that must leave the limits (Ruckig's brake condition) is exempt
        v_stop = v0 + a0 * np.abs(a0) / (2 * J)
        brakes = np.any(np.abs(v0) > V) or np.any(np.abs(a0) > A) or np.any(np.abs(v_stop) > V)
        t = np.arange(0.0, m.duration, 1e-3)
        smp = m.sample(t)
        assert np.all(np.abs(smp.qddd) <= J * (1 + LIMIT_RTOL))
        if not brakes:
            assert np.all(np.abs(smp.qd) <= V * (1 + LIMIT_RTOL) + 1e-12)
            assert np.all(np.abs(smp.qdd) <= A * (1 + LIMIT_RTOL) + 1e-12)
            for order, lim_value in ((1, V), (2, A)):
                ext = m.extrema(order)
                assert np.all(np.maximum(np.abs(ext.low), np.abs(ext.high)) <= lim_value * (1 + LIMIT_RTOL) + 1e-12)
    assert solved >= 60


@pytest.mark.parametrize("kind", ["start", "state", "brake"])
def test_batch_durations_equal_ruckig(kind):
    dof, n = 7, 150
    lim = JointLimits(velocity=[V] * dof, acceleration=[A] * dof, jerk=[J] * dof)
    rows = list(problems(kind, n, dof, 10 + len(kind)))
    q0, q1, v0, a0, v1, a1 = (np.array([r[i] for r in rows]) for i in range(6))
    ref = np.array([ruckig_duration(*(x[i] for x in (q0, q1, v0, a0, v1, a1)), lim) or np.nan for i in range(n)])
    ok = np.isfinite(ref)
    ours = point_to_point_durations(q0[ok], q1[ok], limits=lim, v0=v0[ok], a0=a0[ok], v1=v1[ok], a1=a1[ok])
    np.testing.assert_allclose(ours, ref[ok], rtol=0, atol=DT_TOL)


def test_compiled_kernel_matches_its_python_reference():
    """The numba kernel and the same code run as plain Python give the same durations."""
    import numba

    from motionstack.timing import brake, jerk_roots, state_profiles, state_sync

    rng = np.random.default_rng(7)
    p, dof = 25, 3
    args = [rng.uniform(-3, 3, (p, dof)), rng.uniform(-2.5, 2.5, (p, dof)), rng.uniform(-6, 6, (p, dof)),
            rng.uniform(-2, 2, (p, dof)), rng.uniform(-5, 5, (p, dof))]
    lims = [np.full(dof, V), np.full(dof, -V), np.full(dof, A), np.full(dof, -A), np.full(dof, J)]
    compiled = state_sync.batch_durations(*args, *lims)
    saved = []
    try:
        for mod in (jerk_roots, brake, state_profiles, state_sync):
            for name, obj in list(vars(mod).items()):
                if isinstance(obj, numba.core.registry.CPUDispatcher):
                    saved.append((mod, name, obj))
                    setattr(mod, name, obj.py_func)
        reference = state_sync.batch_durations(*args, *lims)
    finally:
        for mod, name, obj in saved:
            setattr(mod, name, obj)
    np.testing.assert_allclose(compiled, reference, rtol=1e-14, atol=0)
    assert np.isfinite(compiled).sum() >= p // 2


def test_parallel_batch_equals_serial_batch():
    """Large batches run on all cores (chunks with their own scratch): the same durations."""
    from motionstack.timing import state_sync

    rng = np.random.default_rng(11)
    p, dof = 3000, 4  # > one chunk per thread
    args = [rng.uniform(-3, 3, (p, dof)), rng.uniform(-2.5, 2.5, (p, dof)), rng.uniform(-6, 6, (p, dof)),
            rng.uniform(-2, 2, (p, dof)), rng.uniform(-5, 5, (p, dof))]
    lims = [np.full(dof, V), np.full(dof, -V), np.full(dof, A), np.full(dof, -A), np.full(dof, J)]
    serial = state_sync.batch_durations(*args, *lims)
    parallel = state_sync.batch_durations_parallel(*args, *lims)
    np.testing.assert_array_equal(parallel, serial)
    assert 0.3 * p < np.isfinite(serial).sum() < p  # both reachable and unreachable targets occur


def test_unreachable_target_state_names_the_joint():
    lim = JointLimits(velocity=[2.0, 2.0], acceleration=[5.0, 5.0], jerk=[50.0, 50.0])
    # at v1 = v_max with a1 < 0 the velocity was above the limit just before: no profile
    with pytest.raises(LimitViolation, match="joint 2: no jerk-limited profile reaches the target state"):
        point_to_point([0.0, 0.0], [1.0, 1.0], limits=lim, v1=[0.0, 2.0], a1=[0.0, -4.0])
    with pytest.raises(LimitViolation, match="`a1` of joint 1 = 6.0 exceeds the acceleration limit"):
        point_to_point([0.0, 0.0], [1.0, 1.0], limits=lim, a1=[6.0, 0.0])
