"""Exact signed distances in configuration space: boxes, balls and 2-D polygons.

The robot is a point ``q``; the distance from ``q`` to an obstacle is Euclidean in joint
units, negative inside (minus the depth). Everything is vectorised over the N query
configurations and the obstacles (no Python loop over samples).

:class:`CSpaceChecker` implements :class:`motionstack.plan.Checker`: its distances are
exact (``distance_bound = "exact"``) and it offers the compiled point-robot kernel
(:class:`~motionstack.plan.point_kernel.PointKernel`).
"""

from __future__ import annotations

import numpy as np

from ..validation import FloatArray
from .checker import CompiledKernel, DistanceBound
from .obstacles import CBall, CBox, CPolygon
from .point_kernel import PointKernel

__all__ = ["DISTANCE_CAP", "CSpaceChecker", "box_distances", "polygon_distances"]

#: Distance reported when there is no obstacle at all (joint units or m): finite, large.
DISTANCE_CAP = 1.0e6


def box_distances(Q: FloatArray, lower: FloatArray, upper: FloatArray) -> FloatArray:
    """Signed distance from each of N points to each of B boxes, shape (N, B).

    Outside: the Euclidean distance to the box; inside: minus the distance to its surface.
    """
    lo = lower[None, :, :]
    hi = upper[None, :, :]
    q = Q[:, None, :]
    gap = np.maximum(np.maximum(lo - q, q - hi), 0.0)
    outside = np.sqrt(np.einsum("nbd,nbd->nb", gap, gap))
    depth = np.min(np.minimum(q - lo, hi - q), axis=2)
    return np.where(depth > 0.0, -depth, outside)


def ball_distances(Q: FloatArray, centers: FloatArray, radii: FloatArray) -> FloatArray:
    """Signed distance from N points to B balls, shape (N, B)."""
    diff = Q[:, None, :] - centers[None, :, :]
    return np.sqrt(np.einsum("nbd,nbd->nb", diff, diff)) - radii[None, :]


def polygon_distances(Q: FloatArray, a: FloatArray, b: FloatArray, starts: np.ndarray) -> FloatArray:
    """Signed distance from N 2-D points to P polygons given by their edges.

    Parameters
    ----------
    Q : ndarray, shape (N, 2)
    a, b : ndarray, shape (E, 2)
        Edge start and end points of all polygons, polygon after polygon.
    starts : ndarray of int, shape (P,)
        Index of each polygon's first edge in ``a``/``b``.

    Returns
    -------
    ndarray, shape (N, P)
        Distance to the boundary, negative inside (crossing-number test).
    """
    ab = b - a                                                   # (E, 2)
    ap = Q[:, None, :] - a[None, :, :]                           # (N, E, 2)
    denom = np.maximum(np.einsum("ed,ed->e", ab, ab), 1e-300)
    t = np.clip(np.einsum("ned,ed->ne", ap, ab) / denom, 0.0, 1.0)
    closest = a[None] + t[..., None] * ab[None]
    diff = Q[:, None, :] - closest
    d_edge = np.sqrt(np.einsum("ned,ned->ne", diff, diff))
    d = np.minimum.reduceat(d_edge, starts, axis=1)
    y = Q[:, 1:2]
    x = Q[:, 0:1]
    straddle = (a[None, :, 1] > y) != (b[None, :, 1] > y)
    dy = np.where(ab[:, 1] == 0.0, 1.0, ab[:, 1])
    x_cross = a[None, :, 0] + (y - a[None, :, 1]) * (ab[None, :, 0] / dy[None, :])
    crossing = straddle & (x < x_cross)
    inside = (np.add.reduceat(crossing.astype(np.int64), starts, axis=1) % 2) == 1
    return np.where(inside, -d, d)


class CSpaceChecker:
    """Signed distance of C-space points to the obstacles of a C-space scene.

    One "body" (the point): :meth:`distances` has shape (N, 1) and
    :meth:`motion_bound` of a step ``dq`` is ``|dq|`` — the C-space distance, which bounds
    how far the point can move along a straight edge. The distances are exact, and the
    checker offers the compiled point-robot kernel (:attr:`kernel`).
    """

    n_bodies = 1
    body_names = ("point",)
    distance_bound: DistanceBound = "exact"

    def __init__(self, obstacles: tuple, dof: int) -> None:
        self.dof = dof
        boxes = [o for o in obstacles if isinstance(o, CBox)]
        balls = [o for o in obstacles if isinstance(o, CBall)]
        polys = [o for o in obstacles if isinstance(o, CPolygon)]
        self.box_lower = np.array([o.lower for o in boxes]).reshape(-1, dof)
        self.box_upper = np.array([o.upper for o in boxes]).reshape(-1, dof)
        self.ball_center = np.array([o.center for o in balls]).reshape(-1, dof)
        self.ball_radius = np.array([o.radius for o in balls], dtype=float)
        if polys:
            self.poly_a = np.concatenate([p.vertices for p in polys])
            self.poly_b = np.concatenate([np.roll(p.vertices, -1, axis=0) for p in polys])
            self.poly_starts = np.cumsum([0] + [len(p.vertices) for p in polys[:-1]]).astype(np.intp)
        else:
            self.poly_a = self.poly_b = np.zeros((0, 2))
            self.poly_starts = np.zeros(0, dtype=np.intp)
        self.obstacle_count = len(obstacles)
        ends = np.append(self.poly_starts[1:], self.poly_a.shape[0]).astype(np.intp) if self.poly_starts.size \
            else np.zeros(0, dtype=np.intp)
        #: The compiled point-robot kernel over these obstacles (:class:`motionstack.plan.CompiledKernel`).
        self.kernel: CompiledKernel | None = PointKernel((
            self.box_lower, self.box_upper, self.ball_center, self.ball_radius, self.poly_a, self.poly_b,
            self.poly_starts.astype(np.intp), ends))

    def obstacle_distances(self, Q: FloatArray) -> FloatArray:
        """Signed distance of N points to every obstacle (boxes, balls, polygons), (N, M)."""
        parts = [np.zeros((Q.shape[0], 0))]
        if self.box_lower.shape[0]:
            parts.append(box_distances(Q, self.box_lower, self.box_upper))
        if self.ball_center.shape[0]:
            parts.append(ball_distances(Q, self.ball_center, self.ball_radius))
        if self.poly_starts.shape[0]:
            parts.append(polygon_distances(Q, self.poly_a, self.poly_b, self.poly_starts))
        return np.concatenate(parts, axis=1)

    def distances(self, Q: FloatArray) -> FloatArray:
        """Signed distance of N points to the nearest obstacle, shape (N, 1)."""
        D = self.obstacle_distances(Q)
        if D.shape[1] == 0:
            return np.full((Q.shape[0], 1), DISTANCE_CAP)
        return np.minimum(D.min(axis=1, keepdims=True), DISTANCE_CAP)

    def motion_bound(self, dQ: FloatArray) -> FloatArray:
        """Largest displacement of the point along steps ``dQ`` (N, dof): ``|dq|``, (N, 1)."""
        return np.sqrt(np.einsum("nd,nd->n", dQ, dQ))[:, None]
