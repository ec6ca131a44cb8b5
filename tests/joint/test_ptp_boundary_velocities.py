"""Feasible moves with boundary velocities are never refused (issue 10 #9, issue 11 §6).

When the slowest joint is timed at exactly its own minimum duration, the synchronisation
used to search for a profile of that duration through a duration table whose interval
ended a few ulps above it — and refused the move. A joint asked for its own minimum now
keeps its time-optimal profile.
"""

from __future__ import annotations

import numpy as np
import pytest
import ruckig

from motionstack import JointLimits
from motionstack.joint import point_to_point, point_to_point_durations
from motionstack.limits import Binding
from motionstack.timing.double_s_profile import double_s
from motionstack.timing.trapezoidal import trapezoid_time_optimal


def ruckig_duration(q0, q1, v0, v1, v, a, j) -> float:
    dof = len(q0)
    inp = ruckig.InputParameter(dof)
    inp.current_position, inp.target_position = list(q0), list(q1)
    inp.current_velocity, inp.target_velocity = list(v0), list(v1)
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = list(v), list(a), list(j)
    traj = ruckig.Trajectory(dof)
    assert ruckig.Ruckig(dof).calculate(inp, traj) in (ruckig.Result.Working, ruckig.Result.Finished)
    return traj.duration


def test_double_s_at_own_minimum_reproducer():
    lim = JointLimits(velocity=[2.5270429471139813], acceleration=[7.777551128692201], jerk=[50.36685055682488])
    q0, q1, v0 = -2.986589585746241, -2.943055498809629, 2.3634277217673563
    m = point_to_point([q0], [q1], limits=lim, v0=[v0])
    expected = 0.9874348344531512  # point_to_point_durations, timing.double_s and Ruckig agree
    assert m.duration == pytest.approx(expected, rel=1e-12)
    assert double_s(q0, q1, velocity=lim.velocity[0], acceleration=lim.acceleration[0], jerk=lim.jerk[0],
                    v0=v0).duration == pytest.approx(expected, rel=1e-12)
    assert point_to_point_durations([[q0]], [[q1]], limits=lim, v0=[[v0]])[0] == pytest.approx(expected, rel=1e-12)
    assert ruckig_duration([q0], [q1], [v0], [0.0], lim.velocity, lim.acceleration, lim.jerk) == pytest.approx(
        expected, rel=1e-9)
    s = m.sample(np.array([0.0, m.duration]))
    np.testing.assert_allclose(s.q[:, 0], [q0, q1], atol=1e-12)
    np.testing.assert_allclose(s.qd[:, 0], [v0, 0.0], atol=1e-9)


def test_trapezoidal_at_own_minimum_reproducer():
    h, v0, v, a = 0.24368060333733638, 0.538546972699663, 1.364369684389099, 5.2201734708023615
    lim = JointLimits(velocity=[v], acceleration=[a])
    m = point_to_point([0.0], [h], limits=lim, v0=[v0], law="trapezoidal")
    single = trapezoid_time_optimal(0.0, h, velocity=v, acceleration=a, v0=v0)
    assert m.duration == pytest.approx(single.duration, rel=1e-12)
    assert point_to_point_durations([[0.0]], [[h]], limits=lim, law="trapezoidal", v0=[[v0]])[0] == pytest.approx(
        single.duration, rel=1e-12)
    assert m.sample(m.duration).q[0, 0] == pytest.approx(h, abs=1e-12)


# double-S (against Ruckig) in the default run; the trapezoidal sweep (~8 s) in the slow stage
@pytest.mark.parametrize("law", ["double_s", pytest.param("trapezoidal", marks=pytest.mark.slow)])
def test_random_short_moves_with_boundary_velocities(law):
    """1000 seeded short moves with boundary velocities: none refused; Ruckig's durations (double-S)."""
    rng = np.random.default_rng(20261215)
    dof = 2
    refused, ratios = [], []
    for i in range(1000):
        v = rng.uniform(0.5, 3.0, dof)
        a = rng.uniform(1.0, 10.0, dof)
        j = rng.uniform(5.0, 100.0, dof)
        q0 = rng.uniform(-3.0, 3.0, dof)
        q1 = q0 + rng.uniform(-0.3, 0.3, dof)
        v0 = rng.uniform(-1.0, 1.0, dof) * v
        v1 = rng.uniform(-1.0, 1.0, dof) * v * (rng.random() < 0.5)
        lim = JointLimits(velocity=v, acceleration=a, jerk=j if law == "double_s" else None)
        try:
            m = point_to_point(q0, q1, limits=lim, law=law, v0=v0, v1=v1)
        except Exception as exc:  # noqa: BLE001 - collected and reported below
            refused.append((i, repr(exc)[:200]))
            continue
        s = m.sample(np.array([0.0, m.duration]))
        np.testing.assert_allclose(s.q, [q0, q1], atol=1e-9)
        np.testing.assert_allclose(s.qd, [v0, v1], atol=1e-7 * float(np.max(v)))
        if i % 10 == 0:  # the batch form agrees (one problem per call: the limits differ)
            batch = point_to_point_durations(q0[None], q1[None], limits=lim, law=law, v0=v0[None], v1=v1[None])[0]
            assert m.duration == pytest.approx(batch, rel=1e-12)
        if law == "double_s":
            ratios.append((m.duration / ruckig_duration(q0, q1, v0, v1, v, a, j), m.binding))
    assert not refused, f"{len(refused)} feasible moves refused, first: {refused[0]}"
    if ratios:
        r = np.array([x for x, _ in ratios])
        synced = np.array([b == Binding("synchronization", None) for _, b in ratios])
        assert np.all(r >= 1.0 - 1e-9), f"faster than Ruckig (impossible for a time-optimal peer): {r.min()}"
        assert np.median(r) == pytest.approx(1.0, abs=1e-9)
        # Timed by the slowest joint's own minimum: exactly Ruckig's duration.
        assert np.max(r[~synced]) <= 1.0 + 1e-9, f"worst duration ratio to Ruckig {r[~synced].max()}"
        # Issue 16: the blocked durations are every extremal profile's (no longer only the
        # zero-acceleration-cruise family's), so the synchronised moves equal Ruckig's too
        # (they took up to 1.27x on 1.3 % of these moves before).
        assert np.max(r) <= 1.0 + 1e-9, f"worst duration ratio to Ruckig {r.max()}"
