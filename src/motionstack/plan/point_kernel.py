"""The compiled kernel of a point robot among C-space boxes, balls and polygons.

:class:`PointKernel` is the :class:`~motionstack.plan.CompiledKernel` that
:class:`~motionstack.plan.cspace_checker.CSpaceChecker` offers: it binds the obstacle
arrays once and runs the numba kernels of :mod:`motionstack.plan._kernels` (exact
distances, certified edges, the RRT-Connect loop), each tested against its numpy
reference.
"""

from __future__ import annotations

import numpy as np

from ..validation import FloatArray
from . import _kernels

__all__ = ["PointKernel"]


class PointKernel:
    """Compiled distances and certificates of one body, a point in C-space (one distance column).

    Parameters
    ----------
    arrays : tuple of ndarray
        Box lower and upper corners (B, dof), ball centres (C, dof) and radii (C,), polygon
        edge starts and ends (E, 2), each polygon's first and past-the-last edge (P,) — the
        layout of :func:`motionstack.plan._kernels.point_distance`.
    """

    __slots__ = ("arrays",)

    def __init__(self, arrays: tuple[np.ndarray, ...]) -> None:
        self.arrays = tuple(np.ascontiguousarray(x) for x in arrays)

    def warm_up(self) -> None:
        """Load (or compile) the kernels with the argument types the planners use."""
        _kernels.warm_up()

    def distances(self, Q: FloatArray) -> FloatArray:
        """Signed distance of each configuration (N, dof) to the nearest obstacle, (N, 1)."""
        return _kernels.distances_many(np.ascontiguousarray(Q, dtype=float), self.arrays)[:, None]

    def certify(self, QA: FloatArray, QB: FloatArray, DA: FloatArray, DB: FloatArray,
                margin: float) -> tuple[np.ndarray, FloatArray, np.ndarray]:
        """Certify M edges given their end distances (M, 1): (free, clearance, evaluations), each (M,)."""
        return _kernels.certify_many(np.ascontiguousarray(QA, dtype=float), np.ascontiguousarray(QB, dtype=float),
                                     np.ascontiguousarray(DA[:, 0]), np.ascontiguousarray(DB[:, 0]),
                                     float(margin), self.arrays)

    def rrt_connect_chunk(self, tq: FloatArray, td: FloatArray, tp: np.ndarray, n: np.ndarray, a: int,
                          samples: FloatArray, step: float, margin: float,
                          counters: np.ndarray) -> tuple[int, int, int, int, int]:
        """RRT-Connect iterations on ``samples`` (:meth:`motionstack.plan.CompiledKernel.rrt_connect_chunk`)."""
        return _kernels.rrt_connect_chunk(tq, td, tp, n, a, samples, step, margin, self.arrays, counters)

    def __repr__(self) -> str:
        return (f"PointKernel(boxes={self.arrays[0].shape[0]}, balls={self.arrays[2].shape[0]}, "
                f"polygons={self.arrays[6].shape[0]})")
