"""The compiled reduced-limit profile equals its reference (fixed_duration_profile)."""

from __future__ import annotations

import numpy as np
import pytest

from motionstack.timing.fixed_duration_profile import (
    cruise_profile,
    scaled_limit_profile,
    scaled_limit_profile_reference,
)
from motionstack.timing.state_motion import plan_state_to_state

SEGMENT_ATOL = 1e-12  # s: the same steps in the same order, compiled


def _problems(n: int, seed: int):
    """Start states to target states, asked to last a little longer than their own minimum
    (where the cruise family often has no member and the reduced limits are tried)."""
    rng = np.random.default_rng(seed)
    v_max, a_max, j = 2.0, 5.0, 50.0
    for _ in range(n):
        v0, vf = rng.uniform(-0.9, 0.9) * v_max, rng.uniform(-0.5, 0.5) * v_max
        a0, af = rng.uniform(-0.8, 0.8) * a_max, rng.uniform(-0.3, 0.3) * a_max
        pd = rng.uniform(-1.0, 1.0)
        one = [np.array([x]) for x in (pd, v0, a0, vf, af, v_max, -v_max, a_max, -a_max, j)]
        try:
            t_min = plan_state_to_state(*one).duration
        except Exception:  # noqa: BLE001 — a target no profile reaches: not a problem for this test
            continue
        duration = t_min * rng.uniform(1.001, 1.5)
        yield pd, v0, a0, vf, af, duration, v_max, -v_max, a_max, -a_max, j


# Axes of bench/online.py's moving-target run (a joint not setting the duration) that the
# cruise family cannot time: (pd, v0, a0, vf, af, duration, v_max, v_min, a_max, a_min, j).
BEYOND_CRUISE = [
    (0.1990163630149155, 1.2191365619450594, -0.3118725657696265, 0.4127601957199566, -1.309587896591222,
     0.23590800225110525, 2.0, -2.0, 5.0, -5.0, 50.0),
    (0.17945720860039638, 1.2011699334231827, -1.1754937255095732, 0.38094073925620986, -1.3416056666688487,
     0.22553121859281078, 2.0, -2.0, 5.0, -5.0, 50.0),
    (0.21647251574996262, 1.2227574659094849, -0.5050241662592998, 0.44122762953687833, -1.2780097879442311,
     0.24534343541670844, 2.0, -2.0, 5.0, -5.0, 50.0),
]


@pytest.mark.parametrize("args", BEYOND_CRUISE)
def test_kernel_times_what_the_cruise_family_cannot_like_the_reference(args):
    assert cruise_profile(*args) is None
    ours, ref = scaled_limit_profile(*args), scaled_limit_profile_reference(*args)
    assert ref is not None and ours is not None
    np.testing.assert_allclose(ours[0], ref[0], rtol=0, atol=SEGMENT_ATOL)
    np.testing.assert_array_equal(ours[1], ref[1])
    assert ours[0].sum() == pytest.approx(args[5], abs=1e-9)


@pytest.mark.parametrize("seed", [0, 1])
def test_kernel_matches_the_reference(seed):
    found = 0
    for args in _problems(40, seed):
        ours, ref = scaled_limit_profile(*args), scaled_limit_profile_reference(*args)
        assert (ours is None) == (ref is None), args
        if ref is not None:
            found += 1
            np.testing.assert_allclose(ours[0], ref[0], rtol=0, atol=SEGMENT_ATOL)
            np.testing.assert_array_equal(ours[1], ref[1])
            assert ours[0].sum() == pytest.approx(args[5], abs=1e-9)
    assert found >= 10  # the set holds solvable problems, not only refusals
