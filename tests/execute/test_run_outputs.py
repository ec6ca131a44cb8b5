"""`motionstack run` outputs (issue 11 §4, issue 18): streamed CSV, checked and committed together."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from motionstack.cli import main
from motionstack.cli.run_command import _KeptSamples
from motionstack.execute import ExecutionSettings, RunChunk, run_program_file
from motionstack.io.atomic import STAGE_PREFIX
from motionstack.robot import load_robot
from motionstack.trajectory import JointSamples

PROGRAMS = Path(__file__).resolve().parents[2] / "examples" / "programs"
PACK = PROGRAMS / "pack.pdl"
SRC = Path(__file__).resolve().parents[2] / "src"


def _cli(argv, capsys):
    with pytest.raises(SystemExit) as info:
        main(argv)
    out, err = capsys.readouterr()
    return info.value.code, out, err


def _run_args(*extra):
    return ["run", str(PACK), "--start", "first", "--io", str(PROGRAMS / "pack_io.yaml"), *extra]


def test_streamed_csv_holds_the_same_numbers_as_the_run(tmp_path, capsys):
    out = tmp_path / "s.csv"
    code, stdout, err = _cli(_run_args("--cycles", "2", "--out", str(out), "--json"), capsys)
    assert code == 0, err
    summary = json.loads(stdout)
    res = run_program_file(load_robot("puma560"), PACK, io=PROGRAMS / "pack_io.yaml", cycles=2, start="first")
    assert summary["peak_fractions"] == {q: res.peak_fraction(q) for q in ("velocity", "acceleration", "torque")}
    assert summary["cycle_times"] == list(res.cycle_times)
    header = out.read_text().splitlines()[0].split(",")
    assert header[:2] == ["t_s", "q1_deg"] and header[13] == "qdd1_deg_per_s2" and header[-1] == "tau6_Nm"
    assert len(header) == 25   # t, q, q̇, q̈ of 6 joints, τ
    rows = np.loadtxt(out, delimiter=",", skiprows=1)
    assert rows.shape == (res.sample_count, 25)
    np.testing.assert_allclose(rows[:, 0], res.samples.t, rtol=1e-8, atol=1e-9)
    np.testing.assert_allclose(rows[:, 1:7], np.degrees(res.samples.q), rtol=1e-8, atol=1e-7)
    np.testing.assert_allclose(rows[:, 13:19], np.degrees(res.samples.qdd), rtol=1e-8, atol=1e-6)
    np.testing.assert_allclose(rows[:, 19:], res.torque, rtol=1e-8, atol=1e-7)
    assert not list(tmp_path.glob(STAGE_PREFIX + "*"))


@pytest.mark.parametrize(("extra", "needle"), [
    (lambda d: ["--out", str(d / "x.txt"), "--events", str(d / "x.txt")], "are the same file"),
    (lambda d: ["--events", str(PROGRAMS / "pack_io.yaml")], "is also an input"),
    (lambda d: ["--out", str(PACK)], "is also an input"),
    (lambda d: ["--plot", str(d / "f.xyz")], "cannot write a figure as 'xyz'"),
    (lambda d: ["--out", str(d)], "is a directory"),
])
def test_bad_outputs_are_refused_before_running(tmp_path, capsys, extra, needle):
    before = {p: p.read_bytes() for p in PROGRAMS.iterdir()}
    t0 = time.perf_counter()
    code, _, err = _cli(_run_args("--cycles", "50", *extra(tmp_path)), capsys)
    assert code == 2 and err.count("\n") == 1 and needle in err, err
    assert time.perf_counter() - t0 < 3  # refused before 50 cycles ran
    assert list(tmp_path.iterdir()) == []
    assert {p: p.read_bytes() for p in PROGRAMS.iterdir()} == before


def test_cycles_beyond_the_budget_refused_unless_streamed(tmp_path, capsys):
    code, _, err = _cli(_run_args("--cycles", "1000000"), capsys)
    assert code == 2 and err.count("\n") == 1
    assert "1,000,000 cycles of" in err and "would need" in err and "--out" in err and "--max-samples" in err
    code, _, err = _cli(_run_args("--cycles", "3", "--max-samples", "5000", "--out", str(tmp_path / "s.csv")), capsys)
    assert code == 2 and "beyond the budget of 5,000 samples" in err
    assert list(tmp_path.iterdir()) == []
    code, _, err = _cli(_run_args("--max-samples", "0"), capsys)
    assert code == 2 and "max_samples" in err


def test_plot_of_a_streamed_run_is_drawn_from_evenly_spaced_samples():
    keep = _KeptSamples(points=100)
    dof, n = 2, 1234
    t = np.arange(n) * 1e-3
    q = np.column_stack([np.sin(t), np.cos(t)])
    for a in range(0, n, 97):
        b = min(a + 97, n)
        z = np.zeros((b - a, dof))
        keep(RunChunk(JointSamples(t[a:b], q[a:b], z, z, z), q[a:b] * 2, None))
    got = np.concatenate(keep.parts["t"])
    assert keep.stride > 1 and 100 <= got.size <= 2 * 100
    np.testing.assert_array_equal(got, t[:: keep.stride])
    np.testing.assert_array_equal(np.concatenate(keep.parts["torque"]), 2 * q[:: keep.stride])


def test_sigkill_mid_run_leaves_the_targets_untouched_and_the_next_run_cleans_up(tmp_path, capsys):
    out, ev = tmp_path / "out.csv", tmp_path / "events.jsonl"
    out.write_text("old samples\n")
    ev.write_text("old events\n")
    env = {**os.environ, "PYTHONPATH": str(SRC)}
    proc = subprocess.Popen([sys.executable, "-m", "motionstack.cli", *_run_args("--cycles", "400", "--out", str(out),
                                                                                "--events", str(ev))],
                            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 120
        staged = None
        while time.monotonic() < deadline and proc.poll() is None:
            found = [p for p in tmp_path.glob(f"{STAGE_PREFIX}{proc.pid}-*/out.csv") if p.stat().st_size > 200_000]
            if found:
                staged = found[0]
                break
            time.sleep(0.05)
        assert staged is not None, "the run never started streaming its samples"
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == -signal.SIGKILL
    assert out.read_text() == "old samples\n" and ev.read_text() == "old events\n"  # not partial, not replaced
    assert staged.parent.is_dir()  # the killed run's staging is left behind ...
    code, _, err = _cli(_run_args("--cycles", "1", "--out", str(out), "--events", str(ev)), capsys)
    assert code == 0, err
    assert not list(tmp_path.glob(STAGE_PREFIX + "*"))  # ... and the next run removes it
    assert out.read_text().startswith("t_s,q1_deg") and json.loads(ev.read_text().splitlines()[0])["kind"]


def test_no_output_is_written_when_the_run_fails_midway(tmp_path, capsys):
    """An error found late (after 30 s of samples were streamed) leaves the targets as they were."""
    out = tmp_path / "s.csv"
    out.write_text("old\n")
    prog = tmp_path / "late.pdl"
    prog.write_text("PROGRAM late\nVAR\n  a, b : JOINTPOS\nBEGIN\n  MOVE TO a\n  DELAY 30000\n  MOVE TO b\nEND late\n")
    (tmp_path / "late_positions.yaml").write_text("a: {joints: [0, -30, 20, 0, 40, 0]}\nb: {joints: [0, -30, 20, 0, 40, 500]}\n")
    code, _, err = _cli(["run", str(prog), "--out", str(out), "--no-sim"], capsys)
    assert code == 2 and err.count("\n") == 1 and "line 7" in err, err
    assert out.read_text() == "old\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["late.pdl", "late_positions.yaml", "s.csv"]
    assert ExecutionSettings().chunk_samples < 30_000  # the failure came after the first chunks
