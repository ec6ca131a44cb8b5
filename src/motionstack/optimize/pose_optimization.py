"""Optimising a pose trajectory through knot poses on a robot ([ZhaChen, §4]).

The tool point P(u) and a second point on the tool axis Q(u) = P + d·z are curves of a
:class:`~.curves.CurveBasis` on u = t / T ∈ [0, 1] through the knots' P_i and Q_i (exactly:
the knots are eliminated). The rotation at u is the SLERP of the knot rotations turned
so that its z axis lies along Φ = Q − P. With ``free='position'`` only P is optimised and
the tool axis follows the SLERP. Each candidate is inverted on the robot (closed-form IK
on the branch of the first knot, or numeric IK), and evaluated:

- objectives ([ZhaChen, eqs. 19–21]): ``surface`` F = ∫∫ (1/W) dA; ``position`` F = ∫ (1/W)|Ṗ| dt;
  ``length`` ∫ |Ṗ| dt; ``area`` ∫∫ dA; ``jerk`` ∫ (|P⃛|² + |Q⃛|²) dt — 32-point
  Gauss–Legendre in u while optimising, adaptive quadrature for the reported value.
  dA is the source's element |Ṗ + λΦ̇|·|Φ| dλ dt (eq. 20, ``area_form='source'``, the
  default): the true area element |(Ṗ + λΦ̇) × Φ| (``'geometric'``) vanishes for motion
  along the tool axis, so minimising it drives the tool along its own axis;
- constraints on a uniform grid (joint derivatives by finite differences of the inverted
  samples): joint position, velocity, acceleration, jerk and torque limits of the robot,
  condition index ≥ ε, every sample reachable, and (``free='pose'``) |PQ| within 5 % of
  d — the tool is rigid, and without this bound the optimiser shrinks Φ to shrink F.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike
from scipy.integrate import quad
from scipy.spatial.transform import Rotation, Slerp

from ..cartesian import PoseRuledSurface, sqrt_quadratic_integral
from ..errors import InvalidInput
from ..robot import Robot
from ..spatial import as_pose, rotations_between
from ..validation import FloatArray, as_positive_scalar, check_choice
from .curves import CurveBasis, KnotInterpolation, LinearCurve
from .indices import joint_range_margin
from .results import ConstraintValue, OptimizationResult, OptimizationStatus
from .solver import Problem, ProgressCallback, solve

__all__ = ["CONSTRAINT_NAMES", "OBJECTIVES", "PoseProblem", "optimize_pose_trajectory"]

OBJECTIVES = ("surface", "position", "length", "area", "jerk")
CONSTRAINT_NAMES = ("position", "velocity", "acceleration", "jerk", "torque", "singularity")
_GX, _GW = np.polynomial.legendre.leggauss(32)
_GX, _GW = (_GX + 1) / 2, _GW / 2
_PENALTY_W = 1e-6       # W used for unreachable samples (a large, finite 1/W)


class PoseProblem:
    """A candidate-evaluating model of one optimisation (see the module notes)."""

    def __init__(self, robot: Robot, knots: FloatArray, knot_u: FloatArray, basis: CurveBasis, *, duration: float,
                 axis_length: float, objective: str, free: str, constraints: Sequence[str], epsilon: float,
                 samples: int, config: str | None, q_seed: FloatArray, area_form: str = "source") -> None:
        self.area_form = area_form
        self.axis_tolerance = 0.05
        self.robot, self.basis, self.duration = robot, basis, duration
        self.objective, self.free, self.epsilon = objective, free, epsilon
        self.constraint_names = tuple(constraints)
        self.knot_u = knot_u
        self.d = axis_length
        P = knots[:, :3, 3]
        Qk = P + axis_length * knots[:, :3, 2]
        self.slerp = Slerp(knot_u, Rotation.from_matrix(knots[:, :3, :3]))
        self.interp = KnotInterpolation(basis, knot_u, np.hstack([P, Qk]) if free == "pose" else P)
        self.uc = np.linspace(0.0, 1.0, samples)
        self.u_all = np.concatenate([_GX, self.uc])
        self.R_ref = self.slerp(self.u_all).as_matrix()
        self.B = [basis.matrix(self.u_all, derivative=k) for k in range(3)]
        self.B3 = basis.matrix(_GX, derivative=3)
        self.config, self.q_seed = config, q_seed
        self.axes = None if robot.task_axes is not None else "pose"
        self._cache: tuple[bytes, dict[str, FloatArray]] | None = None

    # ---------------------------------------------------------------- geometry
    def curves(self, c: FloatArray, B: Sequence[FloatArray], u: FloatArray) -> tuple[FloatArray, ...]:
        """P, Ṗ, Φ, Φ̇ (per unit u) at parameters ``u`` (rows of the basis matrices ``B``)."""
        P, Pd = B[0] @ c[:3].T, B[1] @ c[:3].T
        if self.free == "pose":
            Q, Qd = B[0] @ c[3:].T, B[1] @ c[3:].T
            return P, Pd, Q - P, Qd - Pd
        h = 1e-6
        a, b = np.clip(u + h, 0, 1), np.clip(u - h, 0, 1)
        z = self.slerp(u).as_matrix()[:, :, 2]
        zd = (self.slerp(a).as_matrix()[:, :, 2] - self.slerp(b).as_matrix()[:, :, 2]) / (a - b)[:, None]
        return P, Pd, self.d * z, self.d * zd

    def poses(self, P: FloatArray, phi: FloatArray, R_ref: FloatArray) -> FloatArray:
        n = np.linalg.norm(phi, axis=1, keepdims=True)
        T = np.tile(np.eye(4), (P.shape[0], 1, 1))
        T[:, :3, :3] = rotations_between(R_ref[:, :, 2], phi / np.maximum(n, 1e-12)) @ R_ref
        T[:, :3, 3] = P
        return T

    def invert(self, T: FloatArray) -> tuple[FloatArray, np.ndarray]:
        """Joint positions (N, dof) and reachable mask (N,)."""
        r = self.robot
        if r.closed_form is not None:
            batch = r.ik_batch(T, near=self.q_seed)
            if self.config is not None:
                return batch.select(self.config)
            q, ok = batch.q[:, 0], batch.valid[:, 0]
            return q, ok
        res = r.ik_numeric_batch(T, np.tile(self.q_seed, (T.shape[0], 1)))
        return res.q, np.asarray(res.converged, dtype=bool)

    # -------------------------------------------------------------- evaluation
    def evaluate(self, z: FloatArray) -> dict[str, FloatArray]:
        key = np.asarray(z, dtype=float).tobytes()
        if self._cache is not None and self._cache[0] == key:
            return self._cache[1]
        c = self.interp.coefficients(z)
        P, Pd, phi, phid = self.curves(c, self.B, self.u_all)
        T = self.poses(P, phi, self.R_ref)
        q, ok = self.invert(T)
        ng = _GX.shape[0]
        out: dict[str, FloatArray] = {"c": c, "P": P, "Pd": Pd, "phi": phi, "phid": phid, "q": q, "ok": ok}
        q_ok = np.where(ok[:, None], q, self.q_seed)
        W = np.asarray(self.robot.manipulability(q_ok[:ng], axes=self.axes), dtype=float).reshape(-1)
        out["W"] = np.where(ok[:ng], W, _PENALTY_W)
        out["ci"] = np.where(ok[ng:], np.asarray(self.robot.condition_index(q_ok[ng:], axes=self.axes)).reshape(-1), 0.0)
        qc = q_ok[ng:]
        t = self.uc * self.duration
        qd = np.gradient(qc, t, axis=0, edge_order=2)
        qdd = np.gradient(qd, t, axis=0, edge_order=2)
        out.update(qc=qc, qd=qd, qdd=qdd, qddd=np.gradient(qdd, t, axis=0, edge_order=2))
        self._cache = (key, out)
        return out

    def integrand(self, ev: dict[str, FloatArray], idx: slice) -> FloatArray:
        """The objective's integrand (per unit u) at the Gauss nodes."""
        Pd, phi, phid = ev["Pd"][idx], ev["phi"][idx], ev["phid"][idx]
        if self.objective in ("surface", "area"):
            if self.area_form == "geometric":
                a, b, scale = np.cross(Pd, phi), np.cross(phid, phi), 1.0
            else:
                a, b, scale = Pd, phid, np.linalg.norm(phi, axis=1)
            dA = scale * sqrt_quadratic_integral(np.einsum("ij,ij->i", a, a), np.einsum("ij,ij->i", a, b),
                                                  np.einsum("ij,ij->i", b, b))
            return dA / ev["W"] if self.objective == "surface" else dA
        speed = np.linalg.norm(Pd, axis=1)
        return speed / ev["W"] if self.objective == "position" else speed

    def axis_error(self, ev: dict[str, FloatArray]) -> float:
        """Largest relative deviation of |PQ| from the tool's axis length d."""
        return float(np.max(np.abs(np.linalg.norm(ev["phi"], axis=1) / self.d - 1.0)))

    def objective_value(self, z: FloatArray) -> float:
        ev = self.evaluate(z)
        if self.objective == "jerk":
            c = ev["c"]
            J = self.B3 @ c.T / self.duration**3
            return float(_GW @ np.einsum("ij,ij->i", J, J)) * self.duration
        return float(_GW @ self.integrand(ev, slice(0, _GX.shape[0])))

    def constraint_vector(self, z: FloatArray) -> FloatArray:
        """Inequalities ≥ 0: 1 − ratio per joint and limit, CI − ε, reachability."""
        ev = self.evaluate(z)
        lim = self.robot.limits
        parts = [np.array([-float(np.sum(~ev["ok"]))])]
        if "position" in self.constraint_names and lim.position_min is not None and lim.position_max is not None:
            parts.append(np.min(joint_range_margin(ev["qc"], lim), axis=0).clip(-1e3, 1e3))
        for name, key in (("velocity", "qd"), ("acceleration", "qdd"), ("jerk", "qddd")):
            limit = getattr(lim, name)
            if name in self.constraint_names and limit is not None:
                parts.append(1.0 - np.max(np.abs(ev[key]), axis=0) / limit)
        if "torque" in self.constraint_names and lim.torque is not None and self.robot.has_dynamics:
            tau = self.robot.inverse_dynamics(ev["qc"], ev["qd"], ev["qdd"])
            parts.append(1.0 - np.max(np.abs(tau), axis=0) / lim.torque)
        if "singularity" in self.constraint_names:
            parts.append(np.array([float(np.min(ev["ci"])) - self.epsilon]))
        if self.free == "pose":
            parts.append(np.array([self.axis_tolerance - self.axis_error(ev)]))
        return np.concatenate(parts)

    def report(self, z: FloatArray) -> tuple[ConstraintValue, ...]:
        """Every constraint's worst value at the final ``z``."""
        ev = self.evaluate(z)
        lim = self.robot.limits
        out = [ConstraintValue("knots", self.interp.residual(ev["c"]), 1e-9, "max", "knot poses passed, m"),
               ConstraintValue("reachable", float(np.mean(ev["ok"])), 1.0, "min", f"fraction of {ev['ok'].size} samples")]
        if "position" in self.constraint_names and lim.position_min is not None and lim.position_max is not None:
            m = joint_range_margin(ev["qc"], lim)
            out.append(ConstraintValue("position", float(m.min()), 0.0, "min",
                                       f"range margin, joint {int(np.argmin(m.min(axis=0))) + 1}"))
        for name, key in (("velocity", "qd"), ("acceleration", "qdd"), ("jerk", "qddd")):
            limit = getattr(lim, name)
            if name in self.constraint_names and limit is not None:
                r = np.max(np.abs(ev[key]), axis=0) / limit
                out.append(ConstraintValue(name, float(r.max()), 1.0, "max", f"ratio to limit, joint {int(np.argmax(r)) + 1}"))
        if "torque" in self.constraint_names and lim.torque is not None and self.robot.has_dynamics:
            r = np.max(np.abs(self.robot.inverse_dynamics(ev["qc"], ev["qd"], ev["qdd"])), axis=0) / lim.torque
            out.append(ConstraintValue("torque", float(r.max()), 1.0, "max", f"ratio to limit, joint {int(np.argmax(r)) + 1}"))
        if "singularity" in self.constraint_names:
            out.append(ConstraintValue("singularity", float(np.min(ev["ci"])), self.epsilon, "min", "condition index"))
        if self.free == "pose":
            out.append(ConstraintValue("axis_length", self.axis_error(ev), self.axis_tolerance, "max",
                                       f"max | |PQ| / {self.d:.6g} m − 1 |"))
        return tuple(out)

    def adaptive_objective(self, z: FloatArray) -> tuple[float, float]:
        """The reported objective by adaptive quadrature in u (each call inverts on the robot)."""
        if self.objective == "jerk":
            return self.objective_value(z), 0.0
        c = self.interp.coefficients(z)

        def f(u: float) -> float:
            uu = np.array([u])
            B = [self.basis.matrix(uu, derivative=k) for k in range(2)]
            R_ref = self.slerp(uu).as_matrix()
            P, Pd, phi, phid = self.curves(c, B, uu)
            ev = {"Pd": Pd, "phi": phi, "phid": phid}
            if self.objective in ("surface", "position"):
                q, ok = self.invert(self.poses(P, phi, R_ref))
                ev["W"] = np.where(ok, np.asarray(self.robot.manipulability(q, axes=self.axes)).reshape(-1), _PENALTY_W)
            return float(self.integrand(ev, slice(0, 1))[0])

        val, err = quad(f, 0.0, 1.0, epsabs=1e-9, epsrel=1e-8, limit=100, points=list(self.knot_u[1:-1]) or None)
        return float(val), float(err)

    def surface(self, z: FloatArray) -> PoseRuledSurface:
        """The pose ruled surface of ``z`` on t ∈ [0, T]."""
        c = self.interp.coefficients(z)
        P = LinearCurve(self.basis, c[:3], self.duration)
        if self.free == "pose":
            return PoseRuledSurface(P, LinearCurve(self.basis, c[3:], self.duration))
        return PoseRuledSurface(P, _SlerpAxisPoint(P, self.slerp, self.d, self.duration))


class _SlerpAxisPoint:
    """Q = P + d · z_slerp(t / T): the second base curve in ``free='position'`` mode."""

    def __init__(self, p: LinearCurve, slerp: Slerp, d: float, duration: float) -> None:
        self.p, self.slerp, self.d, self.duration = p, slerp, d, duration
        self.domain = (0.0, duration)

    def evaluate(self, t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        u = np.clip(np.asarray(t, float) / self.duration, 0, 1)
        h = 1e-4
        z = [self.slerp(np.clip(u + k * h, 0, 1)).as_matrix()[:, :, 2] for k in (-1, 0, 1)]
        p, pd, pdd = self.p.evaluate(t)
        zd = (z[2] - z[0]) / (2 * h * self.duration)
        zdd = (z[2] - 2 * z[1] + z[0]) / (h * self.duration) ** 2
        return p + self.d * z[1], pd + self.d * zd, pdd + self.d * zdd


def _as_knots(knots: ArrayLike) -> FloatArray:
    K = np.asarray(knots, dtype=float) if not isinstance(knots, np.ndarray) else knots.astype(float)
    if K.ndim != 3 or K.shape[1:] != (4, 4):
        raise InvalidInput(f"`knots` must be poses of shape (m, 4, 4) with m ≥ 2, got {K.shape}")
    return np.stack([as_pose(f"knots[{i}]", T) for i, T in enumerate(K)])


def optimize_pose_trajectory(
    robot: Robot,
    knots: ArrayLike,
    *,
    knot_times: ArrayLike | None = None,
    duration: float = 1.0,
    curve: str = "polynomial",
    order: int = 6,
    objective: str = "surface",
    free: str = "pose",
    axis_length: float = 0.1,
    area_form: str = "source",
    constraints: Sequence[str] = CONSTRAINT_NAMES,
    epsilon: float = 1e-3,
    method: str = "slsqp",
    starts: int = 8,
    seed: int = 0,
    samples: int = 61,
    config: str | None = None,
    q_seed: ArrayLike | None = None,
    maxiter: int = 100,
    progress: ProgressCallback | None = None,
) -> OptimizationResult:
    """Optimise a pose trajectory through ``knots`` on ``robot`` (see the module notes).

    Parameters
    ----------
    robot : Robot
    knots : array_like, shape (m, 4, 4)
        Knot poses (world frame, m), m ≥ 2, passed exactly.
    knot_times : array_like, shape (m,), optional
        Times of the knots in [0, duration], first 0 and last ``duration`` (default evenly spread).
    duration : float
        Motion time T, s (the joint velocity/acceleration/jerk/torque limits depend on it).
    curve : {'polynomial', 'spline'}
        Polynomial of ``order`` k, or a clamped cubic B-spline with ``order`` control points.
    objective : {'surface', 'position', 'length', 'area', 'jerk'}
    free : {'pose', 'position'}
        Optimise P and Q (the tool axis too) or P only (tool axis by SLERP of the knots).
    axis_length : float
        d = |PQ|, m.
    area_form : {'source', 'geometric'}
        Area element of the ``surface`` and ``area`` objectives (module notes).
    constraints : sequence of str
        Any of ``position, velocity, acceleration, jerk, torque, singularity``; limits
        the robot does not define are skipped. Knots and reachability always apply.
    epsilon : float
        Lower bound of the condition index.
    method : {'slsqp', 'de'}
        Multi-start SLSQP (``starts``; start 0 is the reference through the knots) or
        differential evolution (global, polished by SLSQP).
    samples : int
        Uniform samples for the constraints (≥ 11).
    config : str, optional
        Configuration branch for closed-form IK (default: the branch of the first solution
        of the first knot nearest to ``q_seed``).
    q_seed : array_like, optional
        Seed for the branch and whole turns (default the robot's home).
    progress : callable, optional
        ``progress(done, total, best)``.

    Returns
    -------
    OptimizationResult
        ``baseline``: the objective of the reference through the knots (a straight line
        and SLERP for two knots); ``trajectory``: the optimised
        :class:`~motionstack.cartesian.RuledPoseTrajectory` (the result samples as it);
        ``extra``: ``surface``, ``q`` samples, ``problem``. A result that violates a
        constraint has status INFEASIBLE (``unwrap()`` raises; otherwise it returns the
        trajectory).

    Raises
    ------
    InvalidInput
        Malformed knots, options or an unreachable first knot.
    """
    if not isinstance(robot, Robot):
        raise InvalidInput(f"`robot` must be a Robot, got {type(robot).__name__}")
    K = _as_knots(knots)
    m = K.shape[0]
    if m < 2:
        raise InvalidInput(f"`knots` needs at least two poses, got {m}")
    T = as_positive_scalar("duration", duration)
    check_choice("objective", objective, OBJECTIVES)
    check_choice("free", free, ("pose", "position"))
    check_choice("area_form", area_form, ("source", "geometric"))
    for name in constraints:
        check_choice("constraints", name, CONSTRAINT_NAMES)
    d = as_positive_scalar("axis_length", axis_length)
    eps = as_positive_scalar("epsilon", epsilon)
    if not isinstance(samples, int) or samples < 11:
        raise InvalidInput(f"`samples` must be an integer ≥ 11, got {samples!r}")
    if knot_times is None:
        u = np.linspace(0.0, 1.0, m)
    else:
        kt = np.asarray(knot_times, dtype=float)
        if kt.shape != (m,) or not np.all(np.isfinite(kt)) or abs(kt[0]) > 1e-12 or abs(kt[-1] - T) > 1e-9 * T:
            raise InvalidInput(f"`knot_times` must be {m} times from 0 to duration={T:.6g}, got {kt.tolist()}")
        u = kt / T
    basis = CurveBasis(curve, order)
    seed_q = robot.home if q_seed is None else np.asarray(q_seed, dtype=float)
    if robot.closed_form is not None and config is None:
        sols = robot.ik(K[0], near=seed_q)
        if len(sols) == 0:
            raise InvalidInput(f"the first knot is not reachable by {robot.name}: {sols.reason}")
        best = min(sols, key=lambda s: float(np.abs(s.q - seed_q).sum()))
        config, seed_q = str(best.config), best.q
    prob = PoseProblem(robot, K, u, basis, duration=T, axis_length=d, objective=objective, free=free,
                       constraints=constraints, epsilon=eps, samples=samples, config=config, q_seed=seed_q,
                       area_form=area_form)
    span = float(np.ptp(K[:, :3, 3], axis=0).max()) or d
    solver_problem = Problem(n=prob.interp.dim * prob.interp.free, f=prob.objective_value, g=prob.constraint_vector,
                             scale=0.05 * span, bound=0.5 * span)
    out = solve(solver_problem, method=method, starts=starts, seed=seed, maxiter=maxiter, progress=progress)
    value, err = prob.adaptive_objective(out.z)
    base, _ = prob.adaptive_objective(np.zeros_like(out.z))
    report = prob.report(out.z)
    feasible = all(c.satisfied for c in report)
    status = (OptimizationStatus.INFEASIBLE if not feasible
              else OptimizationStatus.OPTIMAL if out.converged else OptimizationStatus.FEASIBLE)
    c = prob.interp.coefficients(out.z)
    names = ["x", "y", "z", "x2", "y2", "z2"][: c.shape[0]]
    surface = prob.surface(out.z)
    traj = surface.to_pose_trajectory(duration=T, reference=K[:, :3, :3], reference_times=u * T)
    ev = prob.evaluate(out.z)
    return OptimizationResult(
        objective=value, objective_error=err, baseline=base, constraints=report, trajectory=traj,
        coefficients={n: row.tolist() for n, row in zip(names, c, strict=True)}, curve=curve, method=method,
        iterations=out.iterations, evaluations=out.evaluations, starts=out.starts, solve_time=out.solve_time,
        status=status, message="" if feasible else "constraint violated: " + ", ".join(
            x.name for x in report if not x.satisfied),
        extra={"surface": surface, "t": prob.uc * T, "q": ev["qc"], "config": config,
               "problem": prob, "z": out.z},
    )
