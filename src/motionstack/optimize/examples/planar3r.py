"""Example 1 of [ZhaChen, §5.2]: a planar 3R arm's most dexterous short path.

Links l1 = l2 = 0.4 m, l3 = 0.2 m; the end point moves from (−0.4, 0.2) to (0.4, 0.2) m
with the constant orientation θ1 + θ2 + θ3 = 3π/2 (tool pointing down, −π/2). The path
P(u) = (Σ a_i uⁱ, Σ b_i uⁱ), u ∈ [0, 1], is a polynomial of order k (6 in the source), and

    F = π / (2 l1 l2) · ∫₀¹ |Ṗ| / |sin θ2| du                               ([ZhaChen, eq. 31])

— the pose-ruled-surface objective ∫∫ (1/W) dA with W = l1 l2 |sin θ2| and the constant
orientation vector Φ = (0, 0, −π/2), |Φ| = π/2 — is minimised subject to a0 = −0.4,
b0 = 0.2, Σ a_i = 0.4, Σ b_i = 0.2 and the singularity guard |sin θ2| ≥ ε on the path.

The end constraints are eliminated exactly (:class:`~motionstack.optimize.KnotInterpolation`), the
objective and its gradient are analytic (64-point Gauss–Legendre), and the optimum is
re-evaluated independently: F by adaptive quadrature, W and the condition index along
the path by the robot model (``motionstack.robot.load_robot('planar3r')``, closed-form IK).
The straight line has F = 8.4686.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import quad

from ...cartesian import PoseRuledSurface
from ...robot import Robot, load_robot
from ...spatial import rotz
from ...validation import FloatArray
from ..curves import CurveBasis, KnotInterpolation, LinearCurve
from ..results import ConstraintValue, OptimizationResult, OptimizationStatus
from ..solver import Problem, ProgressCallback, solve

__all__ = ["PLANAR3R_LINKS", "SEED_COEFFICIENTS", "PublishedCheck", "check_published_coefficients",
           "planar3r_example", "planar3r_objective"]

PLANAR3R_LINKS = (0.4, 0.4, 0.2)
P_START, P_END = (-0.4, 0.2), (0.4, 0.2)
PHI = 3 * np.pi / 2                           # θ1 + θ2 + θ3 (≡ −π/2)
#: Table 1 of [ZhaChen, §5.2] (a_1i, b_1i), i = 0..6, as published.
SEED_COEFFICIENTS = {
    "x": [-0.4000, 0.7903, -0.0022, 0.1673, -0.2364, 0.07275, -0.0083],
    "y": [0.2000, 0.2770, -0.2544, 0.0483, -0.2511, 0.1826, -0.0023],
}
_GX, _GW = np.polynomial.legendre.leggauss(64)
_GX, _GW = (_GX + 1) / 2, _GW / 2
_EPS = 1e-3
_END_TOL = 1e-9


def _sin2(px: FloatArray, py: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """|sin θ2| at end points (px, py), its derivatives wrt px, py, and the unclamped Heron product."""
    l1, l2, l3 = PLANAR3R_LINKS
    wx, wy = px - l3 * np.cos(PHI), py - l3 * np.sin(PHI)
    D2 = wx * wx + wy * wy
    g = ((l1 + l2) ** 2 - D2) * (D2 - (l1 - l2) ** 2)
    gc = np.maximum(g, 1e-14)
    s = np.sqrt(gc) / (2 * l1 * l2)
    ds_dD2 = ((l1 + l2) ** 2 + (l1 - l2) ** 2 - 2 * D2) / (2 * np.sqrt(gc) * 2 * l1 * l2)
    ds_dD2 = np.where(g > 1e-14, ds_dD2, 0.0)
    return s, ds_dD2 * 2 * wx, ds_dD2 * 2 * wy, g


def planar3r_objective(coefficients: dict[str, list[float]] | FloatArray, *, adaptive: bool = True) -> tuple[float, float]:
    """F of eq. 31 for polynomial coefficients ``{x: a_i, y: b_i}`` (or an array (2, k+1)).

    Returns ``(F, error bound)``: adaptive quadrature (``scipy.integrate.quad``) or, with
    ``adaptive=False``, the 64-point Gauss–Legendre value and 0. Points past the workspace
    boundary count with |sin θ2| clamped at 1e-7.
    """
    c = np.asarray([coefficients["x"], coefficients["y"]] if isinstance(coefficients, dict) else coefficients, float)
    l1, l2, _ = PLANAR3R_LINKS
    K = np.pi / (2 * l1 * l2)
    pa, pb = np.polynomial.Polynomial(c[0]), np.polynomial.Polynomial(c[1])
    da, db = pa.deriv(), pb.deriv()

    def integrand(u: float | FloatArray) -> float | FloatArray:
        s = _sin2(pa(u), pb(u))[0]
        return np.hypot(da(u), db(u)) / s

    if not adaptive:
        return float(K * (_GW @ integrand(_GX))), 0.0
    val, err = quad(integrand, 0.0, 1.0, epsabs=1e-12, epsrel=1e-12, limit=200)
    return float(K * val), float(K * err)


@dataclass(frozen=True, slots=True)
class PublishedCheck:
    """The published Table 1 coefficients checked against the example's own constraints and objective."""

    residuals: dict[str, float]       # a0 + 0.4, b0 − 0.2, Σa − 0.4, Σb − 0.2 (m)
    end_point: tuple[float, float]    # P(1), m
    objective: float                  # F of the published polynomial
    repaired_objective: float         # F after moving a6, b6 so that P(1) = (0.4, 0.2)
    straight_line: float              # F of the straight line
    min_sin_theta2: float

    @property
    def meets_constraints(self) -> bool:
        """All four end constraints within 1e-9 m."""
        return max(abs(v) for v in self.residuals.values()) <= _END_TOL

    def as_dict(self) -> dict[str, object]:
        """JSON-ready form."""
        return {"residuals": self.residuals, "end_point": list(self.end_point), "objective": self.objective,
                "repaired_objective": self.repaired_objective, "straight_line": self.straight_line,
                "min_sin_theta2": self.min_sin_theta2, "meets_constraints": self.meets_constraints}


def check_published_coefficients() -> PublishedCheck:
    """Evaluate :data:`SEED_COEFFICIENTS` with eq. 31 and the end constraints.

    Examples
    --------
    >>> chk = check_published_coefficients()
    >>> round(chk.residuals["sum_a"], 5), chk.meets_constraints     # the path stops 16.6 mm short
    (-0.01655, False)
    """
    a, b = np.array(SEED_COEFFICIENTS["x"]), np.array(SEED_COEFFICIENTS["y"])
    res = {"a0": float(a[0] - P_START[0]), "b0": float(b[0] - P_START[1]),
           "sum_a": float(a.sum() - P_END[0]), "sum_b": float(b.sum() - P_END[1])}
    fixed_a, fixed_b = a.copy(), b.copy()
    fixed_a[-1] -= res["sum_a"]
    fixed_b[-1] -= res["sum_b"]
    u = np.linspace(0, 1, 2001)
    s = _sin2(np.polynomial.polynomial.polyval(u, a), np.polynomial.polynomial.polyval(u, b))[0]
    line = planar3r_objective(np.array([[P_START[0], P_END[0] - P_START[0]], [P_START[1], 0.0]]))[0]
    return PublishedCheck(res, (float(a.sum()), float(b.sum())), planar3r_objective(np.stack([a, b]))[0],
                          planar3r_objective(np.stack([fixed_a, fixed_b]))[0], line, float(s.min()))


def _problem(interp: KnotInterpolation, eps: float) -> Problem:
    basis = interp.basis
    B0, B1 = basis.matrix(_GX), basis.matrix(_GX, derivative=1)
    uc = np.linspace(0.0, 1.0, 101)
    C0 = basis.matrix(uc)
    N = interp.null
    l1, l2, _ = PLANAR3R_LINKS
    K = np.pi / (2 * l1 * l2)

    def f_and_grad(z: FloatArray) -> tuple[float, FloatArray]:
        c = interp.coefficients(z)
        px, py = B0 @ c[0], B0 @ c[1]
        vx, vy = B1 @ c[0], B1 @ c[1]
        speed = np.sqrt(vx * vx + vy * vy + 1e-30)
        s, dsx, dsy, _ = _sin2(px, py)
        F = K * float(_GW @ (speed / s))
        w = K * _GW
        gx = (w * vx / speed / s) @ B1 - (w * speed / s**2 * dsx) @ B0
        gy = (w * vy / speed / s) @ B1 - (w * speed / s**2 * dsy) @ B0
        return F, np.concatenate([gx @ N, gy @ N])

    def g(z: FloatArray) -> FloatArray:
        c = interp.coefficients(z)
        s, _, _, heron = _sin2(C0 @ c[0], C0 @ c[1])
        return np.where(heron > 0, s, -1e-3 - np.abs(heron)) - eps

    def g_jac(z: FloatArray) -> FloatArray:
        c = interp.coefficients(z)
        _, dsx, dsy, _ = _sin2(C0 @ c[0], C0 @ c[1])
        return np.hstack([(dsx[:, None] * C0) @ N, (dsy[:, None] * C0) @ N])

    return Problem(n=2 * interp.free, f=lambda z: f_and_grad(z)[0], grad=lambda z: f_and_grad(z)[1],
                   g=g, g_jac=g_jac, scale=0.1, bound=0.6)


def _robot_check(arm: Robot, c: FloatArray, n: int = 401) -> dict[str, float]:
    """W and CI along the path by the robot model, and the largest |W − l1 l2 |sin θ2||."""
    u = np.linspace(0.0, 1.0, n)
    px, py = np.polynomial.polynomial.polyval(u, c[0]), np.polynomial.polynomial.polyval(u, c[1])
    T = np.tile(np.eye(4), (n, 1, 1))
    T[:, :3, :3] = rotz(PHI)
    T[:, 0, 3], T[:, 1, 3] = px, py
    q, ok = arm.ik_batch(T).select("up")
    if not ok.all():
        return {"reachable_fraction": float(ok.mean()), "min_condition_index": 0.0, "min_manipulability": 0.0,
                "manipulability_mismatch": 0.0}
    W = arm.manipulability(q)
    ci = arm.condition_index(q)
    l1, l2, _ = PLANAR3R_LINKS
    return {"reachable_fraction": 1.0, "min_condition_index": float(np.min(ci)),
            "min_manipulability": float(np.min(W)),
            "manipulability_mismatch": float(np.max(np.abs(W - l1 * l2 * _sin2(px, py)[0])))}


def planar3r_example(*, order: int = 6, method: str = "slsqp", starts: int = 20, seed: int = 0,
                     epsilon: float = _EPS, maxiter: int = 300,
                     progress: ProgressCallback | None = None) -> OptimizationResult:
    """Solve Example 1 of [ZhaChen, §5.2] (see the module notes).

    Parameters
    ----------
    order : int
        Polynomial order k (the source uses 6), ≥ 2.
    method : {'slsqp', 'de'}
        Multi-start SLSQP (``starts`` seeded starts, the first the straight line) or
        differential evolution polished by SLSQP.
    starts, seed : int
    epsilon : float
        Singularity guard: |sin θ2| ≥ ε on the path, and condition index ≥ ε (checked).
    progress : callable, optional
        ``progress(done, total, best)`` after each start.

    Returns
    -------
    OptimizationResult
        ``baseline`` is the straight line's F (8.4686); ``trajectory`` the optimised
        path as a pose trajectory over the normalised time u ∈ [0, 1] (duration 1);
        ``extra['published']`` holds :func:`check_published_coefficients`;
        ``extra['surface']`` the pose ruled surface.

    Examples
    --------
    >>> r = planar3r_example(starts=2)
    >>> r.objective < r.baseline, r.constraint("end_points").worst <= 1e-9
    (True, True)
    """
    basis = CurveBasis("polynomial", order)
    interp = KnotInterpolation(basis, [0.0, 1.0], [P_START, P_END])
    if not (isinstance(epsilon, float | int) and 0 < epsilon < 1):
        from ...errors import InvalidInput

        raise InvalidInput(f"`epsilon` must be in (0, 1), got {epsilon!r}")
    out = solve(_problem(interp, float(epsilon)), method=method, starts=starts, seed=seed, maxiter=maxiter,
                progress=progress)
    c = interp.coefficients(out.z)
    F, err = planar3r_objective(c)
    baseline = planar3r_objective(interp.particular)[0]
    arm = load_robot("planar3r")
    chk = _robot_check(arm, c)
    u = np.linspace(0.0, 1.0, 2001)
    s_min = float(_sin2(np.polynomial.polynomial.polyval(u, c[0]), np.polynomial.polynomial.polyval(u, c[1]))[0].min())
    ends = {"a0": c[0, 0] - P_START[0], "b0": c[1, 0] - P_START[1],
            "sum_a": c[0].sum() - P_END[0], "sum_b": c[1].sum() - P_END[1]}
    cons = (
        ConstraintValue("end_points", float(max(abs(v) for v in ends.values())), _END_TOL, "max",
                        "a0 = -0.4, b0 = 0.2, sum a = 0.4, sum b = 0.2 (m)"),
        ConstraintValue("reachable", chk["reachable_fraction"], 1.0, "min", "fraction of 401 path samples"),
        ConstraintValue("singularity_sin_theta2", s_min, float(epsilon), "min", "|sin θ2| on 2001 samples"),
        ConstraintValue("condition_index", chk["min_condition_index"], float(epsilon), "min",
                        "robot model, 401 samples"),
    )
    feasible = all(x.satisfied for x in cons)
    status = (OptimizationStatus.INFEASIBLE if not feasible
              else OptimizationStatus.OPTIMAL if out.converged else OptimizationStatus.FEASIBLE)
    P = LinearCurve(basis, c)
    Q = LinearCurve(basis, np.vstack([c, np.full((1, basis.size), 0.0)]) + _phi_offset(basis))
    surface = PoseRuledSurface(P, Q)
    return OptimizationResult(
        objective=F, objective_error=err, baseline=baseline, constraints=cons,
        trajectory=surface.to_pose_trajectory(),
        coefficients={"x": c[0].tolist(), "y": c[1].tolist()}, curve="polynomial", method=method,
        iterations=out.iterations, evaluations=out.evaluations, starts=out.starts, solve_time=out.solve_time,
        status=status, extra={"surface": surface, "robot_check": chk,
                              "published": check_published_coefficients(), "end_residuals": ends},
    )


def _phi_offset(basis: CurveBasis) -> FloatArray:
    """Coefficients adding the constant orientation vector Φ = (0, 0, −π/2) ([ZhaChen, eq. 30])."""
    off = np.zeros((3, basis.size))
    off[2, 0] = -np.pi / 2
    return off
