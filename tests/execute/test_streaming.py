"""Streaming long runs (issue 18): chunked runs equal one-pass runs exactly; bounded memory."""

from pathlib import Path

import numpy as np
import pytest

from motionstack.execute import (
    AxisSimulator,
    ControllerGains,
    ExecutionSettings,
    RunChunk,
    TimelineSampler,
    run_program,
    run_program_file,
    sample_timeline,
    simulate_axes,
)
from motionstack.program import JointTarget
from motionstack.robot import load_robot

PROGRAMS = Path(__file__).resolve().parents[2] / "examples" / "programs"
PUMA = load_robot("puma560")
QA = np.array([0.0, -0.5, 0.3, 0.0, 0.8, 0.0])
QB = np.array([0.5, -0.3, 0.2, 0.2, 0.9, 0.1])
QC = np.array([0.9, -0.2, 0.1, 0.3, 1.0, 0.2])
SHORT = ("PROGRAM s\nVAR\n  a, b, c : JOINTPOS\nBEGIN CYCLE\n  MOVE TO a\n  MOVEFLY TO b\n  MOVE TO c\n"
         "  $DOUT[1] := ON\n  DELAY 30\nEND s\n")
POSITIONS = {"a": JointTarget(QA, name="a"), "b": JointTarget(QB, name="b"), "c": JointTarget(QC, name="c")}
ONE_PASS = 10**9  # a chunk larger than any run here: sampled in one pass


def _short(cycles, chunk, law="computed_torque", sink=None, simulate=True):
    settings = ExecutionSettings(chunk_samples=chunk, simulate=simulate, gains=ControllerGains(law=law))
    return run_program(PUMA, SHORT, language="pdl2", positions=POSITIONS, cycles=cycles, settings=settings,
                       start="first", sink=sink)


def _same_summary(a, b):
    assert a.cycle_times == b.cycle_times and a.tracking_error == b.tracking_error
    for q in ("position", "velocity", "acceleration", "torque"):  # the chunk-by-chunk report is exact
        for x, y in ((a.report.peak_fractions(), b.report.peak_fractions()), (a.report.peak_values(), b.report.peak_values())):
            assert (q in x) == (q in y) and (q not in x or np.array_equal(x[q], y[q]))
    assert a.report.binding == b.report.binding
    assert [e.as_dict() for e in a.events] == [e.as_dict() for e in b.events]
    assert a.sample_count == b.sample_count and a.duration == b.duration and a.warnings == b.warnings


def _same_arrays(res, samples, torque, controller):
    for f in ("t", "q", "qd", "qdd", "qddd"):
        assert np.array_equal(getattr(res.samples, f), getattr(samples, f)), f
    assert np.array_equal(res.torque, torque)
    for f in ("q", "tau", "error"):
        assert np.array_equal(getattr(res.controller, f), getattr(controller, f)), f


# PID in the default run; the computed-torque case (~6 s, the same chunking) in the slow stage
@pytest.mark.parametrize("law", [pytest.param("computed_torque", marks=pytest.mark.slow), "pid"])
def test_fifty_cycles_chunked_equal_one_pass_exactly(law):
    """Chunks of 997 samples (cut inside motions, fly windows and delays) change no number."""
    whole = _short(50, ONE_PASS, law)
    chunked = _short(50, 997, law)
    assert len(whole.cycle_times) == 50 and whole.sample_count > 50 * 997 / 10
    _same_summary(whole, chunked)
    _same_arrays(chunked, whole.samples, whole.torque, whole.controller)
    got = []
    streamed = _short(50, 997, law, sink=got.append)
    assert streamed.streamed and streamed.samples is None and streamed.controller is None
    _same_summary(whole, streamed)
    assert all(isinstance(c, RunChunk) and 0 < len(c) <= 997 for c in got) and len(got) > 40
    assert sum(len(c) for c in got) == whole.sample_count
    join = {f: np.concatenate([getattr(c.samples, f) for c in got]) for f in ("t", "q", "qd", "qdd", "qddd")}
    assert np.array_equal(join["t"], whole.samples.t) and np.array_equal(join["q"], whole.samples.q)
    assert np.array_equal(join["qdd"], whole.samples.qdd)
    assert np.array_equal(np.concatenate([c.torque for c in got]), whole.torque)
    assert np.array_equal(np.concatenate([c.controller.error for c in got]), whole.controller.error)


def test_pack_chunked_equals_one_pass_with_cartesian_overfly_program():
    """palletize flies between linear moves (Cartesian over-fly replaces a segment): still exact."""
    kw = dict(positions=PROGRAMS / "palletize_positions.yaml", io=PROGRAMS / "palletize_io.yaml", cycles=2,
              start="first")
    whole = run_program_file(PUMA, PROGRAMS / "palletize.pdl", settings=ExecutionSettings(chunk_samples=ONE_PASS), **kw)
    chunked = run_program_file(PUMA, PROGRAMS / "palletize.pdl", settings=ExecutionSettings(chunk_samples=333), **kw)
    _same_summary(whole, chunked)
    _same_arrays(chunked, whole.samples, whole.torque, whole.controller)


def test_streamed_run_keeps_only_a_chunk_in_memory():
    """A sink that only counts: the run holds no samples and the counts add up."""
    seen = []
    res = _short(5, 500, sink=lambda c: seen.append((len(c), float(c.samples.t[0]), float(c.samples.t[-1]))))
    assert res.samples is None and res.torque is None
    assert sum(n for n, _, _ in seen) == res.sample_count
    starts = [t0 for _, t0, _ in seen]
    assert starts == sorted(starts) and all(b[1] > a[2] for a, b in zip(seen, seen[1:], strict=False))
    assert seen[-1][2] == pytest.approx(res.duration)
    assert "streamed" in repr(res)


def test_timeline_sampler_blocks_equal_one_call():
    res = _short(2, ONE_PASS, simulate=False)
    t = res.samples.t
    sampler = TimelineSampler(res.samples.q[0], res.segments)
    parts = [sampler.sample(b) for b in np.split(t, [1, 2, 500, 501, 1777, 3000])]
    whole = sample_timeline(res.samples.q[0], res.segments, t)
    assert np.array_equal(np.concatenate([p.samples.q for p in parts]), whole.samples.q)
    assert np.array_equal(np.concatenate([p.active for p in parts]), whole.active)
    assert np.array_equal(whole.samples.q, res.samples.q)
    with pytest.raises(Exception, match="previous block"):
        sampler.sample(t[:3])


def test_axis_simulator_rejects_a_step_off_the_period():
    res = _short(1, ONE_PASS, simulate=False)
    s = res.samples
    sim = AxisSimulator(PUMA, None, period=1e-3)
    part = sim.track(sample_timeline(s.q[0], res.segments, s.t[:100]).samples)
    np.testing.assert_array_equal(part.q, simulate_axes(PUMA, sample_timeline(s.q[0], res.segments, s.t[:100]).samples).q)
    with pytest.raises(Exception, match="uniform"):
        sim.track(sample_timeline(s.q[0], res.segments, s.t[150:200]).samples)


def test_chunk_settings_are_validated():
    for bad in (0, -5, 2.5, True, None):
        with pytest.raises(Exception, match="chunk_samples"):
            ExecutionSettings(chunk_samples=bad)
    with pytest.raises(Exception, match="max_samples"):
        ExecutionSettings(max_samples=0)
    with pytest.raises(Exception, match="sink"):
        _short(1, ONE_PASS, sink="file.csv")
