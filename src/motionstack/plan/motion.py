"""Certified motion validity: an edge is free when a conservative bound proves it.

For a straight C-space edge ``q(s) = qa + s·(qb − qa)``, ``s ∈ [0, 1]``, and a body whose
points move at most ``L`` over the whole edge (the checker's :meth:`motion_bound`), the
body's distance to the obstacles obeys ``d(s) ≥ max(d_a − s·L, d_b − (1 − s)·L)``. So
when ``d_a + d_b − L > 2·margin`` for every body, the whole edge keeps at least the
**certified clearance** ``c = min_b (d_a + d_b − L)/2`` (the worst case sits where both
bounds meet). Otherwise the edge is bisected and both halves are certified in turn
(vectorised: every pending sub-edge of a level is evaluated in one batch); a midpoint
that is not free, or a sub-edge shorter than :data:`MIN_STEP` that still cannot be
certified, makes the edge invalid; so does an edge that would need more than
:data:`MAX_EVALUATIONS` evaluations (the bisection tree of an edge that grazes an
obstacle grows without bound). Samples alone never make an edge valid.

The argument holds for any lower bound of the distance as well as for the distance
itself, so a checker that declares ``distance_bound = "lower_bound"``
(:class:`motionstack.plan.Checker`) certifies edges the same way; only a verdict of
*not free* means less with it — not certified, rather than in contact
(:attr:`Validity.exact`). A checker's compiled kernel, when it offers one, runs the same
bisection (:meth:`motionstack.plan.CompiledKernel.certify`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InvalidInput
from ..validation import FloatArray
from .checker import Checker, CompiledKernel, validate_checker

__all__ = ["MAX_EVALUATIONS", "MIN_STEP", "EdgeCheck", "Validity", "dense_min_distance"]

#: Shortest sub-edge (C-space norm, joint units) the bisection splits further.
MIN_STEP = 1e-9
#: Most distance evaluations spent on one edge; an edge that needs more is declared not
#: free (sound, not complete: it grazes an obstacle over a long stretch).
MAX_EVALUATIONS = 1000


@dataclass(frozen=True, slots=True)
class EdgeCheck:
    """Outcome of certifying one edge: free or not, its certified clearance, the work done."""

    free: bool
    clearance: float
    evaluations: int


class Validity:
    """Configuration and edge validity of a scene, with the work counters planners report.

    Parameters
    ----------
    checker : Checker
        Any :class:`motionstack.plan.Checker`: ``distances(Q) -> (N, bodies)``,
        ``motion_bound(dQ) -> (N, bodies)``, its ``distance_bound`` and its ``kernel``.
    lower, upper : ndarray, shape (dof,)
        C-space bounds; configurations outside are invalid.
    margin : float
        Required clearance (joint units or m).
    compiled : bool, optional
        Use the checker's compiled kernel (default: whenever it offers one, i.e.
        ``checker.kernel is not None``); False forces the numpy reference path.

    Raises
    ------
    InvalidInput
        ``checker`` does not implement the protocol, or ``compiled=True`` for a checker
        without a kernel.
    """

    def __init__(self, checker: Checker, lower: FloatArray, upper: FloatArray, *, margin: float = 0.0,
                 compiled: bool | None = None) -> None:
        self.checker = validate_checker(checker)
        self.lower = np.asarray(lower, dtype=float)
        self.upper = np.asarray(upper, dtype=float)
        self.margin = float(margin)
        self.dof = self.lower.shape[0]
        self.state_checks = 0
        self.edge_checks = 0
        if compiled and checker.kernel is None:
            raise InvalidInput(f"`compiled=True` needs a checker with a compiled kernel; {type(checker).__name__} "
                               "offers none (`kernel` is None) — leave `compiled` unset")
        #: The compiled kernel in use (the checker's, unless ``compiled=False``), or None.
        self.kernel: CompiledKernel | None = None if compiled is False else checker.kernel
        self.compiled = self.kernel is not None

    @property
    def exact(self) -> bool:
        """Whether the checker's distances are exact (else a certified lower bound): a
        configuration within the margin is then in contact, not only uncertified."""
        return self.checker.distance_bound == "exact"

    def distances(self, Q: FloatArray) -> FloatArray:
        """Per-body signed distances of configurations Q (N, dof): (N, bodies)."""
        Q = np.atleast_2d(Q)
        self.state_checks += Q.shape[0]
        if self.kernel is not None and Q.shape[0] <= 64:
            return self.kernel.distances(Q)
        return self.checker.distances(Q)

    def clearance(self, Q: FloatArray) -> FloatArray:
        """Smallest body distance of each configuration, (N,); −inf-free: out of bounds → −1."""
        Q = np.atleast_2d(Q)
        d = self.distances(Q).min(axis=1)
        inside = np.all((Q >= self.lower) & (Q <= self.upper), axis=1)
        return np.where(inside, d, -1.0)

    def free(self, Q: FloatArray) -> np.ndarray:
        """Whether each configuration is free (inside the bounds, clearance > margin)."""
        return self.clearance(Q) > self.margin

    def edge(self, qa: FloatArray, qb: FloatArray, *, da: FloatArray | None = None,
             db: FloatArray | None = None) -> EdgeCheck:
        """Certify the straight edge qa → qb (see module docstring).

        ``da``, ``db`` are the per-body distances at the ends (computed when None).
        """
        return self.edges(np.atleast_2d(qa), np.atleast_2d(qb),
                          DA=None if da is None else np.atleast_2d(da),
                          DB=None if db is None else np.atleast_2d(db))[0]

    def edges(self, QA: FloatArray, QB: FloatArray, *, DA: FloatArray | None = None,
              DB: FloatArray | None = None) -> list[EdgeCheck]:
        """Certify M edges at once; returns one :class:`EdgeCheck` per edge."""
        M = QA.shape[0]
        if self.compiled:
            return self._edges_compiled(QA, QB, DA, DB)
        self.edge_checks += M
        evals = np.zeros(M, dtype=np.int64)
        if DA is None:
            DA = self.distances(QA)
            evals += 1
        if DB is None:
            DB = self.distances(QB)
            evals += 1
        free = np.ones(M, dtype=bool)
        clear = np.full(M, np.inf)
        ends_ok = (DA.min(axis=1) > self.margin) & (DB.min(axis=1) > self.margin)
        free &= ends_ok
        # pending sub-edges: owner edge, endpoints and their distances
        owner = np.flatnonzero(ends_ok)
        a, b, da, db = QA[owner], QB[owner], DA[owner], DB[owner]
        m2 = 2.0 * self.margin
        while owner.size:
            L = self.checker.motion_bound(b - a)                     # (P, bodies)
            slack = da + db - L
            ok = np.all(slack > m2, axis=1)
            c = 0.5 * slack.min(axis=1)
            np.minimum.at(clear, owner[ok], c[ok])
            split = ~ok & free[owner]
            if not split.any():
                break
            a, b, da, db, owner = a[split], b[split], da[split], db[split], owner[split]
            step = np.sqrt(np.einsum("pd,pd->p", b - a, b - a))
            tiny = (step < MIN_STEP) | (evals[owner] >= MAX_EVALUATIONS)
            free[owner[tiny]] = False
            keep = ~tiny
            a, b, da, db, owner = a[keep], b[keep], da[keep], db[keep], owner[keep]
            if not owner.size:
                break
            mid = 0.5 * (a + b)
            dm = self.distances(mid)
            np.add.at(evals, owner, 1)
            hit = dm.min(axis=1) <= self.margin
            free[owner[hit]] = False
            live = ~hit & free[owner]
            a, b, da, db, mid, dm, owner = a[live], b[live], da[live], db[live], mid[live], dm[live], owner[live]
            a = np.concatenate([a, mid])
            b = np.concatenate([mid, b])
            da, db = np.concatenate([da, dm]), np.concatenate([dm, db])
            owner = np.concatenate([owner, owner])
        return [EdgeCheck(bool(f), float(c) if f else 0.0, int(e)) for f, c, e in zip(free, clear, evals, strict=True)]

    def _edges_compiled(self, QA: FloatArray, QB: FloatArray, DA: FloatArray | None,
                        DB: FloatArray | None) -> list[EdgeCheck]:
        M = QA.shape[0]
        self.edge_checks += M
        extra = 0
        if DA is None:
            DA = self.distances(QA)
            extra += 1
        if DB is None:
            DB = self.distances(QB)
            extra += 1
        free, clear, evals = self.kernel.certify(QA, QB, DA, DB, self.margin)
        self.state_checks += int(evals.sum())
        return [EdgeCheck(bool(f), float(c), int(e) + extra) for f, c, e in zip(free, clear, evals, strict=True)]

    def path(self, path: FloatArray) -> EdgeCheck:
        """Certify a whole polyline (n, dof): free when every edge is; clearance the least."""
        P = np.atleast_2d(path)
        if P.shape[0] == 1:
            d = float(self.clearance(P)[0])
            return EdgeCheck(d > self.margin, d if d > self.margin else 0.0, 1)
        checks = self.edges(P[:-1], P[1:])
        free = all(c.free for c in checks)
        return EdgeCheck(free, min(c.clearance for c in checks) if free else 0.0, sum(c.evaluations for c in checks))


def dense_min_distance(validity: Validity, path: FloatArray, step: float) -> float:
    """Smallest clearance over samples every ``step`` (joint units) along a polyline.

    An independent, sampling-only re-check of a planned path (for tests and benchmarks):
    it can miss a thin obstacle between samples, the certified check cannot.
    """
    P = np.atleast_2d(path)
    if P.shape[0] == 1:
        return float(validity.clearance(P)[0])
    seg = np.linalg.norm(np.diff(P, axis=0), axis=1)
    counts = np.maximum(np.ceil(seg / step).astype(int), 1)
    idx = np.repeat(np.arange(seg.shape[0]), counts)
    s = (np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)) / np.repeat(counts, counts)
    Q = P[idx] + s[:, None] * (P[idx + 1] - P[idx])
    Q = np.vstack([Q, P[-1:]])
    return float(validity.clearance(Q).min())
