"""Documented defaults for joint limits a model does not give (URDF files carry no acceleration).

Rules, in order (each assumed field is named in a :class:`~motionstack.LimitWarning` and
recorded in :attr:`Robot.assumed_limits <motionstack.robot.Robot.assumed_limits>`):

* **acceleration**, when effort (torque) limits and dynamics exist:
  ``a_i = τ_i / max_q M_ii(q)`` — the acceleration the joint's full effort gives it
  alone, from rest, at its worst-case inertia (the mass-matrix diagonal, armature
  included), maximised over :data:`INERTIA_SAMPLES` configurations drawn uniformly in the
  joint ranges (seeded) plus the home pose. Gravity and coupling are not subtracted, so a
  torque check (dynamic scaling) is still what proves a motion feasible. Where velocity
  limits exist the result is capped at ``ACCELERATION_CAP_PER_VELOCITY · v_i`` (full speed
  in no less than 0.05 s): a light wrist with no armature in its model would otherwise get
  10⁴ rad/s², far beyond any gearbox (industrial arms and the Panda quote 5–10/s × v).
* **acceleration**, otherwise (no effort limits or no inertias), when velocity limits
  exist: ``a_i = ACCELERATION_PER_VELOCITY · v_i`` — full speed in 0.2 s.
* **jerk**, when acceleration is known or assumed: ``j_i = JERK_PER_ACCELERATION · a_i``
  — full acceleration in 0.1 s, the executor's default ``jerk_factor``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import replace

import numpy as np

from ..limits import JointLimits
from ..validation import FloatArray

__all__ = [
    "ACCELERATION_CAP_PER_VELOCITY",
    "ACCELERATION_PER_VELOCITY",
    "INERTIA_SAMPLES",
    "JERK_PER_ACCELERATION",
    "assume_missing_limits",
    "assumed_limits_summary",
    "worst_case_inertia",
]

#: Configurations sampled for the worst-case joint inertia.
INERTIA_SAMPLES = 512
#: Fallback acceleration per unit velocity limit, 1/s (full speed in 0.2 s).
ACCELERATION_PER_VELOCITY = 5.0
#: Cap on the effort-based acceleration per unit velocity limit, 1/s (full speed in 0.05 s).
ACCELERATION_CAP_PER_VELOCITY = 20.0
#: Jerk per unit acceleration limit, 1/s (full acceleration in 0.1 s).
JERK_PER_ACCELERATION = 10.0


def worst_case_inertia(mass_matrix: Callable[[FloatArray], FloatArray], box: FloatArray, home: FloatArray,
                       *, samples: int = INERTIA_SAMPLES, seed: int = 0) -> FloatArray:
    """``max_q M_ii(q)`` per joint over ``samples`` uniform configurations in ``box`` and ``home``.

    Parameters
    ----------
    mass_matrix : callable
        (N, dof) configurations → (N, dof, dof) mass matrices, kg·m² (kg for prismatic).
    box : ndarray, shape (2, dof)
        Sampling bounds, rad or m.
    home : ndarray, shape (dof,)
        Always included.
    samples, seed : int
        Number of random configurations and the generator seed.

    Returns
    -------
    ndarray, shape (dof,)
    """
    Q = np.random.default_rng(seed).uniform(box[0], box[1], (samples, box.shape[1]))
    M = mass_matrix(np.vstack([home, Q]))
    return np.max(np.diagonal(M, axis1=1, axis2=2), axis=0)


def assume_missing_limits(
    limits: JointLimits,
    inertia: Callable[[], FloatArray] | None,
) -> tuple[JointLimits, tuple[str, ...], list[str]]:
    """Fill in missing acceleration and jerk limits by the rules of the module docstring.

    Parameters
    ----------
    limits : JointLimits
        The model's limits.
    inertia : callable, optional
        Returns the worst-case joint inertia (dof,) (see :func:`worst_case_inertia`);
        None when the model has no dynamics.

    Returns
    -------
    limits : JointLimits
        With the assumed fields filled in.
    assumed : tuple of str
        Names of the fields that were filled in (``'acceleration'``, ``'jerk'``).
    notes : list of str
        One sentence per assumed field: the rule and the values (SI).
    """
    assumed: list[str] = []
    notes: list[str] = []
    acc = limits.acceleration
    if acc is None:
        if limits.torque is not None and inertia is not None:
            acc = limits.torque / inertia()
            rule = "effort / worst-case joint inertia max_q M_ii(q)"
            if limits.velocity is not None:
                acc = np.minimum(acc, ACCELERATION_CAP_PER_VELOCITY * limits.velocity)
                rule += f", at most {ACCELERATION_CAP_PER_VELOCITY:g}/s × velocity limit"
        elif limits.velocity is not None:
            acc = ACCELERATION_PER_VELOCITY * limits.velocity
            rule = f"{ACCELERATION_PER_VELOCITY:g}/s × velocity limit (no effort limits or dynamics)"
        if acc is not None:
            assumed.append("acceleration")
            notes.append(f"acceleration = {rule} = {_values(acc)} rad/s² (m/s²)")
    jerk = limits.jerk
    if jerk is None and acc is not None:
        jerk = JERK_PER_ACCELERATION * acc
        assumed.append("jerk")
        notes.append(f"jerk = {JERK_PER_ACCELERATION:g}/s × acceleration = {_values(jerk)} rad/s³ (m/s³)")
    if not assumed:
        return limits, (), []
    return replace(limits, acceleration=acc, jerk=jerk), tuple(assumed), notes


def assumed_limits_summary(name: str, fields: Sequence[str]) -> str:
    """One short line saying which limits of robot ``name`` are assumed (the warning has the values).

    Examples
    --------
    >>> assumed_limits_summary("arm7", ("acceleration", "jerk"))
    'arm7: assumed joint limits for acceleration and jerk (the model gives none)'
    """
    names = list(dict.fromkeys(fields))
    listed = ", ".join(names[:-1]) + " and " + names[-1] if len(names) > 1 else "".join(names)
    return f"{name}: assumed joint limits for {listed} (the model gives none)"


def _values(v: FloatArray) -> str:
    return "[" + ", ".join(f"{x:.4g}" for x in v) + "]"
