"""Named results with short summaries that are trajectories; the 1 ms spline is a PiecewisePolynomial with exact peaks."""

import numpy as np
import pytest

from motionstack.cartesian import Line, SlerpInterpolation, plan_pose_trajectory
from motionstack.execute import (
    ExecutionSettings,
    JointSpline,
    MicroInterpolation,
    RunResult,
    Timeline,
    TimelineSamples,
    follow,
    micro_interpolate,
    run_program,
    sample_timeline,
)
from motionstack.execute.run_report import ReportReducer
from motionstack.limits import Binding, CartesianLimits, JointLimits, evaluate, joint_constraints
from motionstack.program.instructions import JointTarget
from motionstack.robot import load_robot
from motionstack.timing import PiecewisePolynomial
from motionstack.timing.piecewise_extrema import extrema
from motionstack.trajectory import JointSamples, Trajectory

PUMA = load_robot("puma560")
Q0 = np.array([0.1, -0.6, 0.3, 0.2, 0.9, 0.1])


def _follow():
    T0 = PUMA.fk(Q0)
    lim = CartesianLimits(linear_velocity=0.25, linear_acceleration=1.0, linear_jerk=10.0,
                          angular_velocity=1.0, angular_acceleration=3.0)
    line = Line(T0[:3, 3], T0[:3, 3] + [0.1, 0.15, -0.1])
    return follow(PUMA, plan_pose_trajectory(line, SlerpInterpolation(T0[:3, :3], T0[:3, :3]), lim), q0=Q0)


RES = _follow()


def test_joint_spline_is_a_piecewise_polynomial_matching_scipy():
    from scipy.interpolate import CubicSpline

    t = np.array([0.0, 0.01, 0.025, 0.04])
    q = np.array([[0.0, 1.0], [0.02, 0.9], [0.05, 0.85], [0.06, 0.9]])
    sp = JointSpline(t + 3.0, q, v0=[1.0, -5.0], v1=[0.5, 2.0])  # times start anywhere
    assert isinstance(sp, PiecewisePolynomial) and sp.dof == 2 and sp.duration == pytest.approx(0.04)
    ref = CubicSpline(t, q, axis=0, bc_type=((1, [1.0, -5.0]), (1, [0.5, 2.0])))
    tt = np.linspace(0, 0.04, 97)
    s = sp.sample(tt)
    for k, got in enumerate((s.q, s.qd, s.qdd, s.qddd)):
        np.testing.assert_allclose(got, ref(tt, k), atol=1e-10)


def test_follow_peaks_are_exact_spline_peaks():
    sp = RES.trajectory
    assert isinstance(sp, PiecewisePolynomial)
    lim = PUMA.limits
    exact_v = extrema(sp, 1).peak / lim.velocity
    exact_a = extrema(sp, 2).peak / lim.acceleration
    fractions, values = RES.report.peak_fractions(), RES.report.peak_values()
    np.testing.assert_allclose(fractions["velocity"], exact_v, rtol=1e-12)      # per joint, exact
    np.testing.assert_allclose(fractions["acceleration"], exact_a, rtol=1e-12)
    np.testing.assert_allclose(values["velocity"], extrema(sp, 1).peak, rtol=1e-12)   # rad/s
    assert set(fractions) == {"velocity", "acceleration"}
    exact_v = float(np.max(exact_v))
    dense = sp.sample(np.linspace(0, sp.duration, 200_001))
    sampled_v = float(np.max(np.abs(dense.qd) / lim.velocity))
    assert sampled_v <= exact_v * (1 + 1e-12) and sampled_v == pytest.approx(exact_v, rel=1e-6)


def test_results_print_short_summaries():
    text = repr(RES)
    assert text.startswith("FollowResult(") and "duration=" in text and len(text) < 300
    mi = micro_interpolate(RES.t_generator, RES.q_generator)
    assert isinstance(mi, MicroInterpolation) and len(repr(mi)) < 120
    assert "JointSpline(dof=6" in repr(mi.trajectory)


def test_sample_timeline_returns_a_named_result():
    from motionstack.execute.timeline import Segment
    from motionstack.program.instructions import SourceRef

    seg = Segment(0.5, RES.trajectory, RES.q_generator[0], RES.q_generator[-1], SourceRef(3, 1, "", None), "linear")
    tl = sample_timeline(RES.q_generator[0], [seg], np.array([0.0, 0.6, 5.0]))
    assert isinstance(tl, TimelineSamples)
    assert tl.active.tolist() == [-1, 0, -1]
    np.testing.assert_allclose(tl.samples.q[2], RES.q_generator[-1], atol=1e-12)
    assert repr(tl) == "TimelineSamples(3 samples, 1 in motion)"


def test_follow_result_is_its_spline():
    assert isinstance(RES, Trajectory) and RES.dof == 6 and RES.duration == RES.trajectory.duration
    t = np.array([0.3, 0.0, RES.duration])
    np.testing.assert_array_equal(RES.sample(t).q, RES.trajectory.sample(t).q)
    assert isinstance(RES.warnings, tuple)
    b = RES.report.binding
    assert isinstance(b, Binding) and 1 <= b.joint <= 6                       # joints from 1
    mi = micro_interpolate(RES.t_generator, RES.q_generator)
    assert mi.duration == mi.trajectory.duration and mi.dof == 6


PUMA_RUN = None


def _run() -> RunResult:
    global PUMA_RUN
    if PUMA_RUN is None:
        text = "PROGRAM t\nVAR\n  a, b : JOINTPOS\nBEGIN\n  MOVEFLY TO a\n  MOVE TO b\n  DELAY 100\nEND t\n"
        pos = {"a": JointTarget(np.array([0.4, -0.4, 0.3, 0.0, 0.8, 0.0])),
               "b": JointTarget(np.array([0.6, -0.2, 0.1, 0.2, 0.9, 0.1]))}
        PUMA_RUN = run_program(PUMA, text, language="pdl2", positions=pos, start=np.zeros(6),
                               settings=ExecutionSettings(simulate=False, chunk_samples=333))
    return PUMA_RUN


def test_run_result_samples_like_a_trajectory():
    """RunResult.sample(t) is the run's timeline: the 1 ms samples at their times, clamped at the ends."""
    res = _run()
    assert isinstance(res, Trajectory) and isinstance(res.trajectory, Timeline) and res.dof == 6
    s = res.samples
    assert res.duration == pytest.approx(float(s.t[-1]), abs=1e-12)
    idx = np.array([len(s) - 1, 0, 517, 1203])                          # any order
    got = res.sample(s.t[idx])
    for f in ("q", "qd", "qdd"):
        np.testing.assert_allclose(getattr(got, f), getattr(s, f)[idx], atol=1e-12)
    ends = res.sample([-1.0, res.duration + 5.0])                      # clamped to the end states
    np.testing.assert_allclose(ends.q, s.q[[0, -1]], atol=1e-12)
    np.testing.assert_array_equal(ends.t, [-1.0, res.duration + 5.0])
    assert res.sample(0.25).q.shape == (1, 6)


def test_run_result_is_frozen_with_tuples_and_a_report():
    res = _run()
    assert all(isinstance(getattr(res, f), tuple) for f in ("events", "cycle_times", "warnings", "segments"))
    with pytest.raises(TypeError):
        res.tracking_error["max"] = 0.0                                   # read-only
    with pytest.raises(TypeError):
        res.events[0].detail["x"] = 1
    whole = evaluate(joint_constraints(PUMA.limits, quantities=("velocity", "acceleration"), robot=PUMA),
                     res.samples)
    assert set(res.report.peak_fractions()) == {"velocity", "acceleration", "torque"}
    for name, fractions in whole.peak_fractions().items():          # the chunk-by-chunk report is exact
        np.testing.assert_array_equal(res.report.peak_fractions()[name], fractions)
        np.testing.assert_array_equal(res.report.peak_values()[name], whole.peak_values()[name])
    b = res.summary()["binding"]
    assert b["joint"] == res.report.binding.joint >= 1 and b["joint_name"] == PUMA.joint_names[b["joint"] - 1]
    assert "binding: joint" in repr(res) and len(repr(res)) < 300


def test_report_reducer_keeps_the_first_violation_and_the_peaks():
    lim = JointLimits(velocity=[1.0, 2.0], acceleration=[1.0, 1.0])
    cons = joint_constraints(lim, quantities=("velocity",))
    rng = np.random.default_rng(23)
    t = np.arange(40) * 0.1
    qd = rng.uniform(-2.5, 2.5, (40, 2))
    z = np.zeros((40, 2))
    whole = evaluate(cons, JointSamples(t, z, qd, z, z))
    reducer = ReportReducer()
    for part in np.array_split(np.arange(40), [7, 8, 30]):
        reducer.add(evaluate(cons, JointSamples(t[part], z[part], qd[part], z[part], z[part])))
    got = reducer.report()
    np.testing.assert_array_equal(got.peak_fractions()["velocity"], whole.peak_fractions()["velocity"])
    assert got.first_violation() == whole.first_violation() and got.binding == whole.binding
    assert got.evaluations[0].ratio.shape[0] <= 3 * 2                # at most three samples per joint
