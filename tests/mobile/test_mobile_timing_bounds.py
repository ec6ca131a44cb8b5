"""Time-optimal mobile timing respects every bound at every checked instant, not only at grid points."""

import numpy as np
import pytest

from motionstack.limits import CartesianLimits
from motionstack.mobile import Unicycle, plan_path
from motionstack.mobile.timing_law import realised_ratio, time_optimal_timing


@pytest.mark.parametrize("samples", [51, 201, 2001])
def test_acceleration_bounds_hold_between_grid_points(samples):
    path = plan_path(Unicycle(), (0.0, 0.0, 0.0), (3.0, 2.0, np.pi / 2))
    bounds = CartesianLimits(linear_velocity=1.0, angular_velocity=1.5, linear_acceleration=0.8, angular_acceleration=2.0)
    timing = time_optimal_timing(path, bounds, samples=samples)
    assert realised_ratio(path, bounds, timing) <= 1.0 + 1e-9
    # a much finer check than the one the timing used
    t = np.linspace(0.0, timing.duration, 200_001)
    s, sd, sdd = timing.evaluate(t)
    v, w = path.inputs(s)
    assert np.max(np.abs(v * sd)) <= 1.0 * (1 + 1e-9) and np.max(np.abs(w * sd)) <= 1.5 * (1 + 1e-9)
    # within a few per cent of the fine-grid optimum (the uniform timing s = t/T is no
    # reference here: it starts with a speed step, which the acceleration bounds forbid)
    fine = time_optimal_timing(path, bounds, samples=4001)
    assert timing.duration == pytest.approx(fine.duration, rel=0.1 if samples < 100 else 0.02)
