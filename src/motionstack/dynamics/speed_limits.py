"""Each constraint's own limit on the path speed: the "maximum velocity curve" per constraint.

For one constraint alone, the largest ``ṡ`` at ``s`` for which *some* ``s̈`` satisfies
``lower ≤ a·s̈ + b·ṡ² + c ≤ upper`` for all its components: the projection on ``x = ṡ²``
of the 2-D polygon at that grid point (Fourier–Motzkin over pairs of components,
vectorised over the grid). The time-optimal ``ṡ(s)`` stays below every curve; where it
touches one, that constraint binds. Used by ``motionstack retime --plot``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..limits import PathForm
from ..validation import FloatArray
from .optimal_timing import TimeOptimalResult
from .path import as_path
from .problem import gather_constraints, needs_tcp

__all__ = ["form_speed_limit", "speed_limit_curves"]


def form_speed_limit(form: PathForm) -> FloatArray:
    """Largest ``ṡ`` (N,) allowed by one second-order path form at its grid points (``inf`` if none)."""
    lo, hi = form.lower - form.c, form.upper - form.c
    al = np.concatenate([form.a, -form.a], axis=1)
    be = np.concatenate([form.b, -form.b], axis=1)
    ga = np.concatenate([hi, -lo], axis=1)
    finite = np.isfinite(ga)
    al, be, ga = np.where(finite, al, 0.0), np.where(finite, be, 0.0), np.where(finite, ga, 1.0)
    pure = al == 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        direct = np.where(pure & (be > 0), ga / be, np.inf).min(axis=1)
        ap, bp, gp = (np.where(al > 0, v, np.nan)[:, :, None] for v in (al, be, ga))
        aq, bq, gq = (np.where(al < 0, v, np.nan)[:, None, :] for v in (al, be, ga))
        coef = ap * bq - aq * bp
        rhs = ap * gq - aq * gp
        pair = np.where(coef > 1e-12 * (np.abs(ap * bq) + np.abs(aq * bp)), rhs / coef, np.inf)
    x = np.minimum(direct, np.nanmin(np.where(np.isnan(pair), np.inf, pair), axis=(1, 2)))
    return np.sqrt(np.maximum(x, 0.0))


def speed_limit_curves(result: TimeOptimalResult, limits: Any, *, robot: Any | None = None
                       ) -> dict[str, FloatArray]:
    """Per constraint (by quantity, e.g. ``'velocity'``), the path-speed limit on ``result.s`` (1/s).

    ``limits`` and ``robot`` are those ``result`` was computed with (see
    :func:`~motionstack.dynamics.time_optimal`).
    """
    path = as_path(result.trajectory.path)
    cons = gather_constraints(limits, path.dof, robot=robot)
    geo = path.geometry(result.s, robot=robot, tcp=needs_tcp(cons))
    out: dict[str, FloatArray] = {}
    for c in cons:
        forms = c.path_form(geo)
        for f in forms if isinstance(forms, tuple) else (forms,):
            if f.kind != "second-order":
                continue
            curve = form_speed_limit(f)
            name = c.quantity
            out[name] = np.minimum(out[name], curve) if name in out else curve
    return out
