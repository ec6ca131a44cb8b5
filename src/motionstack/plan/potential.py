"""Artificial potential field planner with local-minimum detection and random-walk escape.

[Rocco, p. 30]: descend ``U = U_att + U_rep`` along ``−∇U`` in C-space, with

* attractive: paraboloid ``½·k_att·|q − g|²`` within ``d_star`` of the goal and conic
  ``k_att·d_star·|q − g| − ½·k_att·d_star²`` beyond (continuous gradient, bounded far away);
* repulsive: ``½·k_rep·(1/d − 1/rho0)²`` where the clearance ``d`` (the checker's distance,
  C-space or metres for an arm) is below the influence distance ``rho0``, else 0.

The gradient is a central finite difference (one batch of 2·dof evaluations). Each step
has a fixed length ``step`` along the normalised descent direction and is a certified
edge. A **local minimum** is declared when the last ``window`` steps moved the
configuration less than ``2·step`` net, or when no shortened step can be certified;
the planner then takes a **random walk** of ``walk`` certified random steps (Barraquand &
Latombe's randomized path planner), doubling the walk each time the descent falls back
into a minimum already visited. The path is every configuration visited (all edges
certified); :func:`plan` shortcuts it.
"""

from __future__ import annotations

import numpy as np

from ..validation import FloatArray
from .problem import Problem
from .result import PlanStatus
from .rrt import _endpoints, _stats
from .tree import Outcome

__all__ = ["attractive", "potential_field", "repulsive"]


def attractive(Q: FloatArray, goal: FloatArray, k_att: float, d_star: float) -> FloatArray:
    """Paraboloid-then-conic attractive potential at configurations Q (N, dof), (N,)."""
    r = np.linalg.norm(Q - goal, axis=-1)
    return np.where(r <= d_star, 0.5 * k_att * r**2, k_att * d_star * r - 0.5 * k_att * d_star**2)


def repulsive(d: FloatArray, k_rep: float, rho0: float) -> FloatArray:
    """Repulsive potential of clearances ``d`` (N,): ``½·k_rep·(1/d − 1/rho0)²`` inside rho0."""
    dd = np.maximum(d, 1e-9)
    return np.where(dd < rho0, 0.5 * k_rep * (1.0 / dd - 1.0 / rho0) ** 2, 0.0)


def potential_field(problem: Problem, *, step: float | None = None, k_att: float = 1.0, k_rep: float = 1e-3,
                    rho0: float | None = None, d_star: float | None = None, window: int = 12,
                    walk: int = 20, max_steps: int = 200_000) -> Outcome:
    """Gradient descent on the potential with random-walk escapes (module docstring)."""
    ends = _endpoints(problem)
    if isinstance(ends, Outcome):
        return ends
    v = problem.validity
    diag = float(np.linalg.norm(problem.upper - problem.lower))
    step = 0.01 * diag if step is None else float(step)
    rho0 = 0.1 * diag if rho0 is None else float(rho0)
    d_star = 0.2 * diag if d_star is None else float(d_star)
    goal = problem.goal
    dof = problem.dof
    h = 1e-3 * step
    E = np.eye(dof) * h

    def field(q: FloatArray) -> tuple[float, FloatArray]:
        Q = np.vstack([q, q + E, q - E])
        U = attractive(Q, goal, k_att, d_star) + repulsive(v.clearance(Q), k_rep, rho0)
        return float(U[0]), (U[1: dof + 1] - U[dof + 1:]) / (2 * h)

    q = problem.start.copy()
    d_q = ends[0]
    visited = [q.copy()]
    minima: list[FloatArray] = []
    walk_len = walk
    escapes = 0
    n_steps = 0
    while n_steps < max_steps:
        if problem.expired():
            return Outcome(PlanStatus.TIMEOUT, None, f"the goal was not reached within {problem.time_limit:g} s "
                           f"({escapes} random-walk escapes)", _stats(problem, n_steps, len(visited)) | {"escapes": escapes})
        gap = float(np.linalg.norm(goal - q))
        if gap <= step and v.edge(q, goal, da=d_q, db=ends[1]).free:
            visited.append(goal.copy())
            path = np.array(visited)
            stats = _stats(problem, n_steps, len(visited)) | {"escapes": escapes, "minima": len(minima)}
            return Outcome(PlanStatus.EXACT, path, f"descended to the goal ({escapes} random-walk escapes)", stats,
                           (path, np.column_stack([np.arange(len(path) - 1), np.arange(1, len(path))])))
        _, grad = field(q)
        g = float(np.linalg.norm(grad))
        stuck = g < 1e-12
        if not stuck:
            moved = False
            length = step
            for _ in range(4):                 # shorten the step if its edge cannot be certified
                q_new = np.clip(q - grad / g * length, problem.lower, problem.upper)
                d_new = v.distances(q_new[None])[0]
                if d_new.min() > v.margin and v.edge(q, q_new, da=d_q, db=d_new).free:
                    q, d_q, moved = q_new, d_new, True
                    break
                length *= 0.5
            n_steps += 1
            stuck = not moved
            if moved:
                visited.append(q.copy())
            if not stuck and len(visited) > window:
                stuck = float(np.linalg.norm(visited[-1] - visited[-1 - window])) < 2 * step
        if not stuck:
            continue
        # local minimum: remember it, lengthen the walk when it is a known one
        if any(float(np.linalg.norm(q - m)) < 4 * step for m in minima):
            walk_len *= 2
        else:
            minima.append(q.copy())
        escapes += 1
        taken = 0
        tries = 0
        while taken < walk_len and tries < 4 * walk_len:
            tries += 1
            u = problem.rng.normal(size=dof)
            q_new = np.clip(q + u / np.linalg.norm(u) * step, problem.lower, problem.upper)
            d_new = v.distances(q_new[None])[0]
            if d_new.min() > v.margin and v.edge(q, q_new, da=d_q, db=d_new).free:
                q, d_q = q_new, d_new
                visited.append(q.copy())
                taken += 1
        n_steps += taken
    return Outcome(PlanStatus.TIMEOUT, None, f"step budget {max_steps} used without reaching the goal",
                   _stats(problem, n_steps, len(visited)) | {"escapes": escapes})
