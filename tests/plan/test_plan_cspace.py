"""C-space planning: distances, certified edges, every planner, statuses (issue 13)."""

import numpy as np
import pytest
from plan_scenes import SCENES, dense_clearance

from motionstack.errors import InvalidInput, PlanningFailed
from motionstack.io import load_scene
from motionstack.plan import CBall, CBox, CPolygon, PlanStatus, Problem, Scene, Validity, plan
from motionstack.plan.cspace_checker import CSpaceChecker, box_distances, polygon_distances
from motionstack.plan.rrt import rrt_connect

DENSE = 1e-4          # joint units: step of the sampling-only re-check


def test_box_distance_reference():
    lo, hi = np.array([[0.0, 0.0]]), np.array([[1.0, 2.0]])
    Q = np.array([[2.0, 1.0], [-3.0, -4.0], [0.5, 1.0], [0.9, 1.0]])
    d = box_distances(Q, lo, hi)[:, 0]
    np.testing.assert_allclose(d, [1.0, 5.0, -0.5, -0.1], atol=1e-15)


def test_polygon_distance_reference():
    tri = CPolygon([[0, 0], [2, 0], [0, 2]])
    ch = CSpaceChecker((tri,), 2)
    Q = np.array([[-1.0, 0.5], [0.5, 0.5], [2.0, 2.0]])
    d = polygon_distances(Q, ch.poly_a, ch.poly_b, ch.poly_starts)[:, 0]
    np.testing.assert_allclose(d, [1.0, -0.5, np.sqrt(2.0)], atol=1e-12)


def test_compiled_distances_match_numpy():
    obstacles = (CBox([0.2, 0.2], [0.4, 0.5]), CBall([0.7, 0.7], 0.1), CPolygon([[0.5, 0.1], [0.9, 0.1], [0.7, 0.4]]))
    ch = CSpaceChecker(obstacles, 2)
    Q = np.random.default_rng(3).random((500, 2))
    fast = Validity(ch, np.zeros(2), np.ones(2))
    ref = Validity(ch, np.zeros(2), np.ones(2), compiled=False)
    np.testing.assert_allclose(fast.distances(Q[:50]), ref.distances(Q[:50]), atol=1e-14)
    A, B = Q[:250], Q[250:]
    e1, e2 = fast.edges(A, B), ref.edges(A, B)
    assert [e.free for e in e1] == [e.free for e in e2]
    np.testing.assert_allclose([e.clearance for e in e1], [e.clearance for e in e2], atol=1e-12)


def test_certified_edge_is_conservative_and_exact_on_a_box():
    """An edge passing 0.01 beside a box is free with clearance ≤ 0.01; one through it is not."""
    v = Validity(CSpaceChecker((CBox([0.4, 0.0], [0.6, 0.5]),), 2), np.zeros(2), np.ones(2))
    ok = v.edge([0.1, 0.51], [0.9, 0.51])
    assert ok.free and 0.0 < ok.clearance <= 0.01 + 1e-12
    assert not v.edge([0.1, 0.49], [0.9, 0.49]).free
    # a corner clipped by 1e-6 between two far free samples: found, not missed
    assert not v.edge([0.1, 0.2 - 2e-6], [0.6, 0.7 - 2e-6]).free      # y = x + 0.1 − 2e-6 cuts (0.4, 0.5)
    assert v.edge([0.1, 0.2 + 2e-6], [0.6, 0.7 + 2e-6]).free


@pytest.mark.parametrize("planner", ["rrt-connect", "rrt"])
def test_narrow_passage_solved(narrow, planner):
    for seed in range(3):
        res = plan(narrow, planner=planner, seed=seed, time_limit=10.0)
        assert res.status is PlanStatus.EXACT, res.reason
        path = res.unwrap()
        np.testing.assert_allclose(path[0], narrow.start)
        np.testing.assert_allclose(path[-1], narrow.goal)
        assert res.clearance > 0.0
        assert dense_clearance(narrow, path, DENSE) >= res.clearance - 1e-12
        # through the gap: the crossing of x = 0.5 lies in y ∈ (0.79, 0.81)
        k = int(np.flatnonzero(np.diff(np.sign(path[:, 0] - 0.5)))[0])
        s = (0.5 - path[k, 0]) / (path[k + 1, 0] - path[k, 0])
        assert 0.79 < path[k, 1] + s * (path[k + 1, 1] - path[k, 1]) < 0.81
        assert res.length <= res.stats["raw_length"] + 1e-12


def test_compiled_rrt_connect_equals_python_reference(narrow):
    for seed in range(4):
        fast = rrt_connect(Problem(narrow, seed=seed, time_limit=10.0), compiled=True)
        ref = rrt_connect(Problem(narrow, seed=seed, time_limit=10.0), compiled=False)
        assert fast.stats["iterations"] == ref.stats["iterations"]
        np.testing.assert_allclose(fast.path, ref.path, atol=1e-12)


@pytest.mark.parametrize("planner", ["rrt-connect", "rrt", "prm", "lazy-prm", "grid"])
def test_infeasible_never_returns_a_path(closed, planner):
    res = plan(closed, planner=planner, seed=0, time_limit=0.3)
    assert res.status in (PlanStatus.INFEASIBLE, PlanStatus.TIMEOUT)
    assert res.path is None
    with pytest.raises(PlanningFailed, match=res.status.name):
        res.unwrap()


def test_grid_reports_infeasible_when_disconnected(closed):
    res = plan(closed, planner="grid", time_limit=5.0)
    assert res.status is PlanStatus.INFEASIBLE and "not connected" in res.reason


def test_start_in_collision_is_infeasible():
    s = Scene.cspace([[0, 1], [0, 1]], [CBox([0.0, 0.0], [0.3, 0.3])], [0.1, 0.1], [0.9, 0.9])
    res = plan(s, seed=0)
    assert res.status is PlanStatus.INFEASIBLE and "start" in res.reason


# RRT* (~14 s) in the slow stage; the other planners of the sweep in the default run
@pytest.mark.parametrize("planner,options", [pytest.param("rrtstar", {"max_nodes": 300}, marks=pytest.mark.slow),
                                             ("prm", {}), ("lazy-prm", {}),
                                             ("rrt-connect", {"compiled": False})])
def test_every_planner_returns_a_certified_path(planner, options):
    s = Scene.cspace([[0, 1], [0, 1]], [CBox([0.45, 0.0], [0.55, 0.7]), CBall([0.3, 0.8], 0.08)], [0.1, 0.2], [0.9, 0.2])
    res = plan(s, planner=planner, seed=2, time_limit=10.0, **options)
    assert res.status is PlanStatus.EXACT, res.reason
    assert res.clearance > 0.0
    assert dense_clearance(s, res.path, DENSE) >= res.clearance - 1e-12
    assert Problem(s, seed=0, time_limit=1).validity.path(res.path).free


def test_rrt_star_shortens_toward_the_optimum():
    """Around one box the shortest path has length |s→corner| + |corner→g|; RRT* gets within 5 %."""
    s = Scene.cspace([[0, 1], [0, 1]], [CBox([0.45, 0.0], [0.55, 0.7])], [0.1, 0.2], [0.9, 0.2])
    res = plan(s, planner="rrtstar", seed=1, time_limit=10.0, max_nodes=600, simplify=False)
    best = 2 * np.hypot(0.35, 0.5) + 0.1
    assert best - 1e-9 <= res.length <= 1.05 * best + 0.05


def test_potential_escapes_a_constructed_local_minimum():
    """A cup open away from the goal traps pure descent; the random walks get out."""
    cup = [CBox([0.55, 0.3], [0.6, 0.7]), CBox([0.35, 0.3], [0.6, 0.35]), CBox([0.35, 0.65], [0.6, 0.7])]
    s = Scene.cspace([[0, 1], [0, 1]], cup, [0.5, 0.5], [0.9, 0.5])
    res = plan(s, planner="potential", seed=0, time_limit=20.0, walk=30)
    assert res.status is PlanStatus.EXACT, res.reason
    assert res.stats["escapes"] >= 1
    assert dense_clearance(s, res.path, DENSE) >= res.clearance - 1e-12 > -1e-12


def test_grid_planner_on_the_001_map():
    s = load_scene(SCENES / "grid_001.yaml")
    res = plan(s, planner="grid", resolution=70, time_limit=20.0)
    assert res.status is PlanStatus.EXACT, res.reason
    assert res.stats["midpoints"] >= 2
    assert res.clearance > 0 and dense_clearance(s, res.path, 1e-3) >= res.clearance - 1e-12
    # the path is longer than the straight line (blocked) and shorter than the Manhattan detour bound
    assert np.linalg.norm(s.goal - s.start) < res.length < 2.5 * np.linalg.norm(s.goal - s.start)


def test_hypercube_7d(hypercube):
    for seed in range(3):
        res = plan(hypercube, seed=seed, time_limit=10.0)
        assert res.status is PlanStatus.EXACT
        assert dense_clearance(hypercube, res.path, 1e-3) >= res.clearance - 1e-12


def test_same_seed_same_path(narrow):
    a, b = plan(narrow, seed=5), plan(narrow, seed=5)
    np.testing.assert_array_equal(a.path, b.path)


def test_result_has_no_truth_value(narrow):
    res = plan(narrow, seed=0)
    with pytest.raises(TypeError, match="truth value"):
        bool(res)
    with pytest.raises(TypeError, match="truth value"):
        bool(res.status)
    d = res.to_dict()
    assert set(d) >= {"status", "planner", "solve_time", "length", "clearance", "waypoints", "stats"}


@pytest.mark.parametrize("kwargs,fragment", [
    ({"planner": "astar"}, "unknown `planner`"),
    ({"seed": -1}, "`seed`"),
    ({"time_limit": 0.0}, "`time_limit`"),
    ({"planner": "rrt", "bogus": 1}, "no option `bogus`"),
    ({"smoothing": -1}, "`smoothing`"),
])
def test_bad_plan_arguments(narrow, kwargs, fragment):
    with pytest.raises(InvalidInput, match=fragment):
        plan(narrow, **kwargs)


def test_smoothing_stays_certified(narrow):
    res = plan(narrow, seed=1, smoothing=2)
    assert res.status is PlanStatus.EXACT
    assert dense_clearance(narrow, res.path, DENSE) >= res.clearance - 1e-12


def test_grid_planner_through_the_narrow_passage(narrow):
    """Regression: with ties at the threshold the start/end clusters must still hold the midpoint."""
    res = plan(narrow, planner="grid", resolution=150, time_limit=20.0)
    assert res.status is PlanStatus.EXACT, res.reason
    assert dense_clearance(narrow, res.path, DENSE) >= res.clearance - 1e-12 > -1e-12
