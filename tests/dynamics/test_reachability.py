"""The compiled reachability kernels against their numpy references and a closed-form case."""

import numpy as np
import pytest
from scipy.interpolate import CubicSpline

from motionstack import JointLimits
from motionstack.dynamics import time_optimal
from motionstack.dynamics.reachability import (
    controllable_sets,
    controllable_sets_reference,
    forward_pass,
    forward_pass_reference,
)


def _random_stage_rows(seed, N=60, R=8):
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(N, R))
    A[:, 0] = 0.0                         # a pure-x row (a velocity-like bound)
    B = np.abs(rng.normal(size=(N, R)))
    H = rng.uniform(1.0, 3.0, (N, R))
    L = -rng.uniform(1.0, 3.0, (N, R))
    L[:, 0] = -np.inf
    return A, B, L, H, np.full(N, 1.0 / N)


def test_kernels_match_numpy_reference():
    for seed in range(6):
        A, B, L, H, d = _random_stage_rows(seed)
        lo, hi, failed, _ = controllable_sets(A, B, L, H, d, 0.0, 0.0)
        lo_r, hi_r, failed_r = controllable_sets_reference(A, B, L, H, d, 0.0, 0.0)
        assert failed == failed_r
        if failed < 0:
            np.testing.assert_allclose(lo, lo_r, rtol=1e-12, atol=1e-14)
            np.testing.assert_allclose(hi, hi_r, rtol=1e-12, atol=1e-14)
            x, u, _ = forward_pass(A, B, L, H, d, lo, hi, 0.0)
            x_r, u_r = forward_pass_reference(A, B, L, H, d, lo, hi, 0.0)
            np.testing.assert_allclose(x, x_r, rtol=1e-10, atol=1e-13)
            np.testing.assert_allclose(u, u_r, rtol=1e-10, atol=1e-12)
            # every stage row holds at the solution
            val = A * u[:, None] + B * x[:-1, None]
            assert np.all(val <= H + 1e-9) and np.all(val >= L - 1e-9)


def test_straight_line_is_the_trapezoid():
    """q(s) = D·s with |q̇| ≤ v, |q̈| ≤ a: the bang-coast-bang time D/v + v/a."""
    D, v, a = 2.0, 1.0, 4.0
    path = CubicSpline([0.0, 1.0], [[0.0], [D]], bc_type=((1, [D]), (1, [D])))
    res = time_optimal(path, JointLimits(velocity=[v], acceleration=[a]), grid=1000)
    exact = D / v + v / a
    assert exact <= res.duration <= exact * (1 + 2e-3)
    # accelerate, coast, brake: the acceleration binds on the first and last v²/(2a)/D = 1/16 of s
    assert [sp.binding.label for sp in res.binding_spans] == ["joint 1 acceleration", "joint 1 velocity",
                                                               "joint 1 acceleration"]
    assert res.binding_spans[0].s1 == pytest.approx(v * v / (2 * a) / D, abs=2e-3)
    assert res.binding_spans[2].s0 == pytest.approx(1 - v * v / (2 * a) / D, abs=2e-3)
    # the grid solution is conservative and converges
    coarse = time_optimal(path, JointLimits(velocity=[v], acceleration=[a]), grid=100).duration
    assert coarse >= res.duration >= exact


def test_ppoly_kernel_matches_numpy_reference():
    from motionstack.dynamics.path import (
        _derivative_coefficients,
        piecewise_derivatives,
        piecewise_derivatives_reference,
    )
    rng = np.random.default_rng(3)
    cs = CubicSpline(np.sort(rng.uniform(0, 2, 7)), rng.normal(size=(7, 3)))
    co = _derivative_coefficients(cs.c, 3)
    x = rng.uniform(cs.x[0] - 0.1, cs.x[-1] + 0.1, 500)
    fast, ref = piecewise_derivatives(co, cs.x, x), piecewise_derivatives_reference(co, cs.x, x)
    inside = (x >= cs.x[0]) & (x <= cs.x[-1])
    for nu, (a, b) in enumerate(zip(fast, ref, strict=True)):
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(a[inside], cs(x[inside], nu), rtol=1e-10, atol=1e-10)
