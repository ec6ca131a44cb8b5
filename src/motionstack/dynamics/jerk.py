"""Jerk-limited timing: one linear programme over the whole grid, warm from the TOPP-RA profile.

Jerk along a path is ``q⃛ = q'·s⃛ + 3q''·ṡ·s̈ + q'''·ṡ³``: it couples neighbouring stages
(``s⃛`` is the rate of change of ``s̈``) and is not linear in ``(s̈, ṡ²)``, so TOPP-RA's
stage-wise reachability does not apply. The design here:

1. **Profile.** ``s̈`` becomes continuous: ``u(s)`` is linear on each interval between its
   node values ``u_n``, so ``x = ṡ²`` is quadratic there with
   ``x_{n+1} = x_n + Δ(u_n + u_{n+1})``, and ``s⃛ = w·ṡ`` with ``w = (u_{n+1} − u_n)/Δ``.
2. **Conservative linearisation.** Let ``x*`` be the time-optimal profile without the jerk
   limit (TOPP-RA, already verified). Every admissible profile lies below it (``x ≤ x*``
   pointwise: the reachability profile is the largest), so imposing ``x ≤ x*`` loses
   nothing, and then ``√x ≤ √x*`` gives the *sufficient* linear condition

       √x*·|q'·w + 3q''·u| + |q'''|·√x*·x ≤ j      (at both ends of every interval)

   which implies ``|q⃛| ≤ j``. With the second-order constraints at the nodes and
   midpoints, this is one sparse LP in ``(x_n, u_n)``, solved by HiGHS, maximising
   ``Σ Δ_n x_n / x*_n^{3/2}`` (the first-order decrease of the travel time).
3. **Law and repair.** ``s(t)`` is quintic per interval through ``(s, ṡ, s̈)`` at the nodes
   (C², finite jerk), sampled every 1 ms and at the nodes; limits exceeded there are
   shrunk locally and the LP solved again, as in :mod:`.optimal_timing`.

**How far from optimal.** The TOPP-RA duration ``T*`` without jerk is a lower bound of
every jerk-limited timing (up to its grid error), so ``T/T* − 1``
(:attr:`TimeOptimalResult.optimality_gap`) bounds the distance to the jerk-limited
optimum from above, a posteriori and for each problem. The linearisation is exact where
``x = x*``; it is conservative where the jerk limit forces ``x`` below ``x*``, by at most
the factor ``√(x*/x)`` on the terms it bounds.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from scipy import sparse
from scipy.optimize import linprog

from ..budget import check_sample_budget, sample_count
from ..errors import LimitViolation
from ..limits import LIMIT_RTOL, PathForm
from ..validation import FloatArray
from .path import JointPath, PathGeometry
from .retimed import RetimedTrajectory, node_times_linear_u, quintic_law
from .stages import StackedForms

__all__ = ["jerk_limited"]

_MAX_REPAIRS = 8


def _second_order_rows(stack: StackedForms, factor: FloatArray, delta: FloatArray, N: int):
    """Rows (coo triplets) of the second-order constraints at nodes and midpoints in (x, u)."""
    f = factor ** stack.power
    lo, hi = stack.lower * f - stack.c, stack.upper * f - stack.c
    M = stack.columns
    rows, cols, vals, rhs_hi, rhs_lo = [], [], [], [], []
    ix = np.arange(N + 1)
    r0 = 0
    # nodes: a_n u_n + b_n x_n
    for k in range(M):
        a, b = stack.a[0::2, k], stack.b[0::2, k]
        rr = r0 + ix
        rows += [rr, rr]
        cols += [ix, N + 1 + ix]
        vals += [b, a]
        rhs_hi.append(hi[0::2, k])
        rhs_lo.append(lo[0::2, k])
        r0 += N + 1
    # midpoints: u_m = (u_n + u_{n+1})/2, x_m = x_n + Δ(3u_n + u_{n+1})/4
    im = np.arange(N)
    d = delta
    for k in range(M):
        a, b = stack.a[1::2, k], stack.b[1::2, k]
        rr = r0 + im
        rows += [rr, rr, rr]
        cols += [im, N + 1 + im, N + 2 + im]
        vals += [b, 0.5 * a + 0.75 * d * b, 0.5 * a + 0.25 * d * b]
        rhs_hi.append(hi[1::2, k])
        rhs_lo.append(lo[1::2, k])
        r0 += N
    return (np.concatenate(rows), np.concatenate(cols), np.concatenate(vals),
            np.concatenate(rhs_hi), np.concatenate(rhs_lo), r0)


def _jerk_rows(third: list[PathForm], jfactor: FloatArray, x_ref: FloatArray, delta: FloatArray, N: int):
    """±√x*(q'w + 3q''u) + |q'''|√x* x ≤ j at both ends of every interval (coo triplets, rhs)."""
    rows, cols, vals, rhs = [], [], [], []
    r0 = 0
    sq = np.sqrt(np.maximum(x_ref, 0.0))
    im = np.arange(N)
    for form in third:
        for k in range(form.a.shape[1]):
            for end in (0, 1):
                node = im + end
                g = 2 * node                       # fine-grid index of the node
                qp, qpp, qppp = form.a[g, k], form.b[g, k] / 3.0, form.c[g, k]
                jl = form.upper[g, k] * jfactor[node, k]
                w = sq[node] * qp / delta          # coefficient of (u_{n+1} − u_n)
                uc = sq[node] * 3.0 * qpp          # coefficient of u at this end
                xc = np.abs(qppp) * sq[node]
                for sign in (1.0, -1.0):
                    rr = r0 + im
                    cu0 = sign * (-w + (uc if end == 0 else 0.0))
                    cu1 = sign * (w + (uc if end == 1 else 0.0))
                    rows += [rr, rr, rr]
                    cols += [node, N + 1 + im, N + 2 + im]
                    vals += [xc, cu0, cu1]
                    rhs.append(jl)
                    r0 += N
    return np.concatenate(rows), np.concatenate(cols), np.concatenate(vals), np.concatenate(rhs), r0


def _solve_lp(stack, third, factor, jfactor, x_ref, delta, N, x0, xN):
    r1, c1, v1, hi1, lo1, n1 = _second_order_rows(stack, factor, delta, N)
    r2, c2, v2, hi2, n2 = _jerk_rows(third, jfactor, x_ref, delta, N)
    nv = 2 * (N + 1)
    A1 = sparse.csr_matrix((v1, (r1, c1)), shape=(n1, nv))
    A2 = sparse.csr_matrix((v2, (r2, c2)), shape=(n2, nv))
    keep_hi, keep_lo = np.isfinite(hi1), np.isfinite(lo1)
    A_ub = sparse.vstack([A1[keep_hi], -A1[keep_lo], A2]).tocsr()
    b_ub = np.concatenate([hi1[keep_hi], -lo1[keep_lo], hi2])
    ie = np.arange(N)
    A_eq = sparse.csr_matrix((np.concatenate([np.ones(N), -np.ones(N), -delta, -delta]),
                              (np.tile(ie, 4), np.concatenate([ie + 1, ie, N + 1 + ie, N + 2 + ie]))),
                             shape=(N, nv))
    x_hi = np.maximum(x_ref, 0.0).copy()
    bounds = [(0.0, float(v)) for v in x_hi] + [(None, None)] * (N + 1)
    bounds[0] = (x0, x0)
    bounds[N] = (xN, xN)
    w = np.zeros(nv)
    dd = np.concatenate([[delta[0] / 2], 0.5 * (delta[:-1] + delta[1:]), [delta[-1] / 2]])
    w[: N + 1] = -dd / np.maximum(x_hi, 1e-6 * max(float(x_hi.max()), 1e-12)) ** 1.5
    res = linprog(w, A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=np.zeros(N), bounds=bounds, method="highs")
    if res.status != 0 or res.x is None:
        raise LimitViolation(f"the jerk-limited timing has no solution on this grid ({res.message}) — hint: relax "
                             "the jerk limit or refine `grid`")
    x = np.maximum(res.x[: N + 1], 0.0)
    u = res.x[N + 1:]
    return x, u


def jerk_limited(path: JointPath, stack: StackedForms, third: list[PathForm], geo: PathGeometry, x_ref: FloatArray,
                 factor: FloatArray, cons: tuple, evaluate_on: Any, *, period: float, robot: Any | None = None
                 ) -> tuple:
    """The jerk-limited law below the TOPP-RA profile ``x_ref``: (trajectory, ṡ, s̈ at nodes, report, repairs).

    ``evaluate_on(cons, samples, robot)`` evaluates the constraints on the law sampled every
    ``period`` (s) and at the nodes; ``robot`` is what it needs for torques and the TCP.
    """
    s = geo.s[::2]
    N = len(s) - 1
    delta = np.diff(s)
    factor = factor.copy()
    dof = third[0].a.shape[1]
    jfactor = np.ones((N + 1, dof * len(third)))
    x0, xN = float(x_ref[0]), float(x_ref[-1])
    for repairs in range(_MAX_REPAIRS + 1):
        x, u = _solve_lp(stack, third, factor, jfactor, x_ref, delta, N, x0, xN)
        sd = np.sqrt(x)
        t = node_times_linear_u(s, x, u)
        traj = RetimedTrajectory(path, quintic_law(s, sd, u, t))
        check_sample_budget(sample_count(traj.duration, period), dof=dof,
                            what=f"verifying a {traj.duration:.4g} s timing every {period:g} s",
                            hint="the limits allow only a very slow motion: check their units")
        tt = np.union1d(np.append(np.arange(0.0, traj.duration, period), traj.duration), t)
        samples = traj.sample(tt)
        report = evaluate_on(cons, samples, robot)
        if report.worst <= 1.0 + LIMIT_RTOL:
            return traj, sd, u, report, repairs
        s_t = traj.path_state(tt)[0]
        n = np.clip(np.searchsorted(s, s_t, side="right") - 1, 0, N - 1)
        for ev in report.evaluations:
            over = ev.ratio > 1.0 + LIMIT_RTOL
            if not over.any():
                continue
            shrink = 1.0 / (1.0 + 2.0 * (ev.ratio - 1.0) + 1e-7)
            kk, jj = np.nonzero(over)
            if getattr(ev.constraint, "order", None) == 3:
                for node in (n[kk], n[kk] + 1):
                    np.minimum.at(jfactor, (node, jj), jfactor[node, jj] * shrink[kk, jj])
                continue
            cols = np.flatnonzero(np.array([f.constraint is ev.constraint for f in stack.forms])[stack.owner])
            for col in cols:
                sel = jj == stack.component[col]
                for g in (2 * n[kk[sel]], 2 * n[kk[sel]] + 1, 2 * n[kk[sel]] + 2):
                    np.minimum.at(factor[:, col], g, factor[g, col] * shrink[kk[sel], jj[sel]])
    v = report.first_violation()
    raise LimitViolation(f"the jerk-limited timing could not be repaired: {v.describe() if v else ''} — hint: "
                         "refine `grid`")
