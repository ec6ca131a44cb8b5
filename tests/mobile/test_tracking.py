"""Tracking by input–output linearisation: errors decay at the designed rate, stay bounded when perturbed."""

import numpy as np
import pytest

from motionstack import InvalidInput, Unreachable
from motionstack.limits import CartesianLimits
from motionstack.mobile import (
    CarLike,
    DifferentialDrive,
    IOLinearization,
    Perturbation,
    PurePursuit,
    Unicycle,
    plan_trajectory,
    references,
    track,
    track_two_level,
)

REFS = {"line": references.line(), "ellipse": references.ellipse(), "circle": references.circle(),
        "sinusoid": references.sinusoid()}
MODELS = {"unicycle": Unicycle(), "car": CarLike(wheelbase=0.5), "car-fd": CarLike(wheelbase=0.5, drive="front")}
GAINS = (1.5, 2.5)


@pytest.mark.parametrize("ref", REFS)
@pytest.mark.parametrize("model", MODELS)
def test_error_decays_at_the_designed_rate(model, ref):
    """ė = −K e: each error component is e₀·exp(−kᵢ t) (REFERENCE §9, 001 question 5.5)."""
    res = track(MODELS[model], REFS[ref], controller=IOLinearization(offset=0.3, gains=GAINS), duration=6.0,
                perturbation=Perturbation(offset=0.4, seed=3), method="rk4")
    e0 = res.error[0]
    for i in range(2):
        np.testing.assert_allclose(res.error[:, i], e0[i] * np.exp(-GAINS[i] * res.t), atol=1e-9)
    assert res.final_error < 2e-4 * res.max_error


@pytest.mark.parametrize("model", ["unicycle", "car"])
def test_rk4_kernel_matches_solve_ivp(model):
    pert = Perturbation(offset=0.3, noise=0.05, slip=0.05, seed=7)
    kw = {"duration": 3.0, "perturbation": pert}
    ctrl = IOLinearization(offset=0.2, gains=(2.0, 2.0))
    a = track(MODELS[model], REFS["ellipse"], controller=ctrl, method="rk4", **kw)
    b = track(MODELS[model], REFS["ellipse"], controller=ctrl, method="solve_ivp", **kw)
    np.testing.assert_allclose(a.state, b.state, atol=1e-7)
    np.testing.assert_allclose(a.inputs, b.inputs, atol=1e-6)


def test_uncompiled_kernel_is_the_same_code():
    from motionstack.mobile.fast_loop import rk4_loop

    ref = REFS["circle"]
    h = 1e-3
    th = np.linspace(0, 0.2, 401)
    zd, zdd, _ = ref.evaluate(th)
    args = (1, np.array([0.5, 0.2, 2.0, 2.0]), np.array([0.1, -0.2, 1.5, 0.1]), zd, zdd, np.zeros((401, 2)),
            1.0, 1.0, h, 1.3)
    qa, ua, sa, _ = rk4_loop(*args)
    qb, ub, sb, _ = rk4_loop.py_func(*args)
    assert sa == sb == 0
    np.testing.assert_allclose(qa, qb, atol=1e-13)


@pytest.mark.parametrize("ref", REFS)
def test_errors_stay_bounded_under_perturbations(ref):
    """Initial offset + input noise + 5 % slip: the error settles into a band set by the slip and noise."""
    res = track(MODELS["car"], REFS[ref], controller=IOLinearization(offset=0.3, gains=(3.0, 3.0)), duration=10.0,
                perturbation=Perturbation(offset=0.5, noise=0.02, slip=0.05, seed=1), method="rk4")
    late = res.error_norm[res.t > 3.0]
    speed = np.max(np.hypot(*REFS[ref].evaluate(res.t)[1].T))
    # slip leaves ≈ slip·|żd|/k; noise adds ≈ σ/k
    assert np.max(late) < 2.0 * (0.05 * speed + 0.02 * 2) / 3.0 + 0.01
    assert np.all(np.isfinite(res.state))


def test_slip_leaves_the_predicted_steady_error_on_a_line():
    """Unicycle on a line with slip σ: |e| → σ|v| / ((1 − σ) k) (with k₁ = k₂ = k)."""
    slip, k = 0.1, 2.0
    res = track(Unicycle(), references.line(velocity=(1.0, 0.0)), controller=IOLinearization(offset=0.2, gains=(k, k)),
                duration=12.0, perturbation=Perturbation(slip=slip), method="rk4")
    assert res.final_error == pytest.approx(slip * 1.0 / ((1 - slip) * k), rel=1e-3)
    assert res.settled_time is None


def test_pure_pursuit_baseline_converges():
    res = track(MODELS["car"], REFS["circle"], controller=PurePursuit(lookahead=1.0), duration=8.0,
                perturbation=Perturbation(offset=0.3))
    assert res.final_error < 0.02 and res.max_error == pytest.approx(0.3, rel=1e-6)
    io = track(MODELS["car"], REFS["circle"], controller=IOLinearization(offset=0.3, gains=(2.0, 2.0)), duration=8.0,
               perturbation=Perturbation(offset=0.3), method="rk4")
    assert io.final_error < res.final_error


def test_planned_path_as_reference():
    traj = plan_trajectory(CarLike(wheelbase=0.5), [1, 1, 0, 0], [4, 4, 0, 0], cartesian=CartesianLimits(linear_velocity=1.0),
                           steering_velocity=1.0)
    ref = references.from_trajectory(traj)
    res = track(CarLike(wheelbase=0.5), ref, controller=IOLinearization(offset=0.2, gains=(2.0, 2.0)), duration=traj.duration,
                perturbation=Perturbation(offset=0.2), method="rk4")
    np.testing.assert_allclose(res.error_norm, 0.2 * np.exp(-2.0 * res.t), atol=1e-6)
    samp = traj.sample(np.linspace(0, traj.duration, 200))
    via = references.from_samples(samp.t, samp.x, samp.y)
    np.testing.assert_allclose(via.evaluate(samp.t[50:150])[0], ref.evaluate(samp.t[50:150])[0], atol=1e-9)


def test_two_level_control_tracks_wheels_and_path():
    res = track_two_level(DifferentialDrive(), REFS["circle"], controller=IOLinearization(offset=0.2, gains=(2.0, 2.0)),
                          duration=3.0, perturbation=Perturbation(offset=0.3))
    werr = res.extras["wheel_reference"] - res.extras["wheel_speed"]
    assert np.max(np.abs(werr[res.t > 1.0])) < 0.01 * np.max(np.abs(res.extras["wheel_reference"]))
    assert res.final_error < 0.01 and res.max_error == pytest.approx(0.3, rel=1e-3)
    assert "TrackingResult(diffdrive" in repr(res)


def test_tracking_result_is_a_trajectory_of_the_vehicle():
    """The contract: a timed result samples like a trajectory (exact at its own samples, clamped outside)."""
    from motionstack.mobile import MobileSamples
    from motionstack.trajectory import Trajectory

    res = track(MODELS["car"], REFS["circle"], duration=2.0, perturbation=Perturbation(offset=0.2), method="rk4")
    assert isinstance(res, Trajectory)
    assert (res.duration, res.dof) == (2.0, 4)
    smp = res.sample(res.t[[0, 700, 2000]])
    assert isinstance(smp, MobileSamples)
    np.testing.assert_array_equal(np.column_stack([smp.x, smp.y, smp.theta, smp.phi]), res.state[[0, 700, 2000]])
    np.testing.assert_array_equal(np.column_stack([smp.v, smp.omega]), res.inputs[[0, 700, 2000]])
    mid = res.sample(0.0005)                       # half a period: the mean of the neighbours
    np.testing.assert_allclose(mid.x, 0.5 * (res.state[0, 0] + res.state[1, 0]), rtol=1e-12)
    out = res.sample([-1.0, 5.0])
    np.testing.assert_array_equal(out.x, res.state[[0, -1], 0])
    assert set(smp.channels) == {"x", "y", "theta", "phi", "v", "omega"}
    with pytest.raises(TypeError):
        res.extras["wheel_speed"] = np.zeros(3)   # a frozen result holds read-only mappings


def test_period_is_the_output_step():
    res = track(Unicycle(), REFS["line"], duration=1.0, period=0.01, method="rk4")
    assert res.t.size == 101
    np.testing.assert_allclose(np.diff(res.t), 0.01, rtol=1e-12)
    fine = track(Unicycle(), REFS["line"], duration=1.0, method="rk4")
    assert fine.t.size == 1001


def test_summary_has_no_nan():
    res = track(Unicycle(), REFS["line"], duration=2.0, method="rk4")
    s = res.summary()
    assert set(s) == {"rms_error", "max_error", "final_error", "settled_time"}
    assert all(v is None or np.isfinite(v) for v in s.values())
    assert s["settled_time"] == 0.0


@pytest.mark.parametrize("call, exc, fragment", [
    (lambda: track(CarLike(wheelbase=2.0, steering_max=0.3), references.circle(radius=1.0)), Unreachable,
     "leaves the car's reach"),
    (lambda: IOLinearization(offset=0.0), InvalidInput, "`offset` must be non-zero"),
    (lambda: IOLinearization(gains=(1.0, -1.0)), InvalidInput, "`gains[1]`"),
    (lambda: Perturbation(slip=1.0), InvalidInput, "`slip` must be in [0, 1)"),
    (lambda: Perturbation(noise=-0.1), InvalidInput, "`noise` must be ≥ 0"),
    (lambda: track(Unicycle(), references.line(), duration=0.0), InvalidInput, "`duration`"),
    (lambda: track(Unicycle(), references.line(), period=0.0), InvalidInput, "`period` must be finite and > 0"),
    (lambda: track(Unicycle(), references.line(), duration=1e9, period=1e-6), InvalidInput, "give a longer `period`"),
    (lambda: track(Unicycle(), "line"), InvalidInput, "`reference` must be a Reference"),
    (lambda: track(Unicycle(), references.line(), controller=PurePursuit(), method="rk4"), InvalidInput, "pure pursuit"),
    (lambda: references.line(velocity=(0, 0)), InvalidInput, "non-zero"),
    (lambda: references.from_samples([0, 1, 1, 2], [0, 1, 2, 3], [0, 0, 0, 0]), InvalidInput, "strictly increasing"),
    (lambda: track_two_level(Unicycle(), references.line()), InvalidInput, "needs a DifferentialDrive"),
])
def test_bad_tracking_inputs(call, exc, fragment):
    with pytest.raises(exc) as info:
        call()
    assert fragment in str(info.value) and "\n" not in str(info.value)


def test_compiled_noise_equals_the_numpy_noise():
    from motionstack.mobile.fast_loop import noise_on_grid

    p = Perturbation(noise=0.3, seed=11)
    t = np.arange(5000) * 5e-4
    np.testing.assert_allclose(noise_on_grid(*p.noise_parameters(), 5e-4, t.size), p.noise_at(t), atol=1e-12)
    assert np.std(p.noise_at(np.linspace(0, 200, 200001))[:, 0]) == pytest.approx(0.3, rel=0.15)
