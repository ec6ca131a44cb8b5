"""The grid planner of [Chowdhury, Q. 4]: potential values, a binary-searched
threshold and recursive midpoints.

On a grid of cells over the C-space bounds, every free cell gets

    U(c) = α / D(c, start) + α / D(c, end) − β / D(c, obstacles)

The source's text reads "U_Start + U_End U_Obs" (the operator is lost in extraction) and
a literal reading gives ``+ β/D(c,obs)``; we take the sign that makes its described behaviour
true — a larger β keeps the path *farther* from obstacles, cells are preferred by a
*high* value — i.e. obstacles lower the value. The planner binary-searches the largest
threshold ``T`` for which the end is reachable from the start (breadth-first, here
connected-component labelling) through cells valued ≥ ``T``; the cell holding ``T`` is
the **midpoint** the path must pass; the cells valued ≥ ``T`` without the midpoint fall into a start cluster
and an end cluster, and the search recurses on (start, midpoint) in the first and
(midpoint, end) in the second until the endpoints see each other by a certified straight
edge. When a cluster cannot be split any more, the breadth-first cell path finishes it.

Cells count as free only when their centre's clearance exceeds half the cell diagonal
(the whole cell is free), so every edge between neighbouring free cells certifies.
"""

from __future__ import annotations

from collections import deque

import numpy as np
from scipy import ndimage

from ..errors import InvalidInput
from ..validation import FloatArray
from .problem import Problem
from .result import PlanStatus
from .rrt import _endpoints, _stats
from .tree import Outcome

__all__ = ["grid_planner", "grid_potential"]

_MAX_CELLS = 2_000_000


def grid_potential(centres: FloatArray, a: FloatArray, b: FloatArray, d_obs: FloatArray, *,
                   alpha: float, beta: float, floor: float) -> FloatArray:
    """The cell values of [Chowdhury, Q. 4], ``α/D(c,a) + α/D(c,b) − β/D(c,obs)``, distances floored at ``floor``."""
    da = np.maximum(np.linalg.norm(centres - a, axis=-1), floor)
    db = np.maximum(np.linalg.norm(centres - b, axis=-1), floor)
    return alpha / da + alpha / db - beta / np.maximum(d_obs, floor)


class _Grid:
    def __init__(self, problem: Problem, resolution: int) -> None:
        dof = problem.dof
        self.shape = (resolution,) * dof
        if resolution ** dof > _MAX_CELLS:
            raise InvalidInput(f"`resolution` {resolution} gives {resolution ** dof} cells in {dof} dimensions; "
                               f"the grid planner allows {_MAX_CELLS} — lower it")
        self.lower, self.upper = problem.lower, problem.upper
        self.cell = (self.upper - self.lower) / resolution
        axes = [self.lower[i] + (np.arange(resolution) + 0.5) * self.cell[i] for i in range(dof)]
        self.centres = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)        # shape + (dof,)
        flat = self.centres.reshape(-1, dof)
        self.d_obs = problem.validity.clearance(flat).reshape(self.shape)
        self.half_diag = 0.5 * float(np.linalg.norm(self.cell))
        self.free = self.d_obs > problem.validity.margin + self.half_diag
        self.structure = np.ones((3,) * dof, dtype=bool)

    def index(self, q: FloatArray) -> tuple[int, ...]:
        i = np.floor((q - self.lower) / self.cell).astype(int)
        return tuple(int(x) for x in np.clip(i, 0, np.array(self.shape) - 1))

    def connected(self, mask: np.ndarray, a: tuple[int, ...], b: tuple[int, ...]) -> tuple[bool, np.ndarray]:
        labels, _ = ndimage.label(mask, structure=self.structure)
        return bool(labels[a] != 0 and labels[a] == labels[b]), labels

    def bfs(self, mask: np.ndarray, a: tuple[int, ...], b: tuple[int, ...]) -> list[tuple[int, ...]] | None:
        """Breadth-first cell path from a to b through ``mask`` (8-/26-connected)."""
        offsets = [o for o in np.ndindex(*(3,) * len(self.shape)) if any(x != 1 for x in o)]
        offsets = [tuple(x - 1 for x in o) for o in offsets]
        prev = {a: None}
        queue = deque([a])
        while queue:
            c = queue.popleft()
            if c == b:
                out = [c]
                while prev[out[-1]] is not None:
                    out.append(prev[out[-1]])
                return out[::-1]
            for o in offsets:
                n = tuple(ci + oi for ci, oi in zip(c, o, strict=True))
                if n in prev or any(x < 0 or x >= s for x, s in zip(n, self.shape, strict=True)) or not mask[n]:
                    continue
                prev[n] = c
                queue.append(n)
        return None


def grid_planner(problem: Problem, *, resolution: int | None = None, alpha: float = 1.0, beta: float = 1.0,
                 max_depth: int = 40) -> Outcome:
    """The grid planner of [Chowdhury, Q. 4] (module docstring). ``resolution`` cells per axis (default 100 in
    2-D, 40 in 3-D); C-spaces of up to 4 dimensions."""
    if problem.dof > 4:
        raise InvalidInput(f"the grid planner handles C-spaces of up to 4 dimensions, this one has {problem.dof}")
    res = resolution if resolution is not None else {1: 1000, 2: 100, 3: 40, 4: 20}[problem.dof]
    if isinstance(res, bool) or not isinstance(res, int) or res < 2:
        raise InvalidInput(f"`resolution` must be an integer ≥ 2 cells per axis, got {resolution!r}")
    if not (alpha > 0 and beta >= 0):
        raise InvalidInput(f"`alpha` must be > 0 and `beta` ≥ 0, got {alpha!r}, {beta!r}")
    ends = _endpoints(problem)
    if isinstance(ends, Outcome):
        return ends
    v = problem.validity
    grid = _Grid(problem, res)
    s_cell, e_cell = grid.index(problem.start), grid.index(problem.goal)
    mask0 = grid.free.copy()
    mask0[s_cell] = mask0[e_cell] = True
    ok, _ = grid.connected(mask0, s_cell, e_cell)
    graph = (grid.centres[grid.free], np.zeros((0, 2), dtype=np.intp))
    if not ok:
        return Outcome(PlanStatus.INFEASIBLE, None,
                       f"start and goal are not connected through the free cells of a {res}-per-axis grid",
                       _stats(problem, 0, int(grid.free.sum())), graph)
    counters = {"searches": 0, "midpoints": 0}

    def find_path(a: FloatArray, b: FloatArray, mask: np.ndarray, depth: int) -> list[FloatArray] | None:
        if problem.expired():
            return None
        if v.edge(a, b).free:
            return [a, b]
        ca, cb = grid.index(a), grid.index(b)
        m = mask.copy()
        m[ca] = m[cb] = True
        U = grid_potential(grid.centres, a, b, grid.d_obs, alpha=alpha, beta=beta, floor=grid.half_diag)
        values = np.sort(U[m])[::-1]                     # descending: A of the source's pseudo-code
        lo, hi = 0, values.shape[0] - 1                  # connected at values[hi] (all cells)
        while lo < hi:                                   # smallest index (largest T) that connects
            mid = (lo + hi) // 2
            counters["searches"] += 1
            if grid.connected(m & (U >= values[mid]), ca, cb)[0]:
                hi = mid
            else:
                lo = mid + 1
        T = values[hi]
        _, labels = grid.connected(m & (U >= T), ca, cb)
        cand = np.argwhere((labels == labels[ca]) & (U == T))
        mcell = tuple(int(x) for x in cand[0]) if cand.shape[0] else ca
        if depth >= max_depth or mcell in (ca, cb):
            cells = grid.bfs(m, ca, cb)
            if cells is None:
                return None
            pts = [a] + [grid.centres[c] for c in cells[1:-1]] + [b]
            return pts
        counters["midpoints"] += 1
        q_mid = grid.centres[mcell]
        # the clusters: cells valued ≥ T connected to each end once the midpoint is removed
        # (with ties at T the two may coincide; the recursion still progresses)
        rest = m & (U >= T)
        rest[mcell] = False
        above, _ = ndimage.label(rest, structure=grid.structure)
        first = (above == above[ca]) & (above != 0)
        second = (above == above[cb]) & (above != 0)
        first[mcell] = second[mcell] = True
        first[ca] = second[cb] = True
        left = find_path(a, q_mid, first, depth + 1)
        right = find_path(q_mid, b, second, depth + 1) if left is not None else None
        if left is None or right is None:
            return None
        return left + right[1:]

    pts = find_path(problem.start, problem.goal, mask0, 0)
    stats = _stats(problem, counters["searches"], int(grid.free.sum())) | counters | {"resolution": res}
    if pts is None:
        if problem.expired():
            return Outcome(PlanStatus.TIMEOUT, None, f"time limit of {problem.time_limit:g} s reached", stats, graph)
        return Outcome(PlanStatus.INFEASIBLE, None, "a cluster split left the endpoints unconnected", stats, graph)
    path = np.array(pts)
    check = v.path(path)
    if not check.free:
        return Outcome(PlanStatus.INFEASIBLE, None, f"the {res}-per-axis grid is too coarse to certify the cell path "
                       "next to the start or goal — raise `resolution`", stats, graph)
    return Outcome(PlanStatus.EXACT, path, f"{counters['midpoints']} midpoints found by threshold search", stats, graph)
