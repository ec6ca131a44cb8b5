"""Planning benchmark: (a) narrow passage, (b) 7-D hypercube, (c) UR5 among boxes.

50 seeded runs each (``--runs``): success rate, median search time and total solve time
(search + certified shortcutting), path length before/after shortcutting, certified
clearance, and *clipping* — the deepest penetration found by a dense sampling re-check of
the returned path (0 = none). With OMPL installed, OMPL's RRTConnect runs side by side in
the same process the way OMPL users run it: its own discrete motion checking (resolution
1 % of the space extent) and ``simplifySolution()``, then our dense re-check.

    PYTHONPATH=src python bench/plan.py [--runs 50] [--skip-ur5]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from motionstack.plan import PlanStatus, Problem, dense_min_distance, plan
from motionstack.plan.benchmark_scenes import hypercube_scene, narrow_passage_scene, ur5_scene


def ours(scene, runs: int, dense: float) -> dict:  # noqa: ANN001
    v = Problem(scene, seed=0, time_limit=1.0).validity
    rows = []
    for seed in range(runs):
        r = plan(scene, planner="rrt-connect", seed=seed, time_limit=30.0)
        ok = r.status is PlanStatus.EXACT
        clip = max(0.0, -dense_min_distance(v, r.path, dense)) if ok else np.nan
        rows.append((ok, r.stats["search_time"], r.solve_time, r.stats.get("raw_length", np.nan), r.length, r.clearance, clip))
    return _summary(rows)


def ompl_native(scene, runs: int, dense: float) -> dict | None:  # noqa: ANN001
    try:
        from ompl import base as ob
        from ompl import geometric as og
        from ompl import util as ou
    except ImportError:
        return None
    ou.setLogLevel(ou.LogLevel.LOG_NONE)
    dof = scene.dof
    v = Problem(scene, seed=0, time_limit=1.0).validity
    space = ob.RealVectorStateSpace(dof)
    b = ob.RealVectorBounds(dof)
    for i in range(dof):
        b.setLow(i, float(scene.lower[i]))
        b.setHigh(i, float(scene.upper[i]))
    space.setBounds(b)
    rows = []
    for seed in range(runs):
        ou.RNG.setSeed(seed + 1)
        ss = og.SimpleSetup(space)
        ss.setStateValidityChecker(lambda s: bool(v.free(np.array([[s[i] for i in range(dof)]]))[0]))
        ss.getSpaceInformation().setStateValidityCheckingResolution(0.01)
        st, go = space.allocState(), space.allocState()
        for i in range(dof):
            st[i], go[i] = float(scene.start[i]), float(scene.goal[i])
        ss.setStartAndGoalStates(st, go)
        ss.setPlanner(og.RRTConnect(ss.getSpaceInformation()))
        t0 = time.perf_counter()
        ss.solve(30.0)
        search = ss.getLastPlanComputationTime()
        ok = bool(ss.haveExactSolutionPath())
        raw = ss.getSolutionPath().length() if ok else np.nan
        if ok:
            ss.simplifySolution()
        total = time.perf_counter() - t0
        if ok:
            p = ss.getSolutionPath()
            P = np.array([[p.getState(k)[i] for i in range(dof)] for k in range(p.getStateCount())])
            clear = dense_min_distance(v, P, dense)
            rows.append((ok, search, total, raw, p.length(), clear, max(0.0, -clear)))
        else:
            rows.append((ok, search, total, raw, np.nan, np.nan, np.nan))
    return _summary(rows)


def _summary(rows) -> dict:  # noqa: ANN001
    a = np.array(rows, dtype=float)
    ok = a[:, 0] > 0
    s = a[ok]
    return {"success": ok.mean(), "search_ms": np.median(a[:, 1]) * 1e3, "total_ms": np.median(a[:, 2]) * 1e3,
            "raw_len": np.median(s[:, 3]) if s.size else np.nan, "len": np.median(s[:, 4]) if s.size else np.nan,
            "clear_min": s[:, 5].min() if s.size else np.nan, "clear_med": np.median(s[:, 5]) if s.size else np.nan,
            "clip_runs": int((s[:, 6] > 0).sum()) if s.size else 0, "clip_max": s[:, 6].max() if s.size else np.nan}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=50)
    ap.add_argument("--skip-ur5", action="store_true")
    args = ap.parse_args()
    cases = [("(a) narrow passage 2-D", narrow_passage_scene(), 1e-4),
             ("(b) 7-D hypercube, 20 boxes", hypercube_scene(seed=7), 1e-3)]
    if not args.skip_ur5:
        cases.append(("(c) UR5 among boxes", ur5_scene(), 5e-3))
    plan(cases[0][1], seed=0)                       # load the compiled kernels once
    head = f"{'case':30s} {'who':18s} {'success':>7s} {'search ms':>9s} {'total ms':>9s} {'raw len':>8s} {'len':>8s} {'clear min':>10s} {'clear med':>10s} {'clipped':>8s} {'clip max':>9s}"
    print(head)
    for name, scene, dense in cases:
        results = [("motionstack", ours(scene, args.runs, dense))]
        if not scene.is_arm:
            o = ompl_native(scene, args.runs, dense)
            if o is not None:
                results.append(("OMPL RRTConnect", o))
        for who, r in results:
            print(f"{name:30s} {who:18s} {r['success']:7.0%} {r['search_ms']:9.3f} {r['total_ms']:9.3f} {r['raw_len']:8.4f} "
                  f"{r['len']:8.4f} {r['clear_min']:10.3g} {r['clear_med']:10.3g} {r['clip_runs']:5d}/{args.runs:<2d} {r['clip_max']:9.3g}")


if __name__ == "__main__":
    main()
