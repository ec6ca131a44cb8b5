"""PiecewisePolynomial: derivative, exact extrema, conversion to and from scipy PPoly."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import CubicSpline, PPoly

from motionstack import JointLimits
from motionstack.errors import InvalidInput
from motionstack.joint import point_to_point
from motionstack.timing import PiecewisePolynomial


def per_joint_breaks() -> PiecewisePolynomial:
    """Two joints with different breakpoints (time-synchronised double-S profiles)."""
    lim = JointLimits(velocity=[2.0, 1.0], acceleration=[5.0, 3.0], jerk=[50.0, 20.0])
    return point_to_point([0.0, 0.0], [1.0, -2.0], limits=lim, v0=[0.5, 0.3]).trajectory


def test_to_ppoly_matches_every_derivative():
    pp = per_joint_breaks()
    assert not np.allclose(pp.breaks[0], pp.breaks[1])  # the re-expansion is exercised
    ref = pp.to_ppoly()
    assert isinstance(ref, PPoly)
    t = np.linspace(0.0, pp.duration, 2001)
    s = pp.sample(t)
    for k, arr in enumerate((s.q, s.qd, s.qdd, s.qddd)):
        np.testing.assert_allclose(ref(t, k), arr, atol=1e-12 * max(1.0, float(np.max(np.abs(arr)))))
    assert np.all(np.isnan(ref([pp.duration + 1.0])))  # no extrapolation


def test_from_ppoly_of_scipy_spline():
    x = np.array([1.0, 2.0, 4.0, 4.5])
    y = np.array([[0.0, 1.0], [1.0, 0.0], [0.0, 2.0], [0.5, 0.5]])
    cs = CubicSpline(x, y, bc_type="clamped")
    pp = PiecewisePolynomial.from_ppoly(cs)
    assert pp.dof == 2 and pp.duration == pytest.approx(3.5)
    t = np.linspace(0.0, 3.5, 777)
    s = pp.sample(t)
    for k, arr in enumerate((s.q, s.qd, s.qdd, s.qddd)):
        np.testing.assert_allclose(arr, cs(t + 1.0, k), atol=1e-12)
    back = pp.to_ppoly()
    np.testing.assert_allclose(back.c, cs.c, atol=1e-12)
    np.testing.assert_allclose(back.x, cs.x - 1.0)


def test_from_ppoly_one_joint_and_bad_input():
    pp = PiecewisePolynomial.from_ppoly(PPoly(np.array([[1.0, 2.0], [0.0, 1.0]]), np.array([0.0, 1.0, 3.0])))
    assert pp.dof == 1
    assert pp.sample(2.0).q[0, 0] == pytest.approx(1.0 + 2.0 * 1.0)
    with pytest.raises(InvalidInput, match="PPoly"):
        PiecewisePolynomial.from_ppoly(np.zeros(3))
    with pytest.raises(InvalidInput, match="increasing"):
        PiecewisePolynomial.from_ppoly(PPoly(np.array([[1.0]]), np.array([1.0, 0.0])))


def test_derivative_and_extrema_agree_with_scipy():
    pp = per_joint_breaks()
    ref = pp.to_ppoly()
    d = pp.derivative(order=2)
    t = np.linspace(0.0, pp.duration, 3001)
    np.testing.assert_allclose(d.sample(t).q, ref(t, 2), atol=1e-12)
    np.testing.assert_allclose(pp.derivative(order=0).sample(t).q, pp.sample(t).q)
    for order in range(3):
        e = pp.extrema(order)
        # scipy: extrema of a piecewise polynomial among its break values and derivative roots
        deriv = ref.derivative(order) if order else ref
        cand = [np.concatenate([ref.x, deriv.derivative().roots(extrapolate=False)[j]]) if order < 3 else ref.x
                for j in range(pp.dof)]
        for j in range(pp.dof):
            vals = deriv(np.clip(cand[j], 0, pp.duration))[:, j]
            assert e.low[j] == pytest.approx(np.nanmin(vals), abs=1e-10)
            assert e.high[j] == pytest.approx(np.nanmax(vals), abs=1e-10)
    assert pp.peak["velocity"] == pytest.approx(np.maximum(-pp.extrema(1).low, pp.extrema(1).high))
    with pytest.raises(InvalidInput, match="order"):
        pp.derivative(order=-1)
    with pytest.raises(InvalidInput, match="order"):
        pp.extrema(1.5)
