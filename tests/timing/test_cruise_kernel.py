"""The compiled cruise profile equals its numpy reference (fixed_duration_profile)."""

from __future__ import annotations

import numpy as np
import pytest

from motionstack.timing.fixed_duration_profile import cruise_profile, cruise_profile_reference

SEGMENT_ATOL = 1e-12  # s: the same steps in the same order, compiled


def _problems(n: int, seed: int):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        v_max, a_max, j = rng.uniform(0.5, 3.0), rng.uniform(1.0, 10.0), rng.uniform(10.0, 100.0)
        v0 = rng.uniform(-0.9, 0.9) * v_max
        a0 = rng.uniform(-0.9, 0.9) * min(a_max, np.sqrt(max(2 * j * (v_max - abs(v0)), 0.0)))
        vf = rng.choice([0.0, rng.uniform(-0.8, 0.8) * v_max])
        af = rng.choice([0.0, rng.uniform(-0.5, 0.5) * min(a_max, np.sqrt(2 * j * (v_max - abs(vf))))])
        pd = rng.uniform(-2.0, 2.0)
        duration = rng.uniform(0.2, 4.0)
        yield pd, v0, a0, vf, af, duration, v_max, -v_max, a_max, -a_max, j


@pytest.mark.parametrize("seed", [0, 1])
def test_kernel_matches_numpy_reference(seed):
    found = 0
    for args in _problems(60, seed):
        ours, ref = cruise_profile(*args), cruise_profile_reference(*args)
        assert (ours is None) == (ref is None), args
        if ref is not None:
            found += 1
            np.testing.assert_allclose(ours[0], ref[0], rtol=0, atol=SEGMENT_ATOL)
            np.testing.assert_array_equal(ours[1], ref[1])
            assert ours[0].sum() == pytest.approx(args[5], abs=1e-9)
    assert found >= 10  # the set holds solvable problems, not only refusals
