"""Batches: job files checked first, local pool and Ray, failures recorded, kill and resume."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from types import SimpleNamespace

import pytest

from motionstack import InvalidInput
from motionstack.batch import ResultsFile, read_jobs, run_batch
from motionstack.cli import main
from motionstack.cli.batch_command import execute_job


def _ptp(i: int, vmax: str = "1") -> dict:
    return {"id": f"p{i}", "command": "ptp",
            "args": ["--q0", "0,0", "--q1", f"{1 + i % 7},2", "--vmax", vmax, "--amax", "1", "--law", "trapezoidal"]}


def _write(path: Path, jobs: list[dict]) -> Path:
    path.write_text("".join(json.dumps(j) + "\n" for j in jobs))
    return path


def _records(out: Path) -> dict[str, dict]:
    return {r["id"]: r for r in ResultsFile(out / "results.jsonl").records()}


def test_job_file_errors_before_anything_runs(tmp_path):
    dup = _write(tmp_path / "dup.jsonl", [_ptp(1), _ptp(1)])
    with pytest.raises(InvalidInput, match="id 'p1' is used by jobs 1 and 2"):
        read_jobs(dup)
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"id": "a", "command": "ptp", "args": []}\n{"id": "b", "command"\n')
    with pytest.raises(InvalidInput, match=r"bad.jsonl line 2, column \d+: not a JSON object"):
        read_jobs(bad)
    unknown = _write(tmp_path / "u.jsonl", [{"id": "a", "command": "rm", "args": []}])
    with pytest.raises(InvalidInput, match="unknown `command` 'rm'; choose one of: .*ptp"):
        read_jobs(unknown, commands=frozenset({"ptp", "run"}))
    slash = _write(tmp_path / "s.jsonl", [{"id": "../x", "command": "ptp", "args": []}])
    with pytest.raises(InvalidInput, match="a folder name"):
        read_jobs(slash)
    yaml_file = tmp_path / "jobs.yaml"
    yaml_file.write_text("- {id: a, command: ptp, args: ['--q0', '0']}\n- {id: b, command: ptp}\n")
    assert [j.id for j in read_jobs(yaml_file)] == ["a", "b"]


def test_outputs_go_to_the_job_folder_and_inputs_stay_relative_to_the_job_file(tmp_path):
    (job,) = read_jobs(_write(tmp_path / "j.jsonl", [{"id": "r1", "command": "run",
                                                      "args": ["prog.pdl", "--out", "s.csv", "--plot=f.png"]}]))
    argv = job.arguments(Path("/results"))
    assert argv == ["run", "prog.pdl", "--out", "/results/r1/s.csv", "--plot=/results/r1/f.png", "--json"]
    assert job.base == tmp_path.resolve()


def test_local_batch_records_every_job_and_failures(tmp_path, capsys):
    jobs = _write(tmp_path / "jobs.jsonl", [_ptp(i) for i in range(6)] + [_ptp(99, vmax="-1")])
    with pytest.raises(SystemExit) as exc:
        main(["batch", str(jobs), "--out", str(tmp_path / "out"), "--json"])
    assert exc.value.code == 1                          # some job failed
    summary = json.loads(capsys.readouterr().out)
    assert (summary["jobs"], summary["ok"], summary["failed"]) == (7, 6, 1)
    recs = _records(tmp_path / "out")
    assert recs["p3"]["result"]["duration"] == pytest.approx(5.0)   # 4 rad at 1 rad/s, 1 rad/s²: h/v + v/a
    assert recs["p99"]["error"] == "`velocity[0]` must be finite and > 0, got -1.0"
    assert recs["p99"]["result"] is None and recs["p99"]["status"] == "failed"


def test_two_workers_give_the_same_results_as_one(tmp_path):
    jobs = read_jobs(_write(tmp_path / "jobs.jsonl", [_ptp(i) for i in range(12)]))
    one = run_batch(jobs, tmp_path / "one", execute_job, workers=1)
    two = run_batch(jobs, tmp_path / "two", execute_job, workers=2, chunk=3)
    assert (one.ok, two.ok) == (12, 12)
    r1, r2 = _records(tmp_path / "one"), _records(tmp_path / "two")
    assert {k: v["result"] for k, v in r1.items()} == {k: v["result"] for k, v in r2.items()}


def test_existing_results_need_resume(tmp_path):
    jobs = read_jobs(_write(tmp_path / "jobs.jsonl", [_ptp(1)]))
    run_batch(jobs, tmp_path / "out", execute_job)
    with pytest.raises(InvalidInput, match="pass --resume"):
        run_batch(jobs, tmp_path / "out", execute_job)
    again = run_batch(jobs, tmp_path / "out", execute_job, resume=True)
    assert (again.skipped, again.ok, again.jobs_per_second) == (1, 1, None)


def test_a_cut_last_line_is_not_a_record(tmp_path):
    f = ResultsFile(tmp_path / "results.jsonl")
    f.append({"id": "a", "status": "ok", "result": {"x": float("nan")}, "error": None, "seconds": 0.1})
    with (tmp_path / "results.jsonl").open("a") as fh:
        fh.write('{"id": "b", "sta')
    assert f.finished() == {"a"}
    assert (tmp_path / "results.jsonl").read_text().count("\n") == 1
    (rec,) = f.records()
    assert rec["result"] == {"x": None}                 # no NaN in JSON


def _lines(path: Path) -> int:
    return path.read_bytes().count(b"\n") if path.exists() else 0


def test_kill_and_resume_equals_a_clean_run(tmp_path, capsys):
    """SIGKILL a batch mid-way, resume it: the result set equals a clean run's, nothing twice.

    The kill waits for the event it is about (three records written), not for a time; the
    resume runs in this process.
    """
    n = 40
    jobs = _write(tmp_path / "jobs.jsonl", [_ptp(i) for i in range(n)])
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "motionstack", "batch", str(jobs), "--out", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 120    # a deadline for a hung child, not a wait for the event
        while _lines(out / "results.jsonl") < 3 and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.01)
        assert _lines(out / "results.jsonl") >= 3, f"the batch wrote no 3 records: {proc.poll()=}"
        os.kill(proc.pid, signal.SIGKILL)
    finally:
        if proc.poll() is None:
            proc.kill()
        proc.communicate(timeout=60)
    before = len(list(ResultsFile(out / "results.jsonl").records()))
    assert 3 <= before <= n
    with pytest.raises(SystemExit) as info:
        main(["batch", str(jobs), "--out", str(out), "--resume", "--json"])
    stdout, stderr = capsys.readouterr()
    done = SimpleNamespace(returncode=info.value.code, stdout=stdout, stderr=stderr)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["skipped"] == before
    ids = [r["id"] for r in ResultsFile(out / "results.jsonl").records()]
    assert sorted(ids) == sorted(f"p{i}" for i in range(n)) and len(ids) == n   # nothing twice, nothing lost
    clean = run_batch(read_jobs(jobs), tmp_path / "clean", execute_job)
    assert clean.ok == n
    strip = lambda recs: {k: v["result"] for k, v in recs.items()}  # noqa: E731
    assert strip(_records(out)) == strip(_records(tmp_path / "clean"))


def test_ray_backend_runs_the_same_jobs(tmp_path):
    pytest.importorskip("ray", reason="Ray is an optional extra: pip install 'motionstack[ray]'")
    jobs = read_jobs(_write(tmp_path / "jobs.jsonl", [_ptp(i) for i in range(8)] + [_ptp(50, vmax="0")]))
    summary = run_batch(jobs, tmp_path / "ray", execute_job, backend="ray", workers=2, chunk=2)
    assert (summary.ok, summary.failed) == (8, 1)
    run_batch(jobs, tmp_path / "local", execute_job)
    strip = lambda recs: {k: (v["status"], v["result"], v["error"]) for k, v in recs.items()}  # noqa: E731
    assert strip(_records(tmp_path / "ray")) == strip(_records(tmp_path / "local"))


def test_bad_engine_arguments(tmp_path):
    jobs = read_jobs(_write(tmp_path / "jobs.jsonl", [_ptp(1)]))
    with pytest.raises(InvalidInput, match="`workers` must be a positive integer"):
        run_batch(jobs, tmp_path / "o", execute_job, workers=0)
    with pytest.raises(InvalidInput, match="`backend` must be one of local, ray"):
        run_batch(jobs, tmp_path / "o", execute_job, backend="dask")
    (tmp_path / "file").write_text("x")
    with pytest.raises(InvalidInput, match="is a file"):
        run_batch(jobs, tmp_path / "file", execute_job)


def test_python_m_motionstack_batch_with_two_workers(tmp_path):
    """Spawned workers import the parent's main module: `python -m motionstack` must not run again."""
    jobs = _write(tmp_path / "jobs.jsonl", [_ptp(i) for i in range(4)])
    done = subprocess.run([sys.executable, "-m", "motionstack", "batch", str(jobs), "--out", str(tmp_path / "o"),
                           "--workers", "2", "--json"], capture_output=True, text=True, timeout=180)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["ok"] == 4
    assert len(list(ResultsFile(tmp_path / "o" / "results.jsonl").records())) == 4
