"""Numeric inverse kinematics: damped least squares with a null-space secondary task.

The closed-loop inverse kinematics of [Rocco, p. 96], iterated to convergence::

    Δq = (JᵀJ + λI)⁻¹ Jᵀ e  +  (I − J#J)·k0·∇w(q)

with ``e = [p_d − p; log(R_d Rᵀ)]`` the world-frame pose error, the damping
``λ = ½‖e‖² + λ̄`` of Sugihara (2011, "Solvability-unconcerned inverse kinematics by the
Levenberg–Marquardt method") — large far from the goal, small near it, so steps stay
bounded near singularities yet converge quadratically — and ``w`` an optional secondary
objective (joint-limit avoidance, Liégeois 1977, or manipulability) acting only in the
null space of the task. Joints are clamped to their limits after every step, and a joint
already on a limit that the step would push further out is held there while the step is
re-solved for the others (so convergence stays quadratic on the limit); a failed
attempt restarts from a random configuration within the limits (seeded, reproducible).

The solvers take an :class:`IKModel` — the serial chain with its base and tool, the
joint limits and the restart box as plain arrays — built from a robot
(:meth:`IKModel.from_robot`) or any pinocchio model (:meth:`IKModel.from_pinocchio`).
Without a secondary objective (the common case) the iteration runs compiled
(:mod:`.compiled_kinematics`); with one it runs the general loop below, in Python.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike
from scipy.linalg.lapack import dposv

from ..errors import InvalidInput
from ..spatial import as_pose
from ..validation import as_float_array, as_positive_scalar, check_choice
from .compiled_kinematics import (
    CONVERGED,
    DAMPING,
    LM_DOWN,
    LM_LAMBDA0,
    LM_LAMBDA_MAX,
    LM_UP,
    NOT_CONVERGED,
    cholesky_solve,
    fk_jacobian_into,
    hold_at_limits,
    lm_batch,
    lm_pose,
    normal_equations,
    pose_error,
    restart_sample,
)
from .ik_model import IKModel
from .ik_results import IKStatus, NumericIKBatch, NumericIKResult

__all__ = ["DAMPING", "IKMode", "IKModel", "Secondary", "as_one_pose", "solve", "solve_batch"]

IKMode = Literal["pose", "position"]
Secondary = Literal["none", "joint_limits", "manipulability"]
_MODES: tuple[str, ...] = ("pose", "position")
_SECONDARY: tuple[str, ...] = ("none", "joint_limits", "manipulability")
_FD_STEP = 1e-6  # rad, finite-difference step of the manipulability gradient
#: The secondary objective stops when its null-space step is shorter than this (rad).
SECONDARY_STOP = 1e-6
_MASK64 = (1 << 64) - 1
_INT64_MAX = (1 << 63) - 1
_F64 = np.dtype(np.float64)
_STATUS = (IKStatus.CONVERGED, IKStatus.NOT_CONVERGED)


# --- argument checks ----------------------------------------------------------------------

_isfinite = math.isfinite


def as_one_pose(T: ArrayLike, *, hint: str = "") -> np.ndarray:
    """``T`` validated as one pose (4, 4), C-contiguous float64: a cheap check, else ``as_pose``.

    The fast check accepts only what :func:`~motionstack.spatial.as_pose` accepts (finite,
    bottom row within 1e-9 of [0, 0, 0, 1], |RᵀR − I| ≤ 1e-6 and det R > 0), on plain
    floats; anything else goes through ``as_pose``, which raises with its usual message.

    Raises
    ------
    InvalidInput
        Not a pose, or not one pose (``hint`` is appended to that message).
    """
    if type(T) is np.ndarray and T.dtype == np.float64 and T.shape == (4, 4):
        (a, b, c, x), (d, e, f, y), (g, h, i, z), (w0, w1, w2, w3) = T.tolist()
        if (_isfinite(a + b + c + d + e + f + g + h + i + x + y + z + w0 + w1 + w2 + w3)
                and max(abs(w0), abs(w1), abs(w2), abs(w3 - 1.0)) <= 1e-9
                and max(abs(a * a + d * d + g * g - 1.0), abs(b * b + e * e + h * h - 1.0),
                        abs(c * c + f * f + i * i - 1.0), abs(a * b + d * e + g * h),
                        abs(a * c + d * f + g * i), abs(b * c + e * f + h * i)) <= 1e-6
                and a * (e * i - h * f) - d * (b * i - h * c) + g * (b * f - e * c) > 0.0):
            return T if T.flags.c_contiguous else np.ascontiguousarray(T)
    Tt = as_pose("T", T)
    if Tt.shape != (4, 4):
        raise InvalidInput(f"`T` must be one pose of shape (4, 4), got {Tt.shape}{hint}")
    return np.ascontiguousarray(Tt)


def _seed(model: IKModel, q_seed: ArrayLike) -> np.ndarray:
    """``q_seed`` as one finite C-contiguous configuration (dof,)."""
    n = model.dof
    if (type(q_seed) is np.ndarray and q_seed.dtype == np.float64 and q_seed.shape == (n,)
            and q_seed.flags.c_contiguous and _isfinite(sum(q_seed.tolist()))):
        return q_seed
    q0 = as_float_array("q_seed", q_seed)
    if q0.shape != (n,):
        raise InvalidInput(f"`q_seed` must have shape ({n},), got {q0.shape} — hint: one value per "
                           f"joint of {model.name}, rad (m for prismatic)")
    return np.ascontiguousarray(q0)


def _positive(name: str, value: object) -> float:
    """``as_positive_scalar`` with a fast path for a plain finite positive float."""
    if type(value) is float and 0.0 < value < math.inf:
        return value
    return as_positive_scalar(name, value)


def _counts(max_iterations: object, restarts: object, seed: object) -> int:
    """Check the integer options; returns ``seed`` as the kernels' int64 (its low 64 bits)."""
    for name, v, least in (("max_iterations", max_iterations, 1), ("restarts", restarts, 0),
                           ("seed", seed, 0)):
        if not isinstance(v, (int, np.integer)) or isinstance(v, bool) or v < least:
            raise InvalidInput(f"`{name}` must be an integer ≥ {least}, got {v!r}")
    bits = int(seed) & _MASK64   # type: ignore[call-overload]
    return bits - (1 << 64) if bits > _INT64_MAX else bits


def _ro(q: np.ndarray) -> np.ndarray:
    q = np.array(q, dtype=float)
    q.setflags(write=False)
    return q


# --- solvers ------------------------------------------------------------------------------

def solve(
    model: IKModel,
    T: ArrayLike,
    q_seed: ArrayLike,
    *,
    mode: IKMode = "pose",
    tol_position: float = 1e-9,
    tol_orientation: float = 1e-9,
    max_iterations: int = 30,
    restarts: int = 40,
    seed: int = 0,
    secondary: Secondary = "none",
    secondary_gain: float = 0.5,
    _general: bool = False,
) -> NumericIKResult:
    """Solve ``fk(q) = T`` numerically from ``q_seed``.

    Parameters
    ----------
    model : IKModel
        The arm (e.g. ``IKModel.from_robot(robot)``; :meth:`Robot.ik_numeric` passes its own).
    T : array_like, shape (4, 4)
        Target TCP pose in the world.
    q_seed : array_like, shape (dof,)
        Starting configuration, rad (clamped into the limits).
    mode : {'pose', 'position'}
        Solve the full pose, or the TCP position only (orientation free).
    tol_position, tol_orientation : float
        Convergence tolerances, m and rad (default 1e-9 each).
    max_iterations : int
        Iterations per attempt.
    restarts : int
        Random restarts after a failed attempt (0 to only try ``q_seed``).
    seed : int
        Seed (≥ 0) of the restart generator: restart k is the same configuration in
        every solve with this seed, so results are reproducible.
    secondary : {'none', 'joint_limits', 'manipulability'}
        Secondary objective maximised in the null space of the task (redundant arms):
        ``w = −½ Σ ((q − q_mid)/half_range)²`` (Liégeois 1977), or manipulability
        √det(JJᵀ). Once the task has converged, steps ``(I − J#J)·k0·∇w`` alternate with
        plain iterations that restore the tolerance, until the null-space step is below
        1e-6 rad or ``max_iterations`` is spent; the converged configuration with the best
        objective is returned, so it always meets the tolerances and is never worse than
        the first one reached.
    secondary_gain : float
        k0, step size of the secondary gradient (rad per unit gradient).

    Returns
    -------
    NumericIKResult
        Status, best ``q``, residual errors, iteration and restart counts. Use
        ``.unwrap()`` to get ``q`` or an :class:`~motionstack.Unreachable`.

    Raises
    ------
    InvalidInput
        Malformed ``T``/``q_seed`` or options (never for a pose that is merely unreachable).

    Notes
    -----
    Without a secondary objective the iteration runs compiled
    (:func:`.compiled_kinematics.lm_pose`); the private ``_general=True`` forces the
    general Python loop, which takes the same steps and which the tests compare it with.

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.robot import load_robot
    >>> ur5 = load_robot("ur5")
    >>> q = np.array([0.3, -1.2, 1.4, -0.5, 1.1, 0.2])
    >>> res = solve(IKModel.from_robot(ur5), ur5.fk(q), q + 0.05)
    >>> res.status.value, bool(np.abs(res.q - q).max() < 1e-8)
    ('converged', True)
    """
    n = model.dof
    if (secondary == "none" and not _general and type(T) is np.ndarray and T.dtype == _F64
            and T.shape == (4, 4) and T.flags.c_contiguous and type(q_seed) is np.ndarray
            and q_seed.dtype == _F64 and q_seed.shape == (n,) and q_seed.flags.c_contiguous
            and type(tol_position) is float and 0.0 < tol_position < math.inf
            and type(tol_orientation) is float and 0.0 < tol_orientation < math.inf
            and type(max_iterations) is int and max_iterations >= 1 and type(restarts) is int
            and restarts >= 0 and type(seed) is int and 0 <= seed <= _INT64_MAX
            and mode in _MODES):
        # The common case in one compiled call, which also checks the pose and the seed.
        q = np.empty(n)
        status, ep, eo, total, attempt = lm_pose(
            model.between, model.revolute, model.bounds, T, q_seed, mode == "pose", tol_position,
            tol_orientation, max_iterations, restarts, seed, True, q)
        if status <= NOT_CONVERGED:
            q.setflags(write=False)
            return NumericIKResult(_STATUS[status], q, ep, eo, total, attempt)
    check_choice("mode", mode, _MODES)
    check_choice("secondary", secondary, _SECONDARY)
    Tt = as_one_pose(T)
    q_start = _seed(model, q_seed)
    tol_p = _positive("tol_position", tol_position)
    tol_o = _positive("tol_orientation", tol_orientation)
    k0 = _positive("secondary_gain", secondary_gain)
    seed64 = _counts(max_iterations, restarts, seed)
    if secondary == "none" and not _general:
        q = np.empty(n)
        status, ep, eo, total, attempt = lm_pose(
            model.between, model.revolute, model.bounds, Tt, q_start, mode == "pose", tol_p, tol_o,
            int(max_iterations), int(restarts), seed64, False, q)
        q.setflags(write=False)
        return NumericIKResult(_STATUS[status], q, ep, eo, total, attempt)
    return _solve_general(model, Tt, q_start, 6 if mode == "pose" else 3, tol_p, tol_o,
                          int(max_iterations), int(restarts), seed64, secondary, k0)


def _solve_general(model: IKModel, Tt: np.ndarray, q_start: np.ndarray, m_rows: int, tol_p: float,
                   tol_o: float, max_iterations: int, restarts: int, seed: int,
                   secondary: str, k0: float) -> NumericIKResult:
    """The iteration of :func:`solve` in Python, with the optional secondary objective.

    Without a secondary objective it takes exactly the steps of the compiled
    :func:`.compiled_kinematics.lm_pose` (it calls the same compiled kinematics, normal
    equations and Cholesky solves, so the two agree bit for bit — also on redundant arms,
    whose null-space drift near convergence is set by rounding).
    """
    between, revolute = model.between, model.revolute
    lo, hi, mid, inv_range2 = model.lower, model.upper, model.mid, model.inv_range2
    n = model.dof
    pose = m_rows == 6
    eye = np.eye(n)
    all_joints = np.arange(n)
    free = np.empty(n, dtype=np.int64)
    L, JtJ, g, dR = np.empty((n, n)), np.empty((n, n)), np.empty(n), np.empty((3, 3))

    def error(q: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
        """Pose error (6,), Jacobian (6, n) and cost ½‖e‖² at ``q``; ‖e_p‖, ‖e_o‖ in ``norms``."""
        T, J, e = np.empty((4, 4)), np.empty((6, n)), np.zeros(6)
        fk_jacobian_into(between, revolute, q, T, J)
        ep2, eo2 = pose_error(Tt, T, e, dR, pose)
        norms[:] = math.sqrt(ep2), math.sqrt(eo2)
        return e, J, 0.5 * (ep2 + eo2)

    def manip(q: np.ndarray) -> float:
        J = error(q)[1][:m_rows]
        return math.sqrt(max(float(np.linalg.det(J @ J.T)), 0.0))

    def objective(q: np.ndarray) -> float:
        if secondary == "joint_limits":
            return -0.5 * float(((q - mid) ** 2) @ inv_range2)
        return manip(q)

    def clamp(q: np.ndarray) -> np.ndarray:
        return np.maximum(lo, np.minimum(hi, q))

    norms = [0.0, 0.0]
    best_w = -math.inf
    best_q, best_err, total_it = clamp(q_start), (math.inf, math.inf), 0
    for attempt in range(restarts + 1):
        if attempt == 0:
            q = clamp(q_start)
        else:
            q = restart_sample(model.sample_low, model.sample_high, seed, attempt - 1)
        e, J, cost = error(q)
        ep, eo = norms
        lam = min(LM_LAMBDA0, cost)   # Sugihara: λ ≈ ½‖e‖² when already close
        converged_q = None
        for _ in range(max_iterations):
            total_it += 1
            ok = ep <= tol_p and eo <= tol_o
            if ok:
                if secondary == "none":
                    converged_q, best_err = q.copy(), (ep, eo)
                    break
                w = objective(q)
                if converged_q is None or w > best_w:
                    converged_q, best_err, best_w = q.copy(), (ep, eo), w
            elif converged_q is None and ep + eo < best_err[0] + best_err[1]:
                best_q, best_err = q.copy(), (ep, eo)
            if ok:
                # Task converged: take one step of the secondary objective in the null space
                # of the task; the following plain iterations restore the tolerance.
                Jr = J[:m_rows]
                if secondary == "joint_limits":
                    grad = -(q - mid) * inv_range2
                else:
                    grad = np.array([(manip(q + _FD_STEP * eye[i]) - manip(q - _FD_STEP * eye[i]))
                                     / (2 * _FD_STEP) for i in range(n)])
                JJt = Jr @ Jr.T
                JJt.flat[:: m_rows + 1] += DAMPING
                _, y, _ = dposv(JJt, Jr @ (k0 * grad))
                dq = k0 * grad - Jr.T @ y
                if math.sqrt(float(dq @ dq)) < SECONDARY_STOP:
                    break
                q = clamp(q + dq)
                e, J, cost = error(q)
                ep, eo = norms
                lam = LM_LAMBDA0
                continue
            normal_equations(J, e, m_rows, JtJ, g)
            d = lam + DAMPING
            dq = np.empty(n)
            if not cholesky_solve(JtJ, d, g, all_joints, n, L, dq):
                lam = min(lam * LM_UP, LM_LAMBDA_MAX)   # not positive definite: damp harder
                continue
            hold_at_limits(JtJ, d, g, q, lo, hi, free, L, dq)
            q_new = clamp(q + dq)
            e_new, J_new, cost_new = error(q_new)
            if cost_new < cost:
                q, e, J, cost = q_new, e_new, J_new, cost_new
                ep, eo = norms
                lam *= LM_DOWN
            else:
                lam = min(lam * LM_UP, LM_LAMBDA_MAX)
        if converged_q is not None:
            return NumericIKResult(IKStatus.CONVERGED, _ro(converged_q), best_err[0], best_err[1],
                                   total_it, attempt)
    return NumericIKResult(IKStatus.NOT_CONVERGED, _ro(best_q), best_err[0], best_err[1], total_it, restarts)


def batch_arguments(model: IKModel, T: ArrayLike, q_seed: ArrayLike, mode: str, tol_position: float,
                    tol_orientation: float, max_iterations: int, restarts: int,
                    seed: int) -> tuple[np.ndarray, np.ndarray, float, float, int]:
    """Validated ``T`` (N, 4, 4), seeds (1 or N, n), tolerances and seed of a batch solve."""
    check_choice("mode", mode, _MODES)
    Tt = as_pose("T", T)
    if Tt.ndim == 2:
        Tt = Tt[None]
    if Tt.ndim != 3:
        raise InvalidInput(f"`T` must have shape (N, 4, 4), got {Tt.shape}")
    N, n = Tt.shape[0], model.dof
    Q0 = as_float_array("q_seed", q_seed)
    if Q0.ndim == 1 and Q0.shape[0] == n:
        Q0 = Q0[None]
    if Q0.ndim != 2 or Q0.shape[1] != n:
        raise InvalidInput(f"wrong argument size: `q_seed` expected shape ({n},) or (N, {n}) for "
                           f"{model.name}, got {Q0.shape} — hint: one value per joint, rad (m for prismatic)")
    if Q0.shape[0] not in (1, N):
        raise InvalidInput(f"wrong argument size: `q_seed` has {Q0.shape[0]} rows for {N} poses")
    tol_p = as_positive_scalar("tol_position", tol_position)
    tol_o = as_positive_scalar("tol_orientation", tol_orientation)
    seed64 = _counts(max_iterations, restarts, seed)
    return np.ascontiguousarray(Tt), np.ascontiguousarray(Q0), tol_p, tol_o, seed64


def solve_batch(
    model: IKModel,
    T: ArrayLike,
    q_seed: ArrayLike,
    *,
    mode: IKMode = "pose",
    tol_position: float = 1e-9,
    tol_orientation: float = 1e-9,
    max_iterations: int = 30,
    restarts: int = 40,
    seed: int = 0,
    parallel: bool = False,
) -> NumericIKBatch:
    """Numeric IK of N poses at once: :func:`solve` of every pose, compiled.

    Parameters
    ----------
    model : IKModel
    T : array_like, shape (N, 4, 4)
        Target TCP poses in the world.
    q_seed : array_like, shape (dof,) or (N, dof)
        Starting configurations.
    parallel : bool
        Spread the poses over numba's threads (``numba.set_num_threads``). Off by
        default: on the shared two-core machine of ``bench/kinematics.py`` it was no
        faster than one thread (each pose costs only a few µs and the other core was
        busy), its first compile takes several seconds, and numba's ``workqueue``
        threading layer must not be entered from two Python threads at once.
    Other parameters as :func:`solve` (no secondary objective).

    Returns
    -------
    NumericIKBatch
        ``q`` (N, dof), ``converged`` (N,), residual errors and iteration counts; poses
        that do not converge keep their best configuration (no exception). Row k equals
        ``solve(model, T[k], q_seed[k], …)`` exactly.

    Raises
    ------
    InvalidInput
        Malformed ``T``/``q_seed`` (shape, NaN) or options.

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.robot import load_robot
    >>> ur5 = load_robot("ur5")
    >>> Q = np.array([[0.3, -1.2, 1.4, -0.5, 1.1, 0.2], [1.0, -0.7, 0.9, 0.4, -1.2, 2.0]])
    >>> batch = solve_batch(IKModel.from_robot(ur5), ur5.fk(Q), Q + 0.05)
    >>> batch.success_rate, bool(np.abs(batch.q - Q).max() < 1e-8)
    (1.0, True)
    """
    if not isinstance(parallel, (bool, np.bool_)):
        raise InvalidInput(f"`parallel` must be True or False, got {parallel!r}")
    Tt, Q0, tol_p, tol_o, seed64 = batch_arguments(model, T, q_seed, mode, tol_position,
                                                   tol_orientation, max_iterations, restarts, seed)
    q, status, ep, eo, iters, _ = lm_batch(
        model.between, model.revolute, model.bounds, Tt, Q0, mode == "pose", tol_p, tol_o, int(max_iterations), int(restarts), seed64,
        parallel=bool(parallel))
    return NumericIKBatch(q=q, converged=status == CONVERGED, position_error=ep,
                          orientation_error=eo, iterations=iters)
