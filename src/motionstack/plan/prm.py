"""Probabilistic roadmaps: PRM and lazy PRM.

PRM ([Rocco, p. 26]; Kavraki et al. 1996): uniform samples, kept when free,
each connected to its ``k`` nearest roadmap nodes by a certified straight edge; rounds of
samples are added until start and goal share a component, then the shortest roadmap path
is returned (Dijkstra). Everything per round is batched: the samples' validity, the
neighbour search and the edge certificates.

Lazy PRM (Bohlin & Kavraki 2000): the roadmap's edges are *not* checked when added; the
shortest candidate path is certified edge by edge, edges that fail are deleted and the
search repeated; more samples are added when start and goal fall apart.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components, dijkstra

from ..validation import FloatArray
from .problem import Problem
from .result import PlanStatus
from .rrt import _endpoints, _stats, _straight_edge
from .tree import Outcome

__all__ = ["lazy_prm", "prm"]


class _Roadmap:
    def __init__(self, start: FloatArray, goal: FloatArray, d_start: FloatArray, d_goal: FloatArray) -> None:
        self.q = np.stack([start, goal])
        self.d = np.stack([d_start, d_goal])
        self.edges = np.zeros((0, 2), dtype=np.intp)

    def add_nodes(self, Q: FloatArray, D: FloatArray) -> np.ndarray:
        first = self.q.shape[0]
        self.q = np.vstack([self.q, Q])
        self.d = np.vstack([self.d, D])
        return np.arange(first, self.q.shape[0])

    def candidates(self, new: np.ndarray, k: int) -> np.ndarray:
        """Pairs (i, j), i < j, from each new node to its k nearest other nodes, not yet edges."""
        diff = self.q[new][:, None, :] - self.q[None, :, :]
        d2 = np.einsum("nmd,nmd->nm", diff, diff)
        d2[np.arange(new.size), new] = np.inf
        kk = min(k, self.q.shape[0] - 1)
        nn = np.argpartition(d2, kk - 1, axis=1)[:, :kk]
        pairs = np.column_stack([np.repeat(new, kk), nn.ravel()])
        pairs = np.sort(pairs, axis=1)
        pairs = np.unique(pairs, axis=0)
        if self.edges.shape[0]:
            known = {tuple(e) for e in self.edges.tolist()}
            pairs = np.array([p for p in pairs.tolist() if tuple(p) not in known], dtype=np.intp).reshape(-1, 2)
        return pairs

    def graph(self, edges: np.ndarray) -> coo_matrix:
        n = self.q.shape[0]
        w = np.linalg.norm(self.q[edges[:, 0]] - self.q[edges[:, 1]], axis=1)
        w = np.maximum(w, 1e-15)
        return coo_matrix((np.concatenate([w, w]), (np.concatenate([edges[:, 0], edges[:, 1]]),
                                                    np.concatenate([edges[:, 1], edges[:, 0]]))), shape=(n, n)).tocsr()

    def shortest(self, edges: np.ndarray) -> list[int] | None:
        if not edges.shape[0]:
            return None
        _, pred = dijkstra(self.graph(edges), indices=0, return_predecessors=True)
        if pred[1] < 0:
            return None
        idx = [1]
        while idx[-1] != 0:
            idx.append(int(pred[idx[-1]]))
        return idx[::-1]


def _free_samples(problem: Problem, n: int) -> tuple[FloatArray, FloatArray]:
    Q = problem.samples.many(n)
    D = problem.validity.distances(Q)
    ok = D.min(axis=1) > problem.validity.margin
    return Q[ok], D[ok]


def prm(problem: Problem, *, samples: int = 100, k: int = 10, max_nodes: int = 20_000) -> Outcome:
    """PRM with rounds of ``samples`` samples, ``k`` nearest neighbours (module docstring)."""
    ends = _endpoints(problem)
    if isinstance(ends, Outcome):
        return ends
    v = problem.validity
    straight = _straight_edge(problem, ends)
    if straight is not None:
        return straight
    road = _Roadmap(problem.start, problem.goal, ends[0], ends[1])
    new = np.array([0, 1])
    rounds = 0
    while True:
        Q, D = _free_samples(problem, samples)
        new = np.concatenate([new, road.add_nodes(Q, D)]) if rounds == 0 else road.add_nodes(Q, D)
        rounds += 1
        pairs = road.candidates(new, k)
        if pairs.shape[0]:
            checks = v.edges(road.q[pairs[:, 0]], road.q[pairs[:, 1]], DA=road.d[pairs[:, 0]], DB=road.d[pairs[:, 1]])
            ok = np.array([c.free for c in checks])
            road.edges = np.vstack([road.edges, pairs[ok]])
        n = road.q.shape[0]
        if road.edges.shape[0]:
            _, labels = connected_components(road.graph(road.edges), directed=False)
            if labels[0] == labels[1]:
                idx = road.shortest(road.edges)
                stats = _stats(problem, rounds, n) | {"roadmap_edges": int(road.edges.shape[0])}
                return Outcome(PlanStatus.EXACT, road.q[idx], "start and goal share a roadmap component",
                               stats, (road.q, road.edges))
        if problem.expired() or n >= max_nodes:
            why = "time limit" if problem.expired() else f"node budget {max_nodes}"
            return Outcome(PlanStatus.TIMEOUT, None, f"start and goal not connected by the roadmap ({why})",
                           _stats(problem, rounds, n), (road.q, road.edges))


def lazy_prm(problem: Problem, *, samples: int = 100, k: int = 10, max_nodes: int = 20_000) -> Outcome:
    """Lazy PRM: certify only the edges of the current shortest candidate path."""
    ends = _endpoints(problem)
    if isinstance(ends, Outcome):
        return ends
    v = problem.validity
    road = _Roadmap(problem.start, problem.goal, ends[0], ends[1])
    candidate = np.array([[0, 1]], dtype=np.intp)        # the straight edge first
    status = np.zeros(1, dtype=np.int8)                  # 0 unknown, 1 certified, -1 invalid
    rounds = 0
    new = np.array([0, 1])
    while True:
        while True:
            alive = candidate[status >= 0]
            idx = road.shortest(alive)
            if idx is None:
                break
            path_pairs = np.sort(np.column_stack([idx[:-1], idx[1:]]), axis=1)
            lookup = {tuple(e): i for i, e in enumerate(candidate.tolist())}
            where = np.array([lookup[tuple(p)] for p in path_pairs.tolist()])
            unknown = where[status[where] == 0]
            if unknown.size:
                e = candidate[unknown]
                checks = v.edges(road.q[e[:, 0]], road.q[e[:, 1]], DA=road.d[e[:, 0]], DB=road.d[e[:, 1]])
                status[unknown] = np.where([c.free for c in checks], 1, -1)
            if np.all(status[where] == 1):
                stats = _stats(problem, rounds, road.q.shape[0]) | {"roadmap_edges": int(candidate.shape[0])}
                return Outcome(PlanStatus.EXACT, road.q[idx], "the shortest candidate path certified",
                               stats, (road.q, candidate[status >= 0]))
            if problem.expired():
                break
        if problem.expired() or road.q.shape[0] >= max_nodes:
            why = "time limit" if problem.expired() else f"node budget {max_nodes}"
            return Outcome(PlanStatus.TIMEOUT, None, f"no certified roadmap path ({why})",
                           _stats(problem, rounds, road.q.shape[0]), (road.q, candidate[status >= 0]))
        Q, D = _free_samples(problem, samples)
        added = road.add_nodes(Q, D)
        new = np.concatenate([new, added]) if rounds == 0 else added
        rounds += 1
        road.edges = candidate
        pairs = road.candidates(new, k)
        candidate = np.vstack([candidate, pairs])
        status = np.concatenate([status, np.zeros(pairs.shape[0], dtype=np.int8)])
