"""Jerk-limited timing: every limit at dense samples, the a-posteriori optimality bound."""

import numpy as np
from dyn_paths import UR5_A, UR5_V, waypoint_spline

from motionstack import JointLimits
from motionstack.dynamics import time_optimal
from motionstack.limits import evaluate, joint_constraints


def test_jerk_limited_respects_every_limit_and_bounds_its_gap():
    cs = waypoint_spline(0)
    durations = []
    for jmax in (400.0, 50.0):
        lim = JointLimits(velocity=UR5_V, acceleration=UR5_A, jerk=np.full(6, jmax))
        res = time_optimal(cs, lim, grid=200)
        t = np.linspace(0.0, res.duration, int(res.duration / 2e-4) + 2)
        rep = evaluate(joint_constraints(lim), res.trajectory.sample(t))
        assert rep.worst <= 1.0 + 1e-6, rep
        assert res.report.violations() == []
        # the no-jerk optimum on the same grid is a lower bound
        free = time_optimal(cs, JointLimits(velocity=UR5_V, acceleration=UR5_A), grid=200)
        assert res.lower_bound == free.duration
        assert res.duration >= res.lower_bound and res.optimality_gap >= 0.0
        durations.append(res.duration)
        if jmax == 50.0:
            assert rep.peak_fractions()["jerk"].max() > 0.999      # the jerk limit binds
            assert res.optimality_gap < 0.05
        else:
            assert res.optimality_gap < 5e-3
        # the joint accelerations are continuous across the nodes (the law is C²)
        tk = res.trajectory.knot_times[1:-1]
        before, after = res.trajectory.sample(tk - 1e-9), res.trajectory.sample(tk + 1e-9)
        assert np.max(np.abs(after.qdd - before.qdd)) < 1e-5 * UR5_A[0]
    assert durations[1] > durations[0]
