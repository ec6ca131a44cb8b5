"""Rapidly-exploring random trees: RRT, bidirectional RRT (RRT-Connect) and RRT*.

[Rocco, pp. 27–29]: ``q_rand`` uniform in the bounds, ``q_near`` the nearest
tree node, ``q_new`` a step δ (``range``) toward ``q_rand``, added when ``q_new`` is free
and the edge is **certified** (:mod:`.motion`). RRT-Connect (Kuffner & LaValle 2000)
grows one tree from the start and one from the goal, extends one toward the sample and
greedily connects the other to the new node, swapping roles each iteration. RRT*
(Karaman & Frazzoli 2011) chooses the cheapest certified parent among the nodes within
``γ·(log n / n)^(1/d)`` and rewires them through the new node.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ..errors import InvalidInput
from ..validation import FloatArray
from .problem import Problem
from .result import PlanStatus
from .tree import Outcome, Tree

if TYPE_CHECKING:
    from .checker import CompiledKernel

__all__ = ["rrt", "rrt_connect", "rrt_star"]

_TRAPPED, _ADVANCED, _REACHED = 0, 1, 2


def _endpoints(problem: Problem) -> tuple[FloatArray, FloatArray] | Outcome:
    v = problem.validity
    d = v.distances(np.stack([problem.start, problem.goal]))
    for k, label in enumerate(("start", "goal")):
        c = float(d[k].min())
        if c <= v.margin:
            body = v.checker.body_names[int(np.argmin(d[k]))]
            # an exact distance within the margin is a contact; a lower bound only fails to certify
            what = (f"is not free (clearance {c:.4g}" if v.exact else
                    f"cannot be certified free (the checker's distance lower bound {c:.4g}")
            return Outcome(PlanStatus.INFEASIBLE, None, f"the {label} {what} ≤ margin {v.margin:.4g}, body {body})",
                           {"checks": v.state_checks})
    return d[0], d[1]


def _extend(problem: Problem, tree: Tree, target: FloatArray, step: float) -> tuple[int, int]:
    """Grow ``tree`` one step toward ``target``: (_TRAPPED|_ADVANCED|_REACHED, new index)."""
    i = tree.nearest(target)
    diff = target - tree.q[i]
    dist = float(np.sqrt(diff @ diff))
    if dist <= step:
        q_new, state = target, _REACHED
    else:
        q_new, state = tree.q[i] + diff * (step / dist), _ADVANCED
    v = problem.validity
    d_new = v.distances(q_new[None])[0]
    if d_new.min() <= v.margin:
        return _TRAPPED, -1
    if not v.edge(tree.q[i], q_new, da=tree.d[i], db=d_new).free:
        return _TRAPPED, -1
    j = tree.add(q_new, d_new, i, tree.cost[i] + min(dist, step))
    return state, j


def _straight_edge(problem: Problem, ends: tuple[FloatArray, FloatArray]) -> Outcome | None:
    """The straight start–goal path when its edge is free (free space is common), else None."""
    if problem.validity.edge(problem.start, problem.goal, da=ends[0], db=ends[1]).free:
        return Outcome(PlanStatus.EXACT, np.stack([problem.start, problem.goal]), "the straight edge is free",
                       _stats(problem, 0, 2))
    return None


def _stats(problem: Problem, iterations: int, nodes: int) -> dict:
    v = problem.validity
    return {"iterations": iterations, "nodes": nodes, "checks": v.state_checks, "edges": v.edge_checks}


def _graph(*trees: Tree) -> tuple[FloatArray, np.ndarray]:
    nodes, edges, off = [], [], 0
    for t in trees:
        nodes.append(t.q[: t.n])
        edges.append(t.edges() + off)
        off += t.n
    return np.concatenate(nodes), np.concatenate(edges)


def rrt_connect(problem: Problem, *, range: float | None = None, compiled: bool | None = None) -> Outcome:  # noqa: A002
    """Bidirectional RRT with the greedy CONNECT heuristic (see module docstring).

    ``compiled`` (default: whenever the checker offers a compiled kernel,
    :attr:`motionstack.plan.Checker.kernel` — C-space scenes) runs the loop in the
    kernel's :meth:`~motionstack.plan.CompiledKernel.rrt_connect_chunk`, which consumes
    the same samples and returns the same path as this Python loop.

    Raises
    ------
    InvalidInput
        ``compiled=True`` for a checker without a compiled kernel.
    """
    ends = _endpoints(problem)
    if isinstance(ends, Outcome):
        return ends
    step = problem.range if range is None else float(range)
    straight = _straight_edge(problem, ends)
    if straight is not None:
        return straight
    kernel = problem.checker.kernel
    if compiled and kernel is None:
        raise InvalidInput(f"`compiled=True` needs a checker with a compiled kernel; {type(problem.checker).__name__} "
                           "offers none (arm scenes use coal) — leave `compiled` unset")
    if kernel is not None and compiled is not False:
        return _rrt_connect_compiled(problem, kernel, ends, step)
    ta, tb = Tree(problem.start, ends[0]), Tree(problem.goal, ends[1])
    a_is_start = True
    it = 0
    while not problem.expired():
        it += 1
        q_rand = problem.samples.next()
        state, j = _extend(problem, ta, q_rand, step)
        if state != _TRAPPED:
            target = ta.q[j]
            while True:
                s2, k = _extend(problem, tb, target, step)
                if s2 != _ADVANCED:
                    break
            if s2 == _REACHED:
                pa, pb = ta.branch(j), tb.branch(k)
                path = np.vstack([pa, pb[::-1][1:]]) if a_is_start else np.vstack([pb, pa[::-1][1:]])
                g = _graph(ta, tb)
                return Outcome(PlanStatus.EXACT, path, "the trees connected", _stats(problem, it, ta.n + tb.n), g)
        ta, tb = tb, ta
        a_is_start = not a_is_start
    return Outcome(PlanStatus.TIMEOUT, None, f"no connection within the time limit of {problem.time_limit:g} s",
                   _stats(problem, it, ta.n + tb.n), _graph(ta, tb))


def _rrt_connect_compiled(problem: Problem, kernel: CompiledKernel, ends: tuple[FloatArray, FloatArray],
                          step: float) -> Outcome:
    dof = problem.dof
    cap = 1024
    tq, td, tp = np.empty((2, cap, dof)), np.empty((2, cap)), np.full((2, cap), -1, dtype=np.intp)
    tq[0, 0], tq[1, 0] = problem.start, problem.goal
    td[0, 0], td[1, 0] = ends[0].min(), ends[1].min()
    n = np.ones(2, dtype=np.intp)
    counters = np.zeros(2, dtype=np.int64)
    a, it, code, j, k = 0, 0, 0, -1, -1
    v = problem.validity
    while not problem.expired():
        rows = problem.samples.pending()
        code, a, j, k, used = kernel.rrt_connect_chunk(tq, td, tp, n, a, rows, step, v.margin, counters)
        problem.samples.advance(used)
        it += used
        if code == 1:
            break
        if code == 2:                                    # grow the trees and go on
            cap *= 2
            tq = np.concatenate([tq, np.empty_like(tq)], axis=1)
            td = np.concatenate([td, np.empty_like(td)], axis=1)
            tp = np.concatenate([tp, np.full_like(tp, -1)], axis=1)
    v.state_checks += int(counters[0])
    v.edge_checks += int(counters[1])
    trees = []
    for t in (0, 1):
        tree = Tree(tq[t, 0], np.array([td[t, 0]]), capacity=max(int(n[t]), 1))
        tree.q[: n[t]], tree.d[: n[t], 0], tree.parent[: n[t]] = tq[t, : n[t]], td[t, : n[t]], tp[t, : n[t]]
        tree.n = int(n[t])
        trees.append(tree)
    stats = _stats(problem, it, int(n.sum())) | {"compiled": True}
    graph = _graph(*trees)
    if code != 1:
        return Outcome(PlanStatus.TIMEOUT, None, f"no connection within the time limit of {problem.time_limit:g} s",
                       stats, graph)
    pa, pb = trees[a].branch(j), trees[1 - a].branch(k)
    path = np.vstack([pa, pb[::-1][1:]]) if a == 0 else np.vstack([pb, pa[::-1][1:]])
    return Outcome(PlanStatus.EXACT, path, "the trees connected", stats, graph)


def rrt(problem: Problem, *, range: float | None = None, goal_bias: float = 0.05,  # noqa: A002
        approximate: bool = False) -> Outcome:
    """Single-tree RRT from the start with goal bias; tries the goal edge from every new node
    within one step of it."""
    ends = _endpoints(problem)
    if isinstance(ends, Outcome):
        return ends
    step = problem.range if range is None else float(range)
    v = problem.validity
    tree = Tree(problem.start, ends[0])
    it = 0
    while not problem.expired():
        it += 1
        q_rand = problem.goal if problem.rng.random() < goal_bias else problem.samples.next()
        state, j = _extend(problem, tree, q_rand, step)
        if state == _TRAPPED:
            continue
        gap = float(np.linalg.norm(problem.goal - tree.q[j]))
        if gap < 1e-12:
            return Outcome(PlanStatus.EXACT, tree.branch(j), "the tree reached the goal", _stats(problem, it, tree.n), _graph(tree))
        if gap <= step and v.edge(tree.q[j], problem.goal, da=tree.d[j], db=ends[1]).free:
            path = np.vstack([tree.branch(j), problem.goal])
            return Outcome(PlanStatus.EXACT, path, "the tree reached the goal", _stats(problem, it, tree.n + 1), _graph(tree))
    return _timeout(problem, tree, it, approximate)


def _timeout(problem: Problem, tree: Tree, it: int, approximate: bool) -> Outcome:
    stats = _stats(problem, it, tree.n)
    if approximate and tree.n > 1:
        i = tree.nearest(problem.goal)
        gap = float(np.linalg.norm(problem.goal - tree.q[i]))
        stats["goal_gap"] = gap
        return Outcome(PlanStatus.APPROXIMATE, tree.branch(i),
                       f"time limit reached; the path ends {gap:.4g} from the goal", stats, _graph(tree))
    return Outcome(PlanStatus.TIMEOUT, None, f"the goal was not reached within the time limit of {problem.time_limit:g} s",
                   stats, _graph(tree))


def rrt_star(problem: Problem, *, range: float | None = None, goal_bias: float = 0.05,  # noqa: A002
             max_nodes: int = 1500, approximate: bool = False) -> Outcome:
    """RRT* (asymptotically optimal in path length) until ``max_nodes`` or the time limit.

    Returns the shortest certified path found (EXACT once any path exists).
    """
    ends = _endpoints(problem)
    if isinstance(ends, Outcome):
        return ends
    step = problem.range if range is None else float(range)
    v = problem.validity
    straight = _straight_edge(problem, ends)
    if straight is not None:
        return straight
    d = problem.dof
    volume = float(np.prod(problem.upper - problem.lower))
    unit_ball = math.pi ** (d / 2) / math.gamma(d / 2 + 1)
    gamma = 2.0 * ((1 + 1 / d) * volume / unit_ball) ** (1 / d)
    tree = Tree(problem.start, ends[0])
    goal_links: dict[int, float] = {}        # node -> length of its certified edge to the goal
    it = 0
    while not problem.expired() and tree.n < max_nodes:
        it += 1
        q_rand = problem.goal if problem.rng.random() < goal_bias else problem.samples.next()
        i = tree.nearest(q_rand)
        diff = q_rand - tree.q[i]
        dist = float(np.sqrt(diff @ diff))
        if dist < 1e-12:
            continue
        q_new = q_rand if dist <= step else tree.q[i] + diff * (step / dist)
        d_new = v.distances(q_new[None])[0]
        if d_new.min() <= v.margin:
            continue
        radius = min(gamma * (math.log(tree.n + 1) / (tree.n + 1)) ** (1 / d), step)
        near = np.union1d(tree.near(q_new, radius), [i])
        lengths = np.linalg.norm(tree.q[near] - q_new, axis=1)
        order = np.argsort(tree.cost[near] + lengths)
        parent = -1
        for o in order:                       # cheapest certified parent first
            k = int(near[o])
            if v.edge(tree.q[k], q_new, da=tree.d[k], db=d_new).free:
                parent, plen = k, float(lengths[o])
                break
        if parent < 0:
            continue
        j = tree.add(q_new, d_new, parent, tree.cost[parent] + plen)
        for o, kk in enumerate(near.tolist()):   # rewire through the new node
            k = int(kk)
            if k == parent:
                continue
            new_cost = tree.cost[j] + float(lengths[o])
            if new_cost + 1e-12 < tree.cost[k] and v.edge(q_new, tree.q[k], da=d_new, db=tree.d[k]).free:
                delta = tree.cost[k] - new_cost
                tree.parent[k] = j
                _lower_costs(tree, k, delta)
        gap = float(np.linalg.norm(problem.goal - q_new))
        if gap <= step and v.edge(q_new, problem.goal, da=d_new, db=ends[1]).free:
            goal_links[j] = gap
    stats = _stats(problem, it, tree.n)
    if goal_links:
        best = min(goal_links, key=lambda k: tree.cost[k] + goal_links[k])
        path = np.vstack([tree.branch(best), problem.goal])
        stats["best_cost"] = float(tree.cost[best] + goal_links[best])
        why = "node budget used" if tree.n >= max_nodes else "time limit reached"
        return Outcome(PlanStatus.EXACT, path, f"best of {len(goal_links)} goal connections ({why})", stats, _graph(tree))
    return _timeout(problem, tree, it, approximate)


def _lower_costs(tree: Tree, root: int, delta: float) -> None:
    """Subtract ``delta`` from the cost of ``root`` and of all its descendants."""
    frontier = np.array([root])
    parents = tree.parent[: tree.n]
    while frontier.size:
        tree.cost[frontier] -= delta
        frontier = np.flatnonzero(np.isin(parents, frontier))
