"""Path forms stacked into the per-stage rows of the reachability analysis.

Every second-order :class:`~motionstack.limits.PathForm` contributes one column per
component; a stage ``n`` (interval ``[s_n, s_{n+1}]``, constant ``u``, ``x`` linear in
``s``) carries each column three times — at ``s_n`` with ``(u, x)``, at the midpoint with
``x + Δu`` and at ``s_{n+1}`` with ``x + 2Δu`` (TOPP-RA's "interpolation" discretisation
plus the midpoint), so the constraints hold at both ends and the middle of every interval
and what is left between them is third order in the step.

The forms are given on the *fine* grid of ``2N + 1`` points (nodes at even indices,
midpoints at odd ones).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..limits import Constraint, PathForm
from ..validation import FloatArray

__all__ = ["StackedForms", "stack_forms"]


@dataclass(frozen=True, slots=True, eq=False)
class StackedForms:
    """Second-order path forms side by side: arrays (2N + 1, M) over the fine grid and columns."""

    forms: tuple[PathForm, ...]
    owner: np.ndarray        # (M,) index into forms
    component: np.ndarray    # (M,) component of that form (joint, 0-based)
    a: FloatArray
    b: FloatArray
    c: FloatArray
    lower: FloatArray
    upper: FloatArray
    power: FloatArray        # (M,)
    _cache: dict = field(default_factory=dict)

    @property
    def columns(self) -> int:
        return int(self.a.shape[1])

    def constraint_of(self, column: int) -> Constraint:
        return self.forms[int(self.owner[column])].constraint

    def label(self, column: int) -> str:
        """``'joint 2 acceleration'`` or ``'TCP speed'``."""
        con = self.constraint_of(column)
        joint = con.joint_number(int(self.component[column]))  # noqa: SLF001 - the layer's own numbering
        return con.quantity if joint is None else f"joint {joint} {con.quantity}"

    def rows(self, delta: FloatArray, *, factor: FloatArray | None = None
             ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """Stage rows ``L ≤ A u + B x ≤ H``, shape (N, 3M); ``factor`` (2N + 1, M) shrinks limits."""
        lower, upper = self.lower, self.upper
        if factor is not None:
            f = factor ** self.power
            lower, upper = lower * f, upper * f
        lo, hi = lower - self.c, upper - self.c
        first, mid, last = slice(0, -1, 2), slice(1, None, 2), slice(2, None, 2)
        key = id(delta)
        if self._cache.get("key") != key:
            d = delta[:, None]
            self._cache["AB"] = (
                np.ascontiguousarray(np.hstack([self.a[first], self.a[mid] + d * self.b[mid],
                                                self.a[last] + 2.0 * d * self.b[last]])),
                np.ascontiguousarray(np.hstack([self.b[first], self.b[mid], self.b[last]])))
            self._cache["key"] = key
        A, B = self._cache["AB"]
        L = np.hstack([lo[first], lo[mid], lo[last]])
        H = np.hstack([hi[first], hi[mid], hi[last]])
        return A, B, L, H

    def interval_peaks(self, u: FloatArray, x: FloatArray, *, factor: FloatArray | None = None) -> FloatArray:
        """Predicted largest ratio to the (shrunk) limit inside every interval, (N, M).

        The quadratic in ``λ ∈ [0, 1]`` through the values at the two nodes and the
        midpoint (exact there) is maximised in closed form: the overshoot between the
        collocation points, up to third order in the step.
        """
        lower, upper = self.lower, self.upper
        if factor is not None:
            f = factor ** self.power
            lower, upper = lower * f, upper * f
        xm = x[:-1] + (x[1:] - x[:-1]) * 0.5
        v = [self.a[k::2][:len(u)] * u[:, None] + self.b[k::2][:len(u)] * xx[:, None] + self.c[k::2][:len(u)]
             for k, xx in ((0, x[:-1]), (1, xm))]
        v.append(self.a[2::2] * u[:, None] + self.b[2::2] * x[1:, None] + self.c[2::2])
        v0, vm, v1 = v
        c1 = -3.0 * v0 + 4.0 * vm - v1
        c2 = 2.0 * v0 - 4.0 * vm + 2.0 * v1
        with np.errstate(divide="ignore", invalid="ignore"):
            lam = np.clip(np.where(c2 != 0.0, -c1 / (2.0 * c2), 0.0), 0.0, 1.0)
        vmax = np.maximum(np.maximum(v0, v1), v0 + c1 * lam + c2 * lam * lam)
        vmin = np.minimum(np.minimum(v0, v1), v0 + c1 * lam + c2 * lam * lam)
        up = np.minimum(np.minimum(upper[0:-1:2], upper[1::2]), upper[2::2])
        lo = np.maximum(np.maximum(lower[0:-1:2], lower[1::2]), lower[2::2])
        with np.errstate(divide="ignore", invalid="ignore"):
            r = np.maximum(np.where(np.isfinite(up) & (up > 0), vmax / up, 0.0),
                           np.where(np.isfinite(lo) & (lo < 0), vmin / lo, 0.0))
        return np.where(self.power == 2, np.sqrt(np.maximum(r, 0.0)), r)

    def node(self, row: int) -> int:
        """Fine-grid index offset (0, 1, 2) of a stage row: first node, midpoint, second node."""
        return row // self.columns

    def ratios(self, u: FloatArray, x: FloatArray) -> FloatArray:
        """Ratio to the limit of every column on every interval (worst of its two ends), (N, M)."""
        fine = self.a.shape[0]
        def at(sl: slice, xx: FloatArray) -> FloatArray:
            v = self.a[sl] * u[:, None] + self.b[sl] * xx[:, None] + self.c[sl]
            with np.errstate(divide="ignore", invalid="ignore"):
                up = np.where(np.isfinite(self.upper[sl]) & (self.upper[sl] > 0), v / self.upper[sl], 0.0)
                lo = np.where(np.isfinite(self.lower[sl]) & (self.lower[sl] < 0), v / self.lower[sl], 0.0)
            r = np.maximum(up, lo)
            return np.where(self.power == 2, np.sqrt(np.maximum(r, 0.0)), r)

        return np.maximum(at(slice(0, fine - 1, 2), x[:-1]), at(slice(2, fine, 2), x[1:]))


def stack_forms(forms: list[PathForm]) -> StackedForms:
    """Put the columns of ``forms`` (all second-order, same N) side by side."""
    owner = np.concatenate([np.full(f.a.shape[1], i) for i, f in enumerate(forms)])
    comp = np.concatenate([np.arange(f.a.shape[1]) for f in forms])
    power = np.concatenate([np.full(f.a.shape[1], float(f.power)) for f in forms])

    def cat(name: str) -> FloatArray:
        return np.hstack([np.asarray(getattr(f, name), dtype=float) for f in forms])

    return StackedForms(tuple(forms), owner, comp, cat("a"), cat("b"), cat("c"), cat("lower"), cat("upper"), power)
