"""Closed-form inverse kinematics, vectorised over N poses and every branch at once.

Each solver works in the chain's own base frame on the *flange* pose (the robot applies
``$BASE`` and ``$TOOL`` before calling it) and returns all branches as columns; the robot
then wraps angles, applies joint limits and picks configurations. Derivations are the
classic geometric ones (Paul & Zhang 1986 for the PUMA; Hawkins 2013 for the UR arms;
the two-link triangle for planar arms and SCARA), restated here in the DH conventions of
the built-in models, with the branch flags defined geometrically in
:mod:`motionstack.robot.configuration`.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass
from itertools import product

import numpy as np

from ..errors import InvalidInput
from ..spatial import zyz_angles
from ..validation import FloatArray
from .configuration import Configuration
from .dh import DHRow

__all__ = [
    "SINGULARITY_SINE",
    "ClosedFormSolver",
    "PlanarThreeLink",
    "PlanarTwoLink",
    "Puma",
    "RawIK",
    "Scara",
    "UniversalRobot",
]

#: A solution is flagged singular when the sine of the angle that vanishes at the
#: singularity (elbow angle, wrist bend q5, wrist-centre offset ratio) is below this.
SINGULARITY_SINE = 1e-6
#: Below this |sin q5| the UR's q6 is taken as free (set from ``near`` or 0).
_FREE_SINE = 1e-12
#: Slack (m) within which a point just past the workspace boundary counts as on it.
_REACH_SLACK = 1e-10
#: Tolerance (rad, m) on the part of a pose a planar arm or SCARA cannot change.
CONSISTENCY_TOL = 1e-7


@dataclass(frozen=True, slots=True, eq=False)
class RawIK:
    """Unfiltered branches: q (N, B, dof), reachable (N, B), singular (N, B).

    ``miss`` (N,) is how far (m) the pose lies outside the workspace on its nearest
    branch (0 when reachable); ``tilt`` (N,) how far (rad or m) the pose departs from the
    poses the arm can take at all (planar arms, SCARA; 0 otherwise).
    """

    q: FloatArray
    reachable: np.ndarray
    singular: np.ndarray
    miss: FloatArray
    tilt: FloatArray


def _two_link(x: FloatArray, y: FloatArray, l1: float, l2: float,
              sign: FloatArray) -> tuple[FloatArray, FloatArray, np.ndarray, FloatArray, np.ndarray]:
    """Two-link triangle: angles (θ1, β) putting the tip of l1·u(θ1) + l2·u(θ1+β) at (x, y).

    ``sign`` (broadcast) chooses the sign of sin β. Returns θ1, β, reachable, miss (m),
    singular. Uses the Heron form of sin β, accurate near the stretched/folded boundary.
    """
    D2 = x * x + y * y
    D = np.sqrt(D2)
    outer = (l1 + l2) ** 2 - D2
    inner = D2 - (l1 - l2) ** 2
    miss = np.maximum(np.maximum(D - (l1 + l2), abs(l1 - l2) - D), 0.0)
    reachable = miss <= _REACH_SLACK
    sin_b = sign * np.sqrt(np.maximum(outer, 0.0) * np.maximum(inner, 0.0)) / (2.0 * l1 * l2)
    cos_b = (D2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
    beta = np.arctan2(sin_b, np.clip(cos_b, -1.0, 1.0))
    th1 = np.arctan2(y, x) - np.arctan2(l2 * sin_b, l1 + l2 * cos_b)
    singular = np.abs(sin_b) < SINGULARITY_SINE
    shape = th1.shape
    if reachable.shape != shape:   # (np.broadcast_to costs more than the whole triangle)
        reachable = np.zeros(shape, dtype=bool) | reachable
        miss = np.zeros(shape) + miss
    return th1, beta, reachable, miss, singular


def _inv(T: FloatArray) -> FloatArray:
    Rt = np.swapaxes(T[..., :3, :3], -1, -2)
    out = np.zeros_like(T)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -(Rt @ T[..., :3, 3, None])[..., 0]
    out[..., 3, 3] = 1.0
    return out


def _columns(first: FloatArray, *rest: FloatArray) -> FloatArray:
    """Joint angles (N, B) — the first full-shaped, the rest broadcast to it — stacked as
    (N, B, dof); cheaper than ``np.stack`` of ``np.broadcast_to`` for the one-pose case."""
    out = np.empty(first.shape + (1 + len(rest),))
    out[..., 0] = first
    for i, col in enumerate(rest, 1):
        out[..., i] = col
    return out


def _dh(theta: FloatArray, d: float, a: float, alpha: float) -> FloatArray:
    """Standard DH link transforms Rz(θ)Tz(d)Tx(a)Rx(α), shape theta.shape + (4, 4)."""
    c, s = np.cos(theta), np.sin(theta)
    ca, sa = np.cos(alpha), np.sin(alpha)
    T = np.zeros(np.shape(theta) + (4, 4))
    T[..., 0, 0], T[..., 0, 1], T[..., 0, 2], T[..., 0, 3] = c, -s * ca, s * sa, a * c
    T[..., 1, 0], T[..., 1, 1], T[..., 1, 2], T[..., 1, 3] = s, c * ca, -c * sa, a * s
    T[..., 2, 1], T[..., 2, 2], T[..., 2, 3] = sa, ca, d
    T[..., 3, 3] = 1.0
    return T


def _check_pattern(kind: str, rows: tuple[DHRow, ...], pattern: list[dict[str, float | str]]) -> None:
    """Raise unless the DH rows have the fixed entries a closed-form solver relies on."""
    if len(rows) != len(pattern):
        raise InvalidInput(
            f"the {kind} closed-form solver needs {len(pattern)} DH rows, got {len(rows)}"
        )
    for i, (row, want) in enumerate(zip(rows, pattern, strict=True)):
        for key, val in want.items():
            got = getattr(row, key)
            ok = got == val if isinstance(val, str) else abs(got - val) < 1e-12
            if not ok:
                label = f" ({row.name})" if row.name else ""
                raise InvalidInput(
                    f"the {kind} closed-form solver needs DH row {i + 1}{label} `{key}` = {val!r}, "
                    f"got {got!r} — use `ik_numeric` for this robot"
                )


class ClosedFormSolver(ABC):
    """All branches of a robot family's inverse kinematics, vectorised over poses."""

    #: Branch of each output column.
    configs: tuple[Configuration, ...]
    #: Short name of the family (for messages and ``robots`` listings).
    family: str
    #: Whether the solver honours the orientation of the target (False: position only).
    full_pose: bool = True

    @abstractmethod
    def solve(self, T_base_tcp: FloatArray, tool: FloatArray, *, near: FloatArray | None = None) -> RawIK:
        """All branches for target TCP poses (N, 4, 4) in the chain base frame.

        ``near`` (N, dof), optional, resolves joints that a singular pose leaves free.
        """

    @abstractmethod
    def classify(self, q: FloatArray, tool: FloatArray) -> np.ndarray:
        """Index into :attr:`configs` of the branch each configuration (N, dof) lies on."""


def _configs(*flags: tuple[str, tuple[str, ...]]) -> tuple[Configuration, ...]:
    names = [f for f, _ in flags]
    return tuple(Configuration(**dict(zip(names, vals, strict=True))) for vals in product(*(v for _, v in flags)))


def _index(*bits: np.ndarray) -> np.ndarray:
    """Column index from per-flag bits (0 = first value), first flag most significant."""
    idx = np.zeros(bits[0].shape, dtype=int)
    for b in bits:
        idx = 2 * idx + b.astype(int)
    return idx


# --- planar arms ----------------------------------------------------------------------

class PlanarTwoLink(ClosedFormSolver):
    """Two-link planar arm (links ``l1``, ``l2`` in the base x–y plane): position only.

    A 2R arm has two degrees of freedom, so only the tool point's (x, y) is solved for;
    the target's orientation is not honoured (it follows from the position), and its z
    must equal the tool's height above the plane. The tool offset is folded into the
    second link, so the TCP — not the flange — reaches the point. Elbow ``up`` means
    the elbow lies counter-clockwise of the shoulder–TCP line, seen from +z.
    """

    family = "planar 2R"
    full_pose = False
    configs = _configs(("elbow", ("up", "down")))

    def __init__(self, l1: float, l2: float) -> None:
        self.l1, self.l2 = float(l1), float(l2)

    @classmethod
    def from_dh(cls, rows: tuple[DHRow, ...]) -> PlanarTwoLink:
        """The solver for a standard DH table; raises :class:`InvalidInput` if the table does not fit."""
        _check_pattern(cls.family, rows, [{"alpha": 0.0, "d": 0.0, "theta": 0.0, "joint": "revolute"}] * 2)
        return cls(rows[0].a, rows[1].a)

    def _link2(self, tool: FloatArray) -> tuple[float, float]:
        tx, ty = tool[0, 3], tool[1, 3]
        return float(np.hypot(self.l2 + tx, ty)), float(np.arctan2(ty, self.l2 + tx))

    def solve(self, T_base_tcp: FloatArray, tool: FloatArray, *, near: FloatArray | None = None) -> RawIK:
        """Every branch for N target poses in the chain base frame (see :meth:`ClosedFormSolver.solve`)."""
        L2, psi = self._link2(tool)
        p = T_base_tcp[:, :3, 3]
        sign = np.array([-1.0, 1.0])  # up: sin β < 0
        th1, beta, ok, miss, sing = _two_link(p[:, 0, None], p[:, 1, None], self.l1, L2, sign)
        q = _columns(th1, beta - psi)
        tilt = np.abs(p[:, 2] - tool[2, 3])
        ok = ok & (tilt <= CONSISTENCY_TOL)[:, None]
        return RawIK(q, ok, sing, miss.min(axis=1), tilt)

    def classify(self, q: FloatArray, tool: FloatArray) -> np.ndarray:
        """Branch index of each configuration (N, dof) (see :meth:`ClosedFormSolver.classify`)."""
        _, psi = self._link2(tool)
        return _index(np.sin(q[:, 1] + psi) > 0.0)


def _planar_orientation(T: FloatArray, down: bool) -> tuple[FloatArray, FloatArray]:
    """Rotation about the base z of a flange whose z axis should be ±z; and the tilt (rad)."""
    z = T[:, :3, 2]
    tilt = np.arctan2(np.hypot(z[:, 0], z[:, 1]), -z[:, 2] if down else z[:, 2])
    return np.arctan2(T[:, 1, 0], T[:, 0, 0]), tilt


class PlanarThreeLink(ClosedFormSolver):
    """Three-link planar arm: position (x, y) and orientation φ = q1 + q2 + q3 of the flange.

    The wrist point ``p − l3·(cos φ, sin φ)`` is solved as a two-link triangle. The target
    must lie in the base plane (z = 0) with its z axis along the base z.
    """

    family = "planar 3R"
    configs = _configs(("elbow", ("up", "down")))

    def __init__(self, l1: float, l2: float, l3: float) -> None:
        self.l1, self.l2, self.l3 = float(l1), float(l2), float(l3)

    @classmethod
    def from_dh(cls, rows: tuple[DHRow, ...]) -> PlanarThreeLink:
        """The solver for a standard DH table; raises :class:`InvalidInput` if the table does not fit."""
        _check_pattern(cls.family, rows, [{"alpha": 0.0, "d": 0.0, "theta": 0.0, "joint": "revolute"}] * 3)
        return cls(rows[0].a, rows[1].a, rows[2].a)

    def solve(self, T_base_tcp: FloatArray, tool: FloatArray, *, near: FloatArray | None = None) -> RawIK:
        """Every branch for N target poses in the chain base frame (see :meth:`ClosedFormSolver.solve`)."""
        F = T_base_tcp @ _inv(tool)
        phi, tilt = _planar_orientation(F, down=False)
        tilt = np.maximum(tilt, np.abs(F[:, 2, 3]))
        wx = F[:, 0, 3] - self.l3 * np.cos(phi)
        wy = F[:, 1, 3] - self.l3 * np.sin(phi)
        th1, th2, ok, miss, sing = _two_link(wx[:, None], wy[:, None], self.l1, self.l2, np.array([-1.0, 1.0]))
        q = _columns(th1, th2, phi[:, None] - th1 - th2)
        ok = ok & (tilt <= CONSISTENCY_TOL)[:, None]
        return RawIK(q, ok, sing, miss.min(axis=1), tilt)

    def classify(self, q: FloatArray, tool: FloatArray) -> np.ndarray:
        """Branch index of each configuration (N, dof) (see :meth:`ClosedFormSolver.classify`)."""
        return _index(np.sin(q[:, 1]) > 0.0)


class Scara(ClosedFormSolver):
    """SCARA (RRPR) in the DH form of the Adept Cobra 600 model (Corke, Robotics Toolbox).

    Rows ``[θ1, d1, a1, 0]``, ``[θ2, 0, a2, π]``, prismatic ``[0, q3, 0, 0]``, ``[θ4, 0, 0, 0]``:
    the flange z axis points down, its height is ``d1 − q3`` and its rotation about z is
    ``q1 + q2 − q4``. Shoulder ``right`` is the right-handed arm (``sin q2 ≥ 0``).
    """

    family = "SCARA"
    configs = _configs(("shoulder", ("right", "left")))

    def __init__(self, a1: float, a2: float, d1: float) -> None:
        self.a1, self.a2, self.d1 = float(a1), float(a2), float(d1)

    @classmethod
    def from_dh(cls, rows: tuple[DHRow, ...]) -> Scara:
        """The solver for a standard DH table; raises :class:`InvalidInput` if the table does not fit."""
        _check_pattern(cls.family, rows, [
            {"alpha": 0.0, "theta": 0.0, "joint": "revolute"},
            {"alpha": np.pi, "d": 0.0, "theta": 0.0, "joint": "revolute"},
            {"a": 0.0, "alpha": 0.0, "d": 0.0, "theta": 0.0, "joint": "prismatic"},
            {"a": 0.0, "alpha": 0.0, "d": 0.0, "theta": 0.0, "joint": "revolute"},
        ])
        return cls(rows[0].a, rows[1].a, rows[0].d)

    def solve(self, T_base_tcp: FloatArray, tool: FloatArray, *, near: FloatArray | None = None) -> RawIK:
        """Every branch for N target poses in the chain base frame (see :meth:`ClosedFormSolver.solve`)."""
        F = T_base_tcp @ _inv(tool)
        psi, tilt = _planar_orientation(F, down=True)
        sign = np.array([1.0, -1.0])  # right-handed: sin q2 > 0
        th1, th2, ok, miss, sing = _two_link(F[:, 0, 3, None], F[:, 1, 3, None], self.a1, self.a2, sign)
        q = _columns(th1, th2, (self.d1 - F[:, 2, 3])[:, None], th1 + th2 - psi[:, None])
        ok = ok & (tilt <= CONSISTENCY_TOL)[:, None]
        return RawIK(q, ok, sing, miss.min(axis=1), tilt)

    def classify(self, q: FloatArray, tool: FloatArray) -> np.ndarray:
        """Branch index of each configuration (N, dof) (see :meth:`ClosedFormSolver.classify`)."""
        return _index(np.sin(q[:, 1]) < 0.0)


# --- six-axis arms --------------------------------------------------------------------

_SIX_CONFIGS = _configs(("shoulder", ("right", "left")), ("elbow", ("up", "down")), ("wrist", ("noflip", "flip")))
# Per column: sign of the shoulder root (+1 right), elbow bit (0 up), wrist bit (0 noflip).
_SHOULDER = np.array([1.0 if c.shoulder == "right" else -1.0 for c in _SIX_CONFIGS])
_ELBOW_UP = np.array([c.elbow == "up" for c in _SIX_CONFIGS])
_FLIP = np.array([c.wrist == "flip" for c in _SIX_CONFIGS])


def _shoulder_angle(
    px: FloatArray, py: FloatArray, offset: float
) -> tuple[FloatArray, FloatArray, np.ndarray, FloatArray, np.ndarray]:
    """θ1 of both shoulder branches for a point whose xy is Rz(θ1)·(X, −offset).

    Returns θ1 (N, 8), X (N, 8), reachable (N, 8), miss (N,), singular (N, 8). The right
    shoulder has ``offset · X > 0`` (module configuration docs).
    """
    r2 = px * px + py * py
    miss = np.maximum(abs(offset) - np.sqrt(r2), 0.0)
    X = _SHOULDER * np.sign(offset if offset != 0 else 1.0) * np.sqrt(np.maximum(r2 - offset * offset, 0.0))[:, None]
    th1 = np.arctan2(py, px)[:, None] - np.arctan2(-offset, X)
    sing = np.abs(X) < SINGULARITY_SINE * max(abs(offset), 1.0)
    return th1, X, (miss <= _REACH_SLACK)[:, None], miss, sing


class Puma(ClosedFormSolver):
    """PUMA-type arm with a spherical wrist, standard DH as in Corke's Puma560 model.

    α = (π/2, 0, −π/2, π/2, −π/2, 0), a = (0, a2, a3, 0, 0, 0), d = (d1, 0, d3, d4, 0, d6),
    zero angle offsets. The wrist centre ``p − d6·z`` gives q1 (shoulder branch) and, as a
    triangle of ``a2`` and ``√(a3² + d4²)``, q2 and q3 (elbow branch); the wrist rotation
    ``R36 = Rz(q4)·Ry(−q5)·Rz(q6)`` gives q4..q6 (flip branch). Paul & Zhang (1986).
    """

    family = "PUMA (spherical wrist)"
    configs = _SIX_CONFIGS

    def __init__(self, d1: float, a2: float, a3: float, d3: float, d4: float, d6: float = 0.0) -> None:
        self.d1, self.a2, self.a3, self.d3, self.d4, self.d6 = map(float, (d1, a2, a3, d3, d4, d6))
        self.L3 = float(np.hypot(a3, d4))
        self.phi = float(np.arctan2(d4, a3))

    @classmethod
    def from_dh(cls, rows: tuple[DHRow, ...]) -> Puma:
        """The solver for a standard DH table; raises :class:`InvalidInput` if the table does not fit."""
        h = np.pi / 2
        _check_pattern(cls.family, rows, [
            {"alpha": h, "a": 0.0, "theta": 0.0, "joint": "revolute"},
            {"alpha": 0.0, "d": 0.0, "theta": 0.0, "joint": "revolute"},
            {"alpha": -h, "theta": 0.0, "joint": "revolute"},
            {"alpha": h, "a": 0.0, "theta": 0.0, "joint": "revolute"},
            {"alpha": -h, "a": 0.0, "d": 0.0, "theta": 0.0, "joint": "revolute"},
            {"alpha": 0.0, "a": 0.0, "theta": 0.0, "joint": "revolute"},
        ])
        return cls(rows[0].d, rows[1].a, rows[2].a, rows[2].d, rows[3].d, rows[5].d)

    def solve(self, T_base_tcp: FloatArray, tool: FloatArray, *, near: FloatArray | None = None) -> RawIK:
        """Every branch for N target poses in the chain base frame (see :meth:`ClosedFormSolver.solve`)."""
        F = T_base_tcp @ _inv(tool)
        w = F[:, :3, 3] - self.d6 * F[:, :3, 2]
        th1, X, ok1, miss1, sing1 = _shoulder_angle(w[:, 0], w[:, 1], self.d3)
        Y = (w[:, 2] - self.d1)[:, None]
        sign = np.where(_ELBOW_UP, -1.0, 1.0) * np.where(X >= 0.0, 1.0, -1.0)
        th2, beta, ok2, miss2, sing2 = _two_link(X, Y, self.a2, self.L3, sign)
        th3 = beta - self.phi
        # R03 = Rz(q1)·Rx(π/2)·Rz(q2 + q3)·Rx(−π/2); M = R03ᵀ·R = Rz(q4)·Ry(−q5)·Rz(q6).
        # The two wrist branches (adjacent columns) share q1..q3, hence M: compute it once.
        c1, s1 = np.cos(th1[:, ::2]), np.sin(th1[:, ::2])
        t23 = (th2 + th3)[:, ::2]
        c23, s23 = np.cos(t23), np.sin(t23)
        R03 = np.empty(c1.shape + (3, 3))
        R03[..., 0, 0], R03[..., 0, 1], R03[..., 0, 2] = c1 * c23, -s1, -c1 * s23
        R03[..., 1, 0], R03[..., 1, 1], R03[..., 1, 2] = s1 * c23, c1, -s1 * s23
        R03[..., 2, 0], R03[..., 2, 1], R03[..., 2, 2] = s23, 0.0, c23
        M = np.swapaxes(R03, -1, -2) @ F[:, None, :3, :3]
        # ZYZ angles of M, exact in q4 ± q6 near the wrist singularity (q5 → 0), where
        # only that sum is determined; at q5 = 0 it is all put in q4.
        ABC = zyz_angles(M).repeat(2, axis=1)
        A, B, C = ABC[..., 0], ABC[..., 1], ABC[..., 2]
        lock = np.sin(B) < SINGULARITY_SINE
        # B ≥ 0 is q5 = −B ≤ 0 (flip); the other branch is (A + π, B, C + π).
        th4 = np.where(_FLIP, A, A + np.pi)
        th5 = np.where(_FLIP, -B, B)
        th6 = np.where(_FLIP, C, C + np.pi)
        q = _columns(th1, th2, th3, th4, th5, th6)
        ok = ok1 & ok2
        miss = np.where(miss1 > 0, miss1, miss2.min(axis=1))
        return RawIK(q, ok, sing1 | sing2 | lock, miss, np.zeros_like(miss))

    def classify(self, q: FloatArray, tool: FloatArray) -> np.ndarray:
        """Branch index of each configuration (N, dof) (see :meth:`ClosedFormSolver.classify`)."""
        c2 = np.cos(q[:, 1])
        c23, s23 = np.cos(q[:, 1] + q[:, 2]), np.sin(q[:, 1] + q[:, 2])
        X = self.a2 * c2 + self.a3 * c23 - self.d4 * s23
        beta = q[:, 2] + self.phi
        left = self.d3 * X < 0.0 if self.d3 != 0 else X < 0.0
        down = np.sign(X) * np.sin(beta) > 0.0
        flip = np.sin(q[:, 4]) < 0.0
        return _index(left, down, flip)


class UniversalRobot(ClosedFormSolver):
    """Universal Robots arms (UR3/5/10 family), standard DH as published by the maker.

    α = (π/2, 0, 0, π/2, −π/2, 0), a = (0, a2, a3, 0, 0, 0) with a2·a3 > 0,
    d = (d1, 0, 0, d4, d5, d6). From Hawkins (2013), "Analytic inverse kinematics for the
    Universal Robots UR-5/UR-10 arms": q1 from the point ``p − d6·z`` (shoulder branch),
    q5 from ``z · z1`` (wrist branch), q6 from the base z1 axis seen in the flange frame,
    then q2, q3 (elbow branch), q4 from the planar 3-link sub-chain.
    """

    family = "Universal Robots"
    configs = _SIX_CONFIGS

    def __init__(self, d1: float, a2: float, a3: float, d4: float, d5: float, d6: float) -> None:
        if a2 * a3 <= 0:
            raise InvalidInput(f"UR solver needs a2·a3 > 0 (same sign), got a2={a2!r}, a3={a3!r}")
        self.d1, self.a2, self.a3, self.d4, self.d5, self.d6 = map(float, (d1, a2, a3, d4, d5, d6))

    @classmethod
    def from_dh(cls, rows: tuple[DHRow, ...]) -> UniversalRobot:
        """The solver for a standard DH table; raises :class:`InvalidInput` if the table does not fit."""
        h = np.pi / 2
        _check_pattern(cls.family, rows, [
            {"alpha": h, "a": 0.0, "theta": 0.0, "joint": "revolute"},
            {"alpha": 0.0, "d": 0.0, "theta": 0.0, "joint": "revolute"},
            {"alpha": 0.0, "d": 0.0, "theta": 0.0, "joint": "revolute"},
            {"alpha": h, "a": 0.0, "theta": 0.0, "joint": "revolute"},
            {"alpha": -h, "a": 0.0, "theta": 0.0, "joint": "revolute"},
            {"alpha": 0.0, "a": 0.0, "theta": 0.0, "joint": "revolute"},
        ])
        return cls(rows[0].d, rows[1].a, rows[2].a, rows[3].d, rows[4].d, rows[5].d)

    def solve(self, T_base_tcp: FloatArray, tool: FloatArray, *, near: FloatArray | None = None) -> RawIK:
        """Every branch for N target poses in the chain base frame (see :meth:`ClosedFormSolver.solve`)."""
        F = T_base_tcp @ _inv(tool)
        N = F.shape[0]
        p5 = F[:, :3, 3] - self.d6 * F[:, :3, 2]
        th1, _, ok1, miss1, sing1 = _shoulder_angle(p5[:, 0], p5[:, 1], self.d4)
        s1, c1 = np.sin(th1), np.cos(th1)
        # z1 = (s1, −c1, 0) seen in the flange frame is u = (s5·c6, −s5·s6, c5): q5 and q6
        # from u (|sin q5| as a norm keeps full accuracy next to the wrist singularity).
        ux = F[:, None, 0, 0] * s1 - F[:, None, 1, 0] * c1
        uy = F[:, None, 0, 1] * s1 - F[:, None, 1, 1] * c1
        uz = F[:, None, 0, 2] * s1 - F[:, None, 1, 2] * c1
        s5 = np.where(_FLIP, -1.0, 1.0) * np.hypot(ux, uy)
        th5 = np.arctan2(s5, uz)
        lock = np.abs(s5) < SINGULARITY_SINE
        sg = np.where(s5 >= 0.0, 1.0, -1.0)
        # At q5 = 0 only q2 + q3 + q4 + q6 is fixed: take q6 from `near`, else 0. Below
        # |sin q5| = 1e-12 (q6 would be noise) doing so costs < 1e-11 in the pose.
        free6 = 0.0 if near is None else near[:, 5, None]
        th6 = np.where(np.abs(s5) < _FREE_SINE, free6, np.arctan2(-uy * sg, ux * sg))
        # T14 = T01⁻¹·F·T46⁻¹, only the entries needed (x axis and origin in the arm plane):
        # rows 0, 1 of T01⁻¹·F are c1·F0 + s1·F1 and F2 − d1·e4; columns 0 and 3 of T46⁻¹
        # are (c5c6, −c5s6, −s5) and (d5·s6, d5·c6, −d6).
        c5, c6, s6 = np.cos(th5), np.cos(th6), np.sin(th6)
        sn5 = np.sin(th5)
        F0, F1, F2 = F[:, None, 0, :], F[:, None, 1, :], F[:, None, 2, :]
        r0 = [c1 * F0[..., k] + s1 * F1[..., k] for k in range(4)]
        r1 = [F2[..., k] for k in range(4)]   # (N, 1), broadcast against the branches
        col0 = (c5 * c6, -c5 * s6, -sn5)
        col3 = (self.d5 * s6, self.d5 * c6, np.full(th1.shape, -self.d6))
        x4x = r0[0] * col0[0] + r0[1] * col0[1] + r0[2] * col0[2]
        x4y = r1[0] * col0[0] + r1[1] * col0[1] + r1[2] * col0[2]
        X3 = r0[0] * col3[0] + r0[1] * col3[1] + r0[2] * col3[2] + r0[3]
        Y3 = r1[0] * col3[0] + r1[1] * col3[1] + r1[2] * col3[2] + r1[3] - self.d1
        sgn = 1.0 if self.a2 > 0 else -1.0  # solve the triangle of |a2|, |a3| on sgn·(X3, Y3)
        up_sign = -np.where(X3 >= 0.0, 1.0, -1.0)  # elbow up: sign(X3)·sin q3 < 0
        sign = np.where(_ELBOW_UP, up_sign, -up_sign)
        th2, th3, ok2, miss2, sing2 = _two_link(sgn * X3, sgn * Y3, abs(self.a2), abs(self.a3), sign)
        th4 = np.arctan2(x4y, x4x) - th2 - th3
        q = _columns(th1, th2, th3, th4, th5, th6)
        miss = np.where(miss1 > 0, miss1, miss2.min(axis=1))
        return RawIK(q, ok1 & ok2, sing1 | sing2 | lock, miss, np.zeros(N))

    def classify(self, q: FloatArray, tool: FloatArray) -> np.ndarray:
        """Branch index of each configuration (N, dof) (see :meth:`ClosedFormSolver.classify`)."""
        c2 = np.cos(q[:, 1])
        c23 = np.cos(q[:, 1] + q[:, 2])
        s234 = np.sin(q[:, 1] + q[:, 2] + q[:, 3])
        X3 = self.a2 * c2 + self.a3 * c23
        X5 = X3 + self.d5 * s234
        left = self.d4 * X5 < 0.0
        down = np.sign(X3) * np.sin(q[:, 2]) > 0.0
        flip = np.sin(q[:, 4]) < 0.0
        return _index(left, down, flip)
