"""Over-fly: concatenating two motions without stopping at the corner ([Niku, §5.6]).

From A to C via B at constant speed ``v1`` on AB and ``v2`` on BC, the transition has
constant acceleration for ``ΔT``:

    p̈ = (v2·K_BC − v1·K_AB)/ΔT,   ṗ(t) = v1·K_AB + (t/ΔT)(v2·K_BC − v1·K_AB),
    p(t) = A′ + v1·K_AB·t + (t²/(2ΔT))(v2·K_BC − v1·K_AB),

departing ``d1 = v1·ΔT/2`` before B (at A′) and landing ``d2 = v2·ΔT/2`` after B (at C′);
the transition lies in the plane of AB and BC. Give ``duration`` (ΔT) or ``depart`` (d1).

:func:`blend` generalises it to any two paths meeting at a point (line → arc, arc → line):
the transition is the cubic in time matching position and velocity at departure and
landing, which for two lines is exactly the constant-acceleration parabola above.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import FloatArray, as_positive_scalar, as_scalar, as_times
from .paths import _GL_W, _GL_X, _LENGTH_EPS, Path, as_point
from .pose_trajectory import POSE_DOF, PoseSamples, PoseTrajectory

__all__ = ["OverflownPoses", "Transition", "overfly", "blend"]


@dataclass(frozen=True, slots=True, eq=False, repr=False)
class Transition:
    """A timed over-fly transition from ``depart_point`` to ``land_point`` (a
    :class:`~motionstack.cartesian.PoseTrajectory` of the tool point, without orientation).

    Attributes
    ----------
    depart_point, land_point : ndarray, shape (dim,)
        A′ and C′, m.
    duration : float
        ΔT, s.
    depart_distance, land_distance : float
        ``d1`` before and ``d2`` after the corner along the paths, m.
    coefficients : ndarray, shape (4, dim)
        ``p(t) = c0 + c1·t + c2·t² + c3·t³`` for ``t ∈ [0, ΔT]``.
    """

    depart_point: FloatArray
    land_point: FloatArray
    duration: float
    depart_distance: float
    land_distance: float
    coefficients: FloatArray

    #: A pose has 6 coordinates (3 of position, 3 of rotation): the `dof` of the trajectory protocol.
    dof = POSE_DOF

    @property
    def acceleration(self) -> FloatArray:
        """Acceleration at the departure, m/s² (constant for a line–line over-fly)."""
        return 2.0 * self.coefficients[2]

    def sample(self, t: ArrayLike) -> PoseSamples:
        """The transition at ``t`` (s from the departure; outside ``[0, duration]`` clamps).

        Position, velocity, acceleration and jerk of the cubic, each (N, dim); a transition
        carries no orientation, so the rotation is the identity and ω = α = 0; ``s`` is the
        arc length from the departure (24-point Gauss–Legendre quadrature of the speed).
        """
        times, _ = as_times("t", t)
        x = np.clip(times, 0.0, self.duration)[:, None]
        c0, c1, c2, c3 = self.coefficients
        p = c0 + x * (c1 + x * (c2 + x * c3))
        v = c1 + x * (2.0 * c2 + 3.0 * x * c3)
        a = 2.0 * c2 + 6.0 * x * c3
        j = np.broadcast_to(6.0 * c3, p.shape).copy()
        speed = np.linalg.norm(v, axis=1)
        nodes = 0.5 * x * (_GL_X[None, :] + 1.0)  # (N, 24) times in [0, x]
        vn = c1 + nodes[..., None] * (2.0 * c2 + 3.0 * nodes[..., None] * c3)
        s = 0.5 * x[:, 0] * (np.linalg.norm(vn, axis=2) @ _GL_W)
        n = times.shape[0]
        zeros = np.zeros((n, 3))
        return PoseSamples(times, p, np.broadcast_to(np.eye(3), (n, 3, 3)).copy(), v, a, j,
                           zeros, zeros.copy(), s, speed)

    def __repr__(self) -> str:
        return (f"Transition(duration={self.duration:.6g} s, depart {self.depart_distance:.6g} m before, "
                f"land {self.land_distance:.6g} m after the corner)")


def _hermite(p0: FloatArray, v0: FloatArray, p1: FloatArray, v1: FloatArray, big_t: float) -> FloatArray:
    """Cubic ``p(t)`` with ``p(0)=p0, ṗ(0)=v0, p(T)=p1, ṗ(T)=v1`` (ascending, shape (4, dim))."""
    d = p1 - p0
    c2 = (3.0 * d - (2.0 * v0 + v1) * big_t) / big_t**2
    c3 = (-2.0 * d + (v0 + v1) * big_t) / big_t**3
    return np.stack([p0, v0, c2, c3])


def _timing(v1: float, v2: float, duration: float | None, depart: float | None) -> tuple[float, float, float]:
    v1 = as_positive_scalar("v1", v1)
    v2 = as_positive_scalar("v2", v2)
    if (duration is None) == (depart is None):
        raise InvalidInput("give exactly one of `duration` (ΔT, s) or `depart` (d1, m)")
    if duration is not None:
        big_t = as_positive_scalar("duration", duration)
    else:
        big_t = 2.0 * as_positive_scalar("depart", depart) / v1
    return big_t, 0.5 * v1 * big_t, 0.5 * v2 * big_t


def overfly(
    A: ArrayLike,
    B: ArrayLike,
    C: ArrayLike,
    v1: float,
    v2: float,
    *,
    duration: float | None = None,
    depart: float | None = None,
) -> Transition:
    """Constant-acceleration over-fly of the corner B between lines AB and BC.

    Parameters
    ----------
    A, B, C : array_like, shape (2,) or (3,)
        Start, corner and end, m.
    v1, v2 : float
        Speeds on AB and BC, m/s, > 0.
    duration : float, optional
        Transition time ΔT, s.
    depart : float, optional
        Departure distance d1 before B, m (then ΔT = 2·d1/v1).

    Raises
    ------
    InvalidInput
        Coincident points, both or neither of ``duration``/``depart``, or a transition
        that would start before A or land after C.

    Examples
    --------
    The worked example of [Niku, §5.6]:

    >>> tr = overfly([3, 3], [1, 9], [8, 9], 1.0, 2.0, depart=3.0)
    >>> tr.duration, tr.land_distance, tr.depart_point.round(4).tolist(), tr.land_point.tolist()
    (6.0, 6.0, [1.9487, 6.154], [7.0, 9.0])
    """
    a = as_point("A", A, dim=None)
    b = as_point("B", B, dim=a.shape[0])
    c = as_point("C", C, dim=a.shape[0])
    big_t, d1, d2 = _timing(v1, v2, duration, depart)
    ab, bc = b - a, c - b
    lab, lbc = float(np.linalg.norm(ab)), float(np.linalg.norm(bc))
    if lab < _LENGTH_EPS or lbc < _LENGTH_EPS:
        raise InvalidInput("over-fly needs A ≠ B and B ≠ C (zero-length segment)")
    if d1 > lab * (1 + 1e-12) or d2 > lbc * (1 + 1e-12):
        raise InvalidInput(
            f"the transition (d1 = {d1:.6g} m before B, d2 = {d2:.6g} m after B) is longer than "
            f"the segments allow (|AB| = {lab:.6g} m, |BC| = {lbc:.6g} m) — shorten `duration`/`depart`"
        )
    k_ab, k_bc = ab / lab, bc / lbc
    p0 = b - d1 * k_ab
    p1 = b + d2 * k_bc
    coeffs = _hermite(p0, float(v1) * k_ab, p1, float(v2) * k_bc, big_t)
    return Transition(p0, p1, big_t, d1, d2, coeffs)


def blend(
    incoming: Path,
    outgoing: Path,
    v1: float,
    v2: float,
    *,
    duration: float | None = None,
    depart: float | None = None,
) -> Transition:
    """Over-fly the junction of two paths (line → arc, arc → line, arc → arc, line → line).

    Departs ``d1 = v1·ΔT/2`` (arc length) before the end of ``incoming`` and lands
    ``d2 = v2·ΔT/2`` after the start of ``outgoing``, with a cubic in time that matches
    position and velocity at both ends (for two lines: the constant-acceleration parabola).
    """
    big_t, d1, d2 = _timing(v1, v2, duration, depart)
    end_in = incoming.point(incoming.length)[0]
    start_out = outgoing.point(0.0)[0]
    if np.linalg.norm(end_in - start_out) > 1e-9:
        raise InvalidInput("`outgoing` must start where `incoming` ends to blend them")
    if d1 > incoming.length * (1 + 1e-12) or d2 > outgoing.length * (1 + 1e-12):
        raise InvalidInput(
            f"the blend (d1 = {d1:.6g} m, d2 = {d2:.6g} m) is longer than the paths allow "
            f"({incoming.length:.6g} m, {outgoing.length:.6g} m) — shorten `duration`/`depart`"
        )
    p0, t0, _ = (x[0] for x in incoming.derivatives(incoming.length - d1))
    p1, t1, _ = (x[0] for x in outgoing.derivatives(d2))
    coeffs = _hermite(p0, float(v1) * t0, p1, float(v2) * t1, big_t)
    return Transition(p0, p1, big_t, d1, d2, coeffs)


class OverflownPoses:
    """Two pose trajectories over-flown: the second starts ``overlap`` seconds before the
    first ends and their motions superpose (Cartesian over-fly, [Niku, §5.6]).

    Position ``p = p_A(t) + p_B(τ) − p_B(0)`` with ``τ = t − (T_A − overlap)`` (so velocity,
    acceleration and jerk add); rotation ``R = ΔR_B(τ)·R_A(t)`` with ``ΔR_B = R_B(τ)·R_B(0)ᵀ``;
    so ``ω = ω_B + ΔR_B·ω_A`` and ``α = α_B + ΔR_B·α_A + ω_B × (ΔR_B·ω_A)``. Where the two
    motions are straight lines at constant speed ramps this is the planar transition of the
    textbook; its acceleration is the sum of the two ramps' (``|a·(K_BC − K_AB)|`` at the corner).

    Parameters
    ----------
    first, second : PoseTrajectory
        The motions, the second starting where the first ends.
    overlap : float
        How long they run together, s, within both durations.

    Raises
    ------
    InvalidInput
        Not pose trajectories, or ``overlap`` outside ``[0, min(T_A, T_B)]``.

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.cartesian import ConstantOrientation, Line, plan_pose_trajectory
    >>> from motionstack.limits import CartesianLimits
    >>> lim = CartesianLimits(linear_velocity=0.1, linear_acceleration=1.0)
    >>> R = ConstantOrientation(np.eye(3))
    >>> a = plan_pose_trajectory(Line([0, 0, 0], [0.1, 0, 0]), R, lim)
    >>> b = plan_pose_trajectory(Line([0.1, 0, 0], [0.1, 0.1, 0]), R, lim)
    >>> both = OverflownPoses(a, b, 0.1)
    >>> round(both.duration, 6), both.sample(both.duration).position.round(9).tolist()
    (2.1, [[0.1, 0.1, 0.0]])
    """

    def __init__(self, first: PoseTrajectory, second: PoseTrajectory, overlap: float) -> None:
        for name, tr in (("first", first), ("second", second)):
            if not isinstance(tr, PoseTrajectory):
                raise InvalidInput(f"`{name}` must be a pose trajectory (duration, sample), got {type(tr).__name__}")
        overlap = as_scalar("overlap", overlap)
        if not 0.0 <= overlap <= min(first.duration, second.duration):
            raise InvalidInput(f"`overlap` = {overlap!r} s must lie within both motions' durations")
        self.first = first
        self.second = second
        self.overlap = overlap
        self.offset = float(first.duration - overlap)

    #: A pose has 6 coordinates (3 of position, 3 of rotation): the `dof` of the trajectory protocol.
    dof = POSE_DOF

    @property
    def duration(self) -> float:
        """Total time, s."""
        return self.offset + self.second.duration

    def sample(self, t: ArrayLike) -> PoseSamples:
        """The superposed motion at ``t`` (s)."""
        times, _ = as_times("t", t)
        a = self.first.sample(np.clip(times, 0.0, self.first.duration))
        b = self.second.sample(np.clip(times - self.offset, 0.0, self.second.duration))
        b0 = self.second.sample(0.0)
        # outside its own window a motion stands still: no derivative of it contributes
        in_a = (times <= self.first.duration)[:, None]
        in_b = (times >= self.offset)[:, None]
        dR = b.rotation @ np.swapaxes(b0.rotation, 1, 2)
        w_b, al_b = b.angular_velocity * in_b, b.angular_acceleration * in_b
        w_a = np.einsum("nij,nj->ni", dR, a.angular_velocity * in_a)
        alpha = al_b + np.einsum("nij,nj->ni", dR, a.angular_acceleration * in_a) + np.cross(w_b, w_a)
        return PoseSamples(times, a.position + b.position - b0.position, dR @ a.rotation,
                           a.velocity * in_a + b.velocity * in_b, a.acceleration * in_a + b.acceleration * in_b,
                           a.jerk * in_a + b.jerk * in_b, w_b + w_a, alpha,
                           a.s + b.s, a.s_dot * in_a[:, 0] + b.s_dot * in_b[:, 0])

    def __repr__(self) -> str:
        return f"OverflownPoses(overlap={self.overlap:.6g} s, duration={self.duration:.6g} s)"
