"""The declared extension points of planning (issue 23): the planner registry, the Checker
protocol, and the frozen PlanResult."""

import pickle
import subprocess
import sys

import numpy as np
import pytest
from plan_scenes import dense_clearance

from motionstack.errors import InvalidInput, PlanningFailed
from motionstack.plan import (
    BUILTIN_PLANNERS,
    PLANNERS,
    ArmChecker,
    Checker,
    CompiledKernel,
    CSpaceChecker,
    Outcome,
    PlannerSpec,
    PlanStatus,
    Problem,
    Scene,
    Validity,
    WSphere,
    make_checker,
    plan,
    planner_names,
    register_planner,
    unregister_planner,
    validate_checker,
)
from motionstack.plan.registry import PLAN_OPTIONS
from motionstack.plan.rrt import rrt_connect
from motionstack.robot import load_robot

SHRINK = 0.01   # joint units: how much the lower-bound test checker under-reports the distance


def _straight(problem, *, label="straight edge", bias=0.0):
    """Test planner: the straight start–goal edge when it is certified."""
    free = problem.validity.edge(problem.start, problem.goal).free
    path = np.stack([problem.start, problem.goal]) if free else None
    return Outcome(PlanStatus.EXACT if free else PlanStatus.INFEASIBLE, path, f"{label} {bias:g}")


class _Shrunk:
    """A checker whose distance is the exact one minus SHRINK: a certified lower bound."""

    distance_bound = "lower_bound"
    kernel = None

    def __init__(self, inner):
        self.inner, self.dof, self.body_names = inner, inner.dof, inner.body_names

    def distances(self, Q):
        return self.inner.distances(Q) - SHRINK

    def motion_bound(self, dQ):
        return self.inner.motion_bound(dQ)


@pytest.fixture
def open_square():
    from motionstack.plan import CBox

    return Scene.cspace([[0, 1], [0, 1]], [CBox([0.45, 0.0], [0.55, 0.6])], [0.1, 0.2], [0.9, 0.2])


# --- the planner registry -------------------------------------------------------------------


def test_the_builtin_planners_are_the_registry_and_the_literal():
    assert planner_names()[: len(BUILTIN_PLANNERS)] == BUILTIN_PLANNERS
    assert BUILTIN_PLANNERS == ("rrt-connect", "rrt", "rrtstar", "prm", "lazy-prm", "potential", "grid")
    assert all(PLANNERS[n].summary for n in BUILTIN_PLANNERS)


def test_parameters_are_the_planner_functions_keyword_only_signature():
    assert dict(PLANNERS["prm"].parameters) == {"samples": 100, "k": 10, "max_nodes": 20_000}
    assert dict(PLANNERS["rrt-connect"].parameters) == {"range": None, "compiled": None}
    assert PLANNERS["rrt-connect"].run is rrt_connect
    with pytest.raises(TypeError):
        PLANNERS["prm"].parameters["k"] = 3     # read-only
    with pytest.raises(TypeError):
        PLANNERS["mine"] = PLANNERS["prm"]      # the registry view is read-only


def test_unknown_option_is_refused_by_name_with_the_declared_ones(narrow):
    with pytest.raises(InvalidInput, match=r"planner 'prm' has no option `kk` \(did you mean `k`\?\); its options "
                                           r"\(with defaults\): samples=100, k=10, max_nodes=20000; plan's own: seed"):
        plan(narrow, planner="prm", kk=3)


def test_misspelt_planner_lists_the_registered_ones(narrow):
    with pytest.raises(InvalidInput, match=r"unknown `planner` 'rrt-conect' \(did you mean 'rrt-connect'\?\); "
                                           r"choose one of: rrt-connect, rrt, rrtstar, prm, lazy-prm, potential, grid"):
        plan(narrow, planner="rrt-conect")
    with pytest.raises(InvalidInput, match="`planner` must be a string"):
        plan(narrow, planner=3)


def test_a_registered_planner_runs_through_plan_and_takes_its_options(open_square):
    spec = register_planner(PlannerSpec(name="straight-test", run=_straight))
    try:
        assert spec.summary == "Test planner: the straight start–goal edge when it is certified."
        assert dict(spec.parameters) == {"label": "straight edge", "bias": 0.0}
        assert "straight-test" in planner_names()
        free = Scene.cspace([[0, 1], [0, 1]], [], [0.1, 0.2], [0.9, 0.2])
        res = plan(free, planner="straight-test", bias=2.0)
        assert res.status is PlanStatus.EXACT and res.reason == "straight edge 2" and res.planner == "straight-test"
        np.testing.assert_allclose(res.unwrap(), [[0.1, 0.2], [0.9, 0.2]], atol=0.0)
        assert plan(open_square, planner="straight-test").status is PlanStatus.INFEASIBLE
        with pytest.raises(InvalidInput, match="no option `biass`"):
            plan(free, planner="straight-test", biass=1.0)
        with pytest.raises(InvalidInput, match="already registered"):
            register_planner(PlannerSpec(name="straight-test", run=_straight))
        assert register_planner(PlannerSpec(name="straight-test", run=_straight, summary="again"), replace=True).summary \
            == "again"
    finally:
        unregister_planner("straight-test")
    assert "straight-test" not in PLANNERS


def _positional_option(problem, k=3):  # noqa: ANN001, ANN202
    return None


def _no_default(problem, *, k):  # noqa: ANN001, ANN202
    return None


def _plan_option(problem, *, seed=0):  # noqa: ANN001, ANN202
    return None


def _catch_all(problem, **options):  # noqa: ANN001, ANN202
    return None


@pytest.mark.parametrize("kwargs,fragment", [
    ({"name": "p", "run": _positional_option}, "parameter `k` must be keyword-only with a default"),
    ({"name": "p", "run": _no_default}, "parameter `k` must be keyword-only with a default"),
    ({"name": "p", "run": _catch_all}, "parameter `options` must be keyword-only with a default"),
    ({"name": "p", "run": _plan_option}, "parameter `seed` is an option of plan"),
    ({"name": "p", "run": lambda: None}, "must take the problem as its first, positional parameter"),
    ({"name": "p", "run": 3}, "must be callable"),
    ({"name": "ompl:RRT", "run": _straight}, "OMPL's planners"),
    ({"name": "two words", "run": _straight}, "non-empty word"),
])
def test_bad_planner_specs(kwargs, fragment):
    with pytest.raises(InvalidInput, match=fragment):
        PlannerSpec(**kwargs)


def test_builtin_planners_are_neither_replaced_nor_removed():
    with pytest.raises(InvalidInput, match="built-in"):
        register_planner(PlannerSpec(name="rrt", run=_straight), replace=True)
    with pytest.raises(InvalidInput, match="built-in"):
        unregister_planner("prm")
    with pytest.raises(InvalidInput, match="not registered"):
        unregister_planner("nothing-here")
    with pytest.raises(InvalidInput, match="must be a PlannerSpec"):
        register_planner("rrt")
    assert set(PLAN_OPTIONS) >= {"seed", "time_limit", "simplify", "smoothing", "checker"}


def test_the_planner_names_load_without_the_planners():
    """The CLI's help reads BUILTIN_PLANNERS: it must not import numpy, numba, scipy or pinocchio."""
    code = ("import sys\nfrom motionstack.plan import BUILTIN_PLANNERS\n"
            "print(sorted(m for m in ('numpy', 'numba', 'scipy', 'pinocchio') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=60)
    assert out.stdout.strip() == "[]"


# --- the Checker protocol -------------------------------------------------------------------


def test_the_builtin_checkers_implement_the_protocol(open_square):
    cs = make_checker(open_square)
    assert isinstance(cs, CSpaceChecker) and isinstance(cs, Checker)
    assert cs.distance_bound == "exact" and isinstance(cs.kernel, CompiledKernel)
    arm = Scene.arm(load_robot("planar2r"), [WSphere([1.2, 0.0, 0.0], 0.1)], [0.0, 0.0], [0.5, 0.5])
    ac = make_checker(arm)
    assert isinstance(ac, ArmChecker) and isinstance(ac, Checker)
    assert ac.distance_bound == "exact" and ac.kernel is None
    assert not Problem(arm, seed=0, time_limit=1.0).validity.compiled
    assert Problem(open_square, seed=0, time_limit=1.0).validity.compiled


def test_the_kernel_matches_the_numpy_checker(open_square):
    cs = make_checker(open_square)
    Q = np.random.default_rng(1).random((40, 2))
    np.testing.assert_allclose(cs.kernel.distances(Q), cs.distances(Q), atol=1e-14)


def test_a_lower_bound_checker_certifies_like_the_exact_one(open_square):
    """The shrunk distance is still a lower bound: the path is certified by the exact checker
    too, and its true clearance keeps the certified one plus SHRINK (dense re-check)."""
    res = plan(open_square, checker=validate_checker(_Shrunk(make_checker(open_square))), seed=1)
    assert res.status is PlanStatus.EXACT, res.reason
    assert res.clearance > 0.0
    assert Problem(open_square, seed=0, time_limit=1.0).validity.path(res.path).free
    assert dense_clearance(open_square, res.path, 1e-4) >= res.clearance + SHRINK - 1e-12


def test_a_lower_bound_within_the_margin_is_not_called_a_contact():
    """A start 0.005 from a box: the exact checker finds it free, the shrunk one cannot certify it."""
    from motionstack.plan import CBox

    s = Scene.cspace([[0, 1], [0, 1]], [CBox([0.2, 0.0], [0.3, 1.0])], [0.195, 0.5], [0.9, 0.5])
    res = plan(s, checker=_Shrunk(make_checker(s)), seed=0)
    assert res.status is PlanStatus.INFEASIBLE
    assert "the start cannot be certified free (the checker's distance lower bound -0.005 ≤ margin 0" in res.reason
    s2 = Scene.cspace([[0, 1], [0, 1]], [CBox([0.0, 0.0], [0.3, 0.3])], [0.1, 0.1], [0.9, 0.9])
    assert "the start is not free (clearance -0.1 ≤ margin 0" in plan(s2, seed=0).reason


class _NoBound:
    dof = 2
    body_names = ("point",)
    kernel = None

    def distances(self, Q):
        return np.ones((len(Q), 1))


@pytest.mark.parametrize("make,fragment", [
    (lambda: _NoBound(), "has no `distance_bound`, `motion_bound`"),
    (lambda: type("Bad", (_Shrunk,), {"distance_bound": "approximate"})(make_checker(
        Scene.cspace([[0, 1]], [], [0.1], [0.9]))), "must be one of 'exact', 'lower_bound', got 'approximate'"),
    (lambda: type("Bad", (_Shrunk,), {"kernel": object()})(make_checker(
        Scene.cspace([[0, 1]], [], [0.1], [0.9]))), "`checker.kernel` .* has no `warm_up`"),
])
def test_validate_checker_names_what_is_missing(make, fragment):
    with pytest.raises(InvalidInput, match=fragment):
        validate_checker(make())


def test_compiled_needs_a_kernel_and_a_checker_its_dof(open_square):
    shrunk = _Shrunk(make_checker(open_square))
    with pytest.raises(InvalidInput, match=r"`compiled=True` needs a checker with a compiled kernel; _Shrunk"):
        Validity(shrunk, np.zeros(2), np.ones(2), compiled=True)
    with pytest.raises(InvalidInput, match=r"`compiled=True` needs a checker with a compiled kernel; _Shrunk"):
        plan(open_square, checker=shrunk, compiled=True)
    other = Scene.cspace([[0, 1]] * 3, [], [0.1] * 3, [0.9] * 3)
    with pytest.raises(InvalidInput, match="checks 3 coordinates, scene 'cspace' has 2"):
        plan(open_square, checker=make_checker(other))


# --- the frozen result ----------------------------------------------------------------------


def test_plan_result_is_frozen_and_unwraps_or_raises_with_itself(narrow, closed):
    res = plan(narrow, seed=0)
    assert res.unwrap() is res.path
    with pytest.raises(ValueError):
        res.path[0, 0] = 1.0
    with pytest.raises(TypeError):
        res.stats["checks"] = 0
    nodes, edges = res.graph
    assert not nodes.flags.writeable and not edges.flags.writeable
    again = pickle.loads(pickle.dumps(res))
    np.testing.assert_array_equal(again.path, res.path)
    assert dict(again.stats) == dict(res.stats)
    failed = plan(closed, planner="grid", time_limit=5.0)
    with pytest.raises(PlanningFailed, match="grid: INFEASIBLE") as info:
        failed.unwrap()
    assert info.value.result is failed


def test_to_trajectory_takes_keyword_options(narrow):
    res = plan(narrow, seed=0)
    with pytest.raises(TypeError):
        res.to_trajectory(None)
