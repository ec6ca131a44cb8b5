"""A jerk-limited profile of one axis lasting exactly a given duration (state to state).

When the axes of a motion are synchronised, every axis but the slowest must last longer
than its own minimum. An axis asked to last ``T`` (not a blocked duration) gets a
*cruise* profile: the fastest velocity change from its start state to a cruise velocity
``vc`` at zero acceleration, a cruise at ``vc``, and the fastest change from ``vc`` to its
target state. Its duration is continuous in ``vc``; we bracket ``T`` on a grid of ``vc``
over the velocity range and bisect, taking the solution with the largest ``|vc|`` (the
least cruise). Where the cruise family cannot last ``T`` exactly, a second family takes
the extremal profiles under *reduced* jerk (then acceleration) limits, on every branch of
extremal durations (:mod:`.scaled_limit_kernel`): they sweep the durations the cruise
family misses. Otherwise ``None`` (the caller raises).

Both run compiled (:mod:`.cruise_kernel`, :mod:`.scaled_limit_kernel`; each kernel's
``.py_func`` is its readable form), since an online generator re-plans every control
cycle.
"""

from __future__ import annotations

import numpy as np

from ..validation import FloatArray
from .cruise_kernel import cruise_profile_kernel
from .scaled_limit_kernel import scaled_limit_kernel
from .state_profiles import MAX_PROFILES, WORK_SIZE

__all__ = ["cruise_profile", "scaled_limit_profile"]


def cruise_profile(pd: float, v0: float, a0: float, vf: float, af: float, duration: float, v_max: float,
                   v_min: float, a_max: float, a_min: float, j: float) -> tuple[FloatArray, FloatArray] | None:
    """Seven segments (durations, jerks; shape (7,) each) lasting exactly ``duration``, or None.

    The start state must be inside the limits (after any brake) and the target reachable.
    Compiled (:func:`~.cruise_kernel.cruise_profile_kernel`).
    """
    t, jk = np.empty(7), np.empty(7)
    if not cruise_profile_kernel(float(pd), float(v0), float(a0), float(vf), float(af), float(duration),
                                 float(v_max), float(v_min), float(a_max), float(a_min), float(j), t, jk):
        return None
    return t, jk


def scaled_limit_profile(pd: float, v0: float, a0: float, vf: float, af: float, duration: float, v_max: float,
                         v_min: float, a_max: float, a_min: float, j: float) -> tuple[FloatArray, FloatArray] | None:
    """Nine segments (brake + profile; durations, jerks) lasting exactly ``duration``, or None.

    An extremal profile under reduced jerk (then acceleration) limits, on any branch of
    extremal durations (:func:`~.scaled_limit_kernel.scaled_limit_kernel`, compiled).
    """
    seg_t, seg_j = np.empty(9), np.empty(9)
    if not scaled_limit_kernel(float(pd), float(v0), float(a0), float(vf), float(af), float(duration),
                               float(v_max), float(v_min), float(a_max), float(a_min), float(j), seg_t, seg_j,
                               np.empty(3), np.empty((MAX_PROFILES, 7)), np.empty((MAX_PROFILES, 7)),
                               np.empty(MAX_PROFILES), np.empty(5), np.empty(WORK_SIZE)):
        return None
    return seg_t, seg_j
