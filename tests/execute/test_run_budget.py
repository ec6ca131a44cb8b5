"""Bounded time and memory in program execution (issue 11 §1): the sample budget, motionless cycles."""

import time

import numpy as np
import pytest

from motionstack import InvalidInput, ProgramError
from motionstack.budget import DEFAULT_MAX_SAMPLES
from motionstack.execute import ExecutionSettings, run_program
from motionstack.program import JointTarget, PoseTarget
from motionstack.robot import load_robot

PUMA = load_robot("puma560")
QA = np.array([0.0, -0.5, 0.3, 0.0, 0.8, 0.0])
QB = np.array([0.5, -0.3, 0.2, 0.2, 0.9, 0.1])
POS = {"a": JointTarget(QA, name="a"), "b": JointTarget(QB, name="b")}
NO_SIM = ExecutionSettings(simulate=False)
CYCLE = "PROGRAM c\nVAR\n  a, b : JOINTPOS\nBEGIN CYCLE\n  MOVE TO a\n  MOVE TO b\nEND c\n"


def _pdl(text, cycles=1, settings=NO_SIM, sink=None, positions=POS):
    return run_program(PUMA, text, language="pdl2", positions=positions, cycles=cycles, settings=settings,
                       start="first", sink=sink)


def test_default_budget_is_the_documented_one():
    assert ExecutionSettings().max_samples == DEFAULT_MAX_SAMPLES and ExecutionSettings().max_total_samples is None


def test_huge_delay_is_refused_before_sampling_with_line_and_column():
    t0 = time.perf_counter()
    with pytest.raises(ProgramError) as info:
        _pdl("PROGRAM d\nVAR\n  a, b : JOINTPOS\nBEGIN\n  MOVE TO a\n  MOVE TO b\n  DELAY 1e15\nEND d\n")
    assert time.perf_counter() - t0 < 5
    msg = str(info.value)
    assert info.value.location.line == 7 and info.value.location.column is not None
    assert "holding still for 1e+12 s would need 1e+15 samples" in msg and "20,000,000" in msg and "--max-samples" in msg
    assert "\n" not in msg and len(msg) < 300


def test_al_with_duration_beyond_the_budget_is_refused_at_its_line():
    frames = {"A": PoseTarget(PUMA.fk(QA), name="A"), "C": PoseTarget(PUMA.fk(QB), name="C")}
    with pytest.raises(ProgramError) as info:
        run_program(PUMA, "move ARM to A;\nmove ARM to C with duration = 1e6*seconds;\n", positions=frames,
                    language="al", settings=NO_SIM, start="first")
    assert info.value.location.line == 2 and "a motion lasting 1e+06 s" in str(info.value) and "would need 1e+09" in str(info.value)
    # within the budget the same statement runs (budget raised explicitly, motion kept short)
    ok = run_program(PUMA, "move ARM to A;\nmove ARM to C with duration = 4*seconds;\n", positions=frames,
                     language="al", settings=ExecutionSettings(simulate=False, max_samples=5000), start="first")
    assert ok.duration == pytest.approx(4.0, abs=0.011)


def test_a_slow_cartesian_motion_is_refused_before_it_is_inverted():
    positions = {"a": PoseTarget(PUMA.fk(QA), name="a"), "b": PoseTarget(PUMA.fk(QB), name="b")}
    t0 = time.perf_counter()
    with pytest.raises(ProgramError) as info:
        _pdl("PROGRAM l\nVAR\n  a, b : POSITION\nBEGIN\n  MOVE TO a\n  MOVE LINEAR TO b WITH $LIN_SPD = 1e-7\nEND l\n",
             positions=positions)
    assert time.perf_counter() - t0 < 5
    assert info.value.location.line == 6 and "linear motion lasting" in str(info.value) and "$LIN_SPD" in str(info.value)


def test_motionless_cycle_is_refused_on_its_first_pass():
    t0 = time.perf_counter()
    with pytest.raises(ProgramError) as info:
        _pdl("PROGRAM m\nVAR\n  a : JOINTPOS\nBEGIN CYCLE\n  $DOUT[1] := ON\nEND m\n", cycles=100_000_000)
    assert time.perf_counter() - t0 < 5
    msg = str(info.value)
    assert "no motion and takes no time" in msg and "100,000,000 times" in msg and "first pass" in msg
    assert info.value.location.line == 4 and info.value.location.column is not None
    # a cycle that only reaches its own start pose (start 'first') moves no more than that
    with pytest.raises(ProgramError, match="no motion and takes no time"):
        _pdl("PROGRAM m\nVAR\n  a : JOINTPOS\nBEGIN CYCLE\n  MOVE TO a\nEND m\n", cycles=3)


def test_a_cycle_that_only_waits_is_bounded_by_the_budget():
    with pytest.raises(InvalidInput, match=r"100,000,000 cycles of 1 s would need 1e\+11 samples"):
        _pdl("PROGRAM w\nVAR\n  a, b : JOINTPOS\nBEGIN CYCLE\n  MOVE TO a\n  DELAY 1000\nEND w\n", cycles=100_000_000)


def test_many_cycles_of_a_moving_program_refused_in_memory_allowed_streamed():
    t0 = time.perf_counter()
    with pytest.raises(InvalidInput) as info:
        _pdl(CYCLE, cycles=1_000_000)
    assert time.perf_counter() - t0 < 5
    msg = str(info.value)
    assert msg.startswith("1,000,000 cycles of") and "would need" in msg and "GiB" in msg
    assert "fewer cycles" in msg and "--out" in msg and "--max-samples" in msg
    # the same cycle count measured against a small budget: 5 cycles fit streamed, not in memory
    small = ExecutionSettings(simulate=False, max_samples=6000, chunk_samples=1000)
    with pytest.raises(InvalidInput, match="beyond the budget of 6,000 samples"):
        _pdl(CYCLE, cycles=5, settings=small)
    count = []
    res = _pdl(CYCLE, cycles=5, settings=small, sink=lambda c: count.append(len(c)))
    assert res.sample_count == sum(count) > 6000 and max(count) <= 1000
    # an explicit total cap still bounds the streamed run
    capped = ExecutionSettings(simulate=False, max_samples=6000, max_total_samples=6000, chunk_samples=1000)
    with pytest.raises(InvalidInput, match="beyond the budget of 6,000 samples"):
        _pdl(CYCLE, cycles=5, settings=capped, sink=lambda c: None)


def test_single_instructions_are_checked_even_when_streamed():
    small = ExecutionSettings(simulate=False, max_samples=3000, chunk_samples=1000)
    with pytest.raises(ProgramError) as info:
        _pdl("PROGRAM d\nVAR\n  a, b : JOINTPOS\nBEGIN\n  MOVE TO a\n  MOVE TO b\n  DELAY 5000\nEND d\n", settings=small,
             sink=lambda c: None)
    assert info.value.location.line == 7 and "holding still for 5 s" in str(info.value)


def test_program_without_motion_carries_its_line():
    with pytest.raises(ProgramError) as info:
        _pdl("PROGRAM n\nBEGIN\n  DELAY 10\nEND n\n")
    assert "makes no motion" in str(info.value) and info.value.location.line is not None and info.value.location.column is not None
