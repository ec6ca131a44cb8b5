"""Seed 002 Example 1 (REFERENCE §10): the planar 3R optimum, and the seed's published coefficients."""

import numpy as np
import pytest

from motionstack.cartesian import PoseRuledSurface
from motionstack.optimize import OptimizationStatus
from motionstack.optimize.examples import (
    check_published_coefficients,
    planar3r_example,
    planar3r_objective,
)
from motionstack.robot import load_robot

STRAIGHT_LINE_F = 8.4686          # REFERENCE §10 / issue 15


@pytest.fixture(scope="module")
def result():
    return planar3r_example(starts=20)


def test_straight_line_objective_is_the_reference_value():
    F, err = planar3r_objective({"x": [-0.4, 0.8], "y": [0.2, 0.0]})
    assert F == pytest.approx(STRAIGHT_LINE_F, abs=5e-5)
    assert err < 1e-9


def test_optimum_meets_the_end_constraints_to_1e9_and_beats_the_line(result):
    a, b = np.array(result.coefficients["x"]), np.array(result.coefficients["y"])
    assert len(a) == len(b) == 7
    assert abs(a[0] + 0.4) <= 1e-9 and abs(b[0] - 0.2) <= 1e-9
    assert abs(a.sum() - 0.4) <= 1e-9 and abs(b.sum() - 0.2) <= 1e-9
    assert result.status is OptimizationStatus.OPTIMAL
    assert result.baseline == pytest.approx(STRAIGHT_LINE_F, abs=5e-5)
    assert result.objective < STRAIGHT_LINE_F - 0.2
    assert result.objective == pytest.approx(8.2275, abs=2e-3)      # measured optimum, 20 starts
    assert result.constraint_violation == 0.0


def test_objective_agrees_with_the_robot_model_and_the_ruled_surface(result):
    """F = ∫ (1/W) dA with W from the planar3r Robot (closed-form IK) and dA from PoseRuledSurface."""
    surf: PoseRuledSurface = result.extra["surface"]
    u = np.linspace(0, 1, 4001)
    p = surf.point(u, 0.0)
    T = np.tile(np.eye(4), (u.size, 1, 1))
    T[:, :3, :3] = [[0, 1, 0], [-1, 0, 0], [0, 0, 1]]          # rotz(−π/2)
    T[:, :2, 3] = p[:, :2]
    arm = load_robot("planar3r")
    q, ok = arm.ik_batch(T).select("up")
    assert ok.all()
    F = np.trapezoid(surf.dA_dt(u) / arm.manipulability(q), u)
    assert F == pytest.approx(result.objective, rel=1e-6)
    assert result.extra["robot_check"]["manipulability_mismatch"] < 1e-12
    assert result.constraint("condition_index").worst > 1e-3


def test_published_coefficients_miss_the_end_point():
    chk = check_published_coefficients()
    assert chk.residuals["a0"] == 0.0 and chk.residuals["b0"] == 0.0
    assert chk.residuals["sum_a"] == pytest.approx(-0.01655, abs=1e-12)   # stops 16.6 mm short in x
    assert chk.residuals["sum_b"] == pytest.approx(1e-4, abs=1e-12)
    assert not chk.meets_constraints
    assert chk.objective == pytest.approx(8.0723, abs=1e-3)               # lower only because it is shorter
    assert chk.repaired_objective == pytest.approx(8.2286, abs=1e-3)      # ends fixed: ≈ our optimum, not below


def test_repaired_published_path_does_not_beat_our_optimum(result):
    assert result.objective <= check_published_coefficients().repaired_objective + 1e-9


def test_differential_evolution_also_beats_the_line():
    r = planar3r_example(method="de", starts=1)
    assert r.objective < STRAIGHT_LINE_F - 0.2
    assert r.constraint("end_points").worst <= 1e-9
