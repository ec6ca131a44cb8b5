"""A lower bound on the duration of any motion through waypoints within the limits.

Used to say how close :func:`~motionstack.joint.through_waypoints` is to the optimum
(``bench/waypoints.py``, tests). Every joint passes waypoint ``i`` at the common time
``s_i``, so the total time is the sum of the segment times ``s_{i+1} − s_i``, and each
segment lasts at least as long as its slowest joint needs. A joint's need in a segment
of displacement ``D`` (rad) is bounded below by how far it can get with ``|q̇| ≤ v_max``
and ``|q̈| ≤ a_max`` (jerk relaxed):

* ``R(D) = D / v_max`` — free states at both ends;
* ``A(D)`` — the joint is at rest (q̇ = 0) at one end: ``|q̇(τ)| ≤ min(v_max, a_max·τ)``
  from that instant, so ``A = sqrt(2D/a_max)`` up to ``D = v_max²/(2 a_max)``, then
  ``D/v_max + v_max/(2 a_max)``;
* ``B(D)`` — at rest at both ends: ``2·sqrt(D/a_max)`` up to ``v_max²/a_max``, then
  ``D/v_max + v_max/a_max``.

Where a joint *reverses* at waypoint ``i`` (its displacements before and after have
opposite signs), its position has an extremum beyond ``x_i`` between the neighbouring
pass times ``s_{i−1}`` and ``s_{i+1}``, where ``q̇ = 0``: in segment ``i − 1`` (the joint
then needs ``A`` to get there: the segment covers ``≥ D`` and ends at rest) or in
segment ``i`` (it needs ``A`` from there on). A start or end at rest counts the same way.
Which side is unknown, so the bound is the minimum over every choice, per reversing
joint and waypoint, of the sum over segments of the slowest joint's need — an exact
dynamic programme over the choices (2^r states per waypoint for r reversing joints).
Valid for every jerk-limited motion within the velocity and acceleration limits (and so
for every ``through_waypoints`` result); it ignores jerk, so it is not tight.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..limits import JointLimits
from ..validation import FloatArray, as_float_array, as_vector

__all__ = ["waypoint_lower_bound"]

_MAX_REVERSING = 10  # joints reversing at one waypoint: 2^10 choices (beyond, ignore the surplus: still valid)


def waypoint_lower_bound(q0: ArrayLike, waypoints: ArrayLike, q1: ArrayLike, *, limits: JointLimits,
                         v0: ArrayLike | None = None, a0: ArrayLike | None = None,
                         v1: ArrayLike | None = None, a1: ArrayLike | None = None) -> float:
    """A lower bound (s) on the duration of every motion through ``waypoints`` within ``limits``.

    Parameters
    ----------
    q0, q1 : array_like, shape (dof,)
        Start and goal, rad.
    waypoints : array_like, shape (W, dof)
        Intermediate waypoints, rad.
    limits : JointLimits
        Velocity and acceleration limits (jerk is relaxed).
    v0, a0, v1, a1 : array_like, shape (dof,), optional
        Start and target state (default rest), rad/s and rad/s²; a joint at rest at an end
        with ``|a| ≤ a_max`` strengthens the bound.

    Returns
    -------
    float
        The bound, s (see the module notes for its derivation).

    Raises
    ------
    InvalidInput
        Bad shapes, NaN/inf, or limits without velocity and acceleration.

    Examples
    --------
    >>> from motionstack import JointLimits
    >>> lim = JointLimits(velocity=[1.0], acceleration=[1.0])
    >>> waypoint_lower_bound([0.0], [[2.0]], [0.0], limits=lim)  # out and back: A(2) + B(2) = 2.5 + 3
    5.5
    """
    if not isinstance(limits, JointLimits):
        raise InvalidInput(f"`limits` must be a JointLimits, got {type(limits).__name__}")
    q0 = as_vector("q0", q0)
    dof = q0.shape[0]
    q1 = as_vector("q1", q1, size=dof)
    wp = as_float_array("waypoints", waypoints)
    if wp.size == 0:
        wp = wp.reshape(0, dof)
    if wp.ndim != 2 or wp.shape[1] != dof:
        raise InvalidInput(f"wrong argument size: `waypoints` expected shape (W, {dof}), got {wp.shape}")
    limits = limits.broadcast(dof)
    limits.require("velocity", "acceleration")
    v, a = limits.velocity, limits.acceleration
    zero = np.zeros(dof)
    sv0, sa0, sv1, sa1 = (zero if x is None else as_vector(n, x, size=dof)
                          for n, x in (("v0", v0), ("a0", a0), ("v1", v1), ("a1", a1)))
    d = np.abs(np.diff(np.concatenate([q0[None], wp, q1[None]]), axis=0))  # (S, dof)
    sign = np.sign(np.diff(np.concatenate([q0[None], wp, q1[None]]), axis=0))
    need = _needs(d, v, a)  # (S, dof, 2, 2): [start at rest?, end at rest?]
    inside = (np.abs(sv0) <= v) & (np.abs(sa0) <= a)
    need[0] = np.where(inside[:, None, None], need[0], 0.0)  # a brake-first start may exceed v_max
    rest0 = (sv0 == 0.0) & (np.abs(sa0) <= a)
    rest1 = (sv1 == 0.0) & (np.abs(sa1) <= a)
    s = d.shape[0]
    # reversing joints per interior waypoint i = 1..W (between segments i−1 and i)
    turns = [np.flatnonzero(sign[i - 1] * sign[i] < 0.0)[:_MAX_REVERSING] for i in range(1, s)]
    value = np.zeros(1)  # best sum so far per choice mask at the current waypoint (start: one state)
    prev_turn = np.zeros(0, dtype=np.intp)
    for i in range(s):  # a loop over segments (W + 1)
        nxt = turns[i] if i < s - 1 else np.zeros(0, dtype=np.intp)
        left = _flags(prev_turn, dof, after=True)  # (2^r_i, dof): stop at the segment's start
        right = _flags(nxt, dof, after=False)  # (2^r_{i+1}, dof): stop at its end
        if i == 0:
            left = left | rest0
        if i == s - 1:
            right = right | rest1
        cost = need[i][np.arange(dof), left[:, None, :].astype(int), right[None, :, :].astype(int)].max(axis=-1)
        value = np.min(value[:, None] + cost, axis=0)
        prev_turn = nxt
    return float(value.min())


def _needs(d: FloatArray, v: FloatArray, a: FloatArray) -> FloatArray:
    """Per segment and joint: the lower bounds R, A, B as a table [start rest][end rest]."""
    r = d / v
    one = np.where(d <= v * v / (2.0 * a), np.sqrt(2.0 * d / a), d / v + v / (2.0 * a))
    two = np.where(d <= v * v / a, 2.0 * np.sqrt(d / a), d / v + v / a)
    out = np.empty(d.shape + (2, 2))
    out[..., 0, 0], out[..., 1, 0], out[..., 0, 1], out[..., 1, 1] = r, one, one, two
    return out


def _flags(turning: np.ndarray, dof: int, *, after: bool) -> np.ndarray:
    """(2^r, dof) booleans: for each choice mask, which joints stop on this side of the segment.

    Bit ``b`` of a mask set = reversing joint ``turning[b]`` stops *after* its waypoint
    (in the next segment). ``after=True`` marks the segment following the waypoint.
    """
    r = turning.shape[0]
    masks = np.arange(2 ** r)
    bits = ((masks[:, None] >> np.arange(r)) & 1).astype(bool)  # (2^r, r)
    out = np.zeros((2 ** r, dof), dtype=bool)
    out[:, turning] = bits if after else ~bits
    return out
