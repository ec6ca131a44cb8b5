"""Template fitting (eq. 32), polishing points by frame inversion, coordination, pose optimisation on a robot."""

import json

import numpy as np
import pytest

from motionstack import InvalidInput, PlanningFailed
from motionstack.cartesian import Line
from motionstack.optimize import (
    OptimizationStatus,
    coordinate,
    fit_template,
    optimize_pose_trajectory,
    polishing_points,
    polishing_trajectory,
)
from motionstack.robot import load_robot
from motionstack.spatial import pose_inverse, position_to_pose


def _airfoil(n=80):
    th = np.linspace(0, 2 * np.pi, n)
    x = 30 * np.cos(th)
    y = 6 * np.sin(th) + 2.5 * np.cos(th) ** 2
    return np.c_[x, y]


def test_fit_recovers_a_known_shift_and_rotation_from_noisy_points_with_outliers_and_gaps():
    rng = np.random.default_rng(4)
    tpl = _airfoil()
    c = tpl[:-1].mean(axis=0)
    rot, shift = np.radians(3.0), np.array([1.2, -0.8])
    R = np.array([[np.cos(rot), -np.sin(rot)], [np.sin(rot), np.cos(rot)]])
    idx = np.linspace(3, 75, 24).astype(int)
    meas = (tpl[idx] - c) @ R.T + c + shift + rng.normal(0, 0.01, (24, 2))   # 10 µm noise (mm)
    meas[5] += [0.0, 2.0]                 # an outlier
    meas[[9, 17]] = np.nan                # missing points
    fit = fit_template(tpl, meas)
    assert fit.dx == pytest.approx(1.2, abs=0.01)
    assert fit.dy == pytest.approx(-0.8, abs=0.01)
    assert np.degrees(fit.rotation) == pytest.approx(3.0, abs=0.03)
    assert fit.used == 22 and np.isnan(fit.residuals[9])
    assert fit.residuals[5] > 1.0                        # the outlier is left out, not fitted
    json.dumps(fit.as_dict(), allow_nan=False)


def test_fit_bad_inputs():
    tpl = _airfoil()
    with pytest.raises(InvalidInput, match="at least three measurements"):
        fit_template(tpl, [[0, 0], [np.nan, 1]])
    with pytest.raises(InvalidInput, match="`weights` expected 3"):
        fit_template(tpl, [[0, 0], [1, 1], [2, 2]], weights=[1, 2])
    with pytest.raises(InvalidInput, match=r"`weights\[1\]` must be ≥ 0"):
        fit_template(tpl, [[0, 0], [1, 1], [2, 2]], weights=[1, -2, 1])


def test_polishing_points_invert_the_part_frame():
    tool = position_to_pose([0.6, 0.1, 0.4, 0.2, 2.8, -0.4])
    parts = np.stack([position_to_pose([0.01 * k, 0.02, 0.15, 0.0, 0.1 * k, 0.0]) for k in range(4)])
    xyzabc = polishing_points(tool, parts)
    T_world_ee = position_to_pose(xyzabc)
    np.testing.assert_allclose(T_world_ee @ parts, np.broadcast_to(tool, (4, 4, 4)), atol=1e-12)
    np.testing.assert_allclose(T_world_ee[0], tool @ pose_inverse(parts[0]), atol=1e-12)
    traj = polishing_trajectory(tool, parts, feed=0.02)
    ps = traj.sample(traj.knot_times)
    np.testing.assert_allclose(ps.poses, T_world_ee, atol=1e-9)           # passes every path point
    np.testing.assert_allclose(ps.velocity[[0, -1]], 0.0, atol=1e-12)


def test_coordination_by_arc_length_under_motion_laws():
    surf, c1, c2 = coordinate(Line([0, 0, 0], [1, 0, 0]), Line([0, 0, 0.2], [0, 0.5, 0.2]), 2.0,
                              law="constant_acceleration", law2="trapezoidal", ta=0.25)
    t = np.linspace(0, 2, 9)
    l1, _, _ = c1.lengths(t)
    l2, _, _ = c2.lengths(t)
    assert l1[0] == 0 and l1[-1] == pytest.approx(1.0) and l2[-1] == pytest.approx(0.5)
    assert l1[4] == pytest.approx(0.5)                                   # symmetric law: half way at T/2
    p, _, _, phi, _, _ = surf.base_points(t)
    np.testing.assert_allclose(p[:, 0], l1, atol=1e-12)
    np.testing.assert_allclose((p + phi)[:, 1], l2, atol=1e-12)
    with pytest.raises(InvalidInput, match="unknown `law`"):
        coordinate(Line([0, 0, 0], [1, 0, 0]), Line([0, 0, 1], [1, 0, 1]), 1.0, law="bang")


@pytest.fixture(scope="module")
def puma_knots():
    arm = load_robot("puma560")
    q = np.array([[-0.45, -0.55, -2.35, 0.3, -0.9, 0.2], [0.45, -0.55, -2.35, -0.3, -0.9, -0.2]])
    return arm, q, arm.fk(q)


def test_pose_optimisation_on_the_puma_passes_the_knots_and_does_not_lose_to_the_line(puma_knots):
    arm, q, knots = puma_knots
    r = optimize_pose_trajectory(arm, knots, duration=6.0, order=4, free="position", starts=1, maxiter=8,
                                 axis_length=0.15, q_seed=q[0], samples=31)
    assert r.constraint("knots").worst <= 1e-9
    assert r.objective <= r.baseline + 1e-6
    assert r.feasible and r.status is not OptimizationStatus.INFEASIBLE
    traj = r.unwrap()
    assert traj is r.trajectory and r.duration == traj.duration == 6.0 and r.dof == 6
    ends = traj.sample([0.0, 6.0]).poses
    np.testing.assert_array_equal(r.sample([0.0, 6.0]).poses, ends)
    assert isinstance(r.coefficients["x"], tuple)
    with pytest.raises(TypeError):
        r.coefficients["x"] = ()      # a frozen result holds read-only mappings
    np.testing.assert_allclose(ends, knots, atol=1e-9)
    json.dumps(r.as_dict(), allow_nan=False)
    assert "OptimizationResult(" in repr(r) and len(repr(r)) < 160


def test_violations_are_reported_never_silently_accepted(puma_knots):
    arm, q, knots = puma_knots
    r = optimize_pose_trajectory(arm, knots, duration=0.05, order=3, free="position", starts=1, maxiter=3,
                                 axis_length=0.15, q_seed=q[0], samples=21,
                                 constraints=("velocity", "singularity"))
    assert r.status is OptimizationStatus.INFEASIBLE
    assert not r.constraint("velocity").satisfied and r.constraint("velocity").worst > 1.0
    assert r.constraint_violation > 0 and "velocity" in r.message
    with pytest.raises(PlanningFailed, match="constraint `velocity`") as info:
        r.unwrap()
    assert info.value.result is r


def test_pose_optimisation_bad_inputs(puma_knots):
    arm, q, knots = puma_knots
    with pytest.raises(InvalidInput, match="unknown `objective`"):
        optimize_pose_trajectory(arm, knots, objective="fast")
    with pytest.raises(InvalidInput, match="`knots` must be poses"):
        optimize_pose_trajectory(arm, knots[0])
    with pytest.raises(InvalidInput, match="unknown `method`"):
        optimize_pose_trajectory(arm, knots, method="newton", q_seed=q[0])
    with pytest.raises(InvalidInput, match="leave no freedom"):
        optimize_pose_trajectory(arm, knots, order=1, q_seed=q[0])
