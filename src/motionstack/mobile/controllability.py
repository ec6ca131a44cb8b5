"""Accessibility of a driftless system q̇ = Σ gᵢ(q)uᵢ: Lie brackets, rank, holonomy verdict.

The Lie bracket ``[f, g](q) = ∂g/∂q·f(q) − ∂f/∂q·g(q)`` is computed two ways: symbolically
with sympy (:func:`lie_bracket`) and numerically at a configuration from finite differences
of the fields (:func:`lie_bracket_numeric`), the second a check on the first. The
accessibility distribution is filtered by bracket depth — the fields, then ``[gᵢ, gⱼ]``,
then ``[gᵢ, [gⱼ, gₖ]]`` … — until its rank reaches ``n`` or a depth adds nothing (the
distribution is then involutive). By Frobenius's theorem the ``k = n − m`` Pfaffian
constraints are all holonomic (integrable) iff the rank equals ``m``; the system is
completely nonholonomic (controllable, since driftless) iff the rank is ``n``.

[Chowdhury, Q. 3] finds rank 3 for the unicycle, 4 for the car-like vehicle (front- or
rear-driven) and 3 for the rhombic-like vehicle.

Examples
--------
>>> from motionstack.mobile import CarLike, accessibility
>>> r = accessibility(CarLike(wheelbase=1.0))
>>> (r.rank, r.dimension, r.holonomic, [b.name for b in r.brackets])
(4, 4, False, ['g1', 'g2', '[g1,g2]', '[g1,[g1,g2]]'])
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import FloatArray, as_float_array, as_positive_scalar
from .models import VehicleModel

__all__ = ["lie_bracket", "lie_bracket_numeric", "Bracket", "AccessibilityResult", "accessibility"]

_RANK_TOL = 1e-9


def lie_bracket(f: Any, g: Any, q: tuple[Any, ...]) -> Any:
    """Symbolic Lie bracket ``[f, g] = (∂g/∂q) f − (∂f/∂q) g`` of sympy column vectors."""
    import sympy as sp

    qv = sp.Matrix(q)
    return sp.simplify(g.jacobian(qv) * f - f.jacobian(qv) * g)


def lie_bracket_numeric(
    f: Callable[[FloatArray], FloatArray],
    g: Callable[[FloatArray], FloatArray],
    q: ArrayLike,
    *,
    step: float = 1e-6,
) -> FloatArray:
    """Numeric ``[f, g](q)`` from central differences of the fields (error O(step²)).

    ``f`` and ``g`` map a configuration (n,) to a vector (n,).
    """
    qq = as_float_array("q", q, ndim=1)
    h = as_positive_scalar("step", step)
    n = qq.size
    eye = np.eye(n) * h
    # Jacobian columns by central differences: J[:, j] = (F(q + h e_j) − F(q − h e_j)) / 2h
    jf = np.column_stack([(f(qq + eye[j]) - f(qq - eye[j])) / (2 * h) for j in range(n)])
    jg = np.column_stack([(g(qq + eye[j]) - g(qq - eye[j])) / (2 * h) for j in range(n)])
    return jg @ f(qq) - jf @ g(qq)


@dataclass(frozen=True, slots=True, eq=False)
class Bracket:
    """One field of the accessibility filtration: its name, depth, sympy expression and numeric form."""

    name: str
    depth: int
    expression: Any
    numeric: Callable[[FloatArray], FloatArray]

    def as_strings(self) -> list[str]:
        """The components as sympy strings (for JSON)."""
        return [str(c) for c in self.expression]


@dataclass(frozen=True, slots=True, eq=False)
class AccessibilityResult:
    """Rank of the accessibility distribution and the brackets that reach it.

    Attributes
    ----------
    model : str
        Model name.
    rank : int
        Rank of span{g1, …, gm, brackets} at ``at`` (generic rank when ``at`` is random).
    dimension : int
        n, the configuration-space dimension.
    inputs : int
        m, the number of input fields.
    holonomic : bool
        True iff every Pfaffian constraint is integrable (rank == m).
    brackets : tuple of Bracket
        The fields that raised the rank, in order (g1 … gm first).
    at : ndarray
        Configuration where the rank was evaluated.
    """

    model: str
    rank: int
    dimension: int
    inputs: int
    holonomic: bool
    brackets: tuple[Bracket, ...]
    at: FloatArray

    @property
    def verdict(self) -> str:
        if self.holonomic:
            return "holonomic: the constraints are integrable, motion stays on a manifold of dimension " + str(self.rank)
        if self.rank == self.dimension:
            return "nonholonomic, fully accessible (every configuration reachable)"
        return f"partly nonholonomic: {self.dimension - self.rank} holonomic constraint(s) remain"

    def to_dict(self) -> dict[str, Any]:
        """``{model, rank, dimension, holonomic, brackets}`` with the brackets as strings."""
        return {
            "model": self.model,
            "rank": self.rank,
            "dimension": self.dimension,
            "holonomic": self.holonomic,
            "brackets": {b.name: b.as_strings() for b in self.brackets},
        }

    def __repr__(self) -> str:
        names = ", ".join(b.name for b in self.brackets)
        return f"AccessibilityResult({self.model}: rank {self.rank}/{self.dimension} from {{{names}}}; {self.verdict})"


def _lambdify(expr: Any, q: tuple[Any, ...]) -> Callable[[FloatArray], FloatArray]:
    import sympy as sp

    fn = sp.lambdify([q], list(expr), modules="numpy")
    n = len(q)

    def call(x: FloatArray) -> FloatArray:
        return np.broadcast_to(np.asarray(fn(x), dtype=float), (n,)).copy()

    return call


def accessibility(model: VehicleModel, *, at: ArrayLike | None = None, seed: int = 0) -> AccessibilityResult:
    """Accessibility rank and holonomy verdict of ``model`` at a configuration.

    Parameters
    ----------
    model : VehicleModel
        The kinematic model.
    at : array_like, shape (n,), optional
        Configuration (m, rad). Default: a random generic configuration (seeded) with
        |φ| < 0.5 rad, so that the rank is the generic one.
    seed : int
        Seed of the random configuration.

    Returns
    -------
    AccessibilityResult

    Raises
    ------
    InvalidInput
        If ``model`` is not a :class:`VehicleModel` or ``at`` has the wrong size.
    """
    if not isinstance(model, VehicleModel):
        raise InvalidInput(f"`model` must be a VehicleModel (Unicycle, CarLike, …), got {type(model).__name__}")
    n = model.n
    if at is None:
        rng = np.random.default_rng(seed)
        q0 = np.concatenate([rng.uniform(-2, 2, 2), rng.uniform(-np.pi, np.pi, 1), rng.uniform(-0.5, 0.5, n - 3)])
    else:
        q0 = model._q(at).reshape(-1)
    syms, fields = model.symbolic_fields()
    chosen: list[Bracket] = []
    basis = np.zeros((n, 0))
    level: list[Bracket] = []
    for i, g in enumerate(fields, start=1):
        b = Bracket(f"g{i}", 1, g, _lambdify(g, syms))
        level.append(b)
    firsts = list(level)
    depth = 1
    while True:
        grew = []
        for b in level:
            col = b.numeric(q0)[:, None]
            cand = np.hstack([basis, col])
            if np.linalg.matrix_rank(cand, tol=_RANK_TOL * max(1.0, np.abs(cand).max())) > basis.shape[1]:
                basis = cand
                chosen.append(b)
                grew.append(b)
        if basis.shape[1] == n or not grew or depth >= n:
            break
        depth += 1
        # next depth: brackets of every input field with every field added at the previous depth
        level = []
        for f in firsts:
            for b in grew:
                if f.name == b.name:
                    continue
                expr = lie_bracket(f.expression, b.expression, syms)
                if all(c == 0 for c in expr):
                    continue
                level.append(Bracket(f"[{f.name},{b.name}]", depth, expr, _lambdify(expr, syms)))
    rank = basis.shape[1]
    return AccessibilityResult(
        model=getattr(model, "label", model.name), rank=rank, dimension=n, inputs=model.m,
        holonomic=rank == model.m, brackets=tuple(chosen), at=q0,
    )
