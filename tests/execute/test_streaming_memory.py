"""A 1,000-cycle run with bounded memory: peak RSS flat in the cycle count, the run itself under 100 MB."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

PROGRAMS = Path(__file__).resolve().parents[2] / "examples" / "programs"
SRC = Path(__file__).resolve().parents[2] / "src"


#: Runs the CLI and reports, on its last two stderr lines, the process's resident memory once
#: the libraries a run uses are imported (VmRSS: numba's LLVM and pinocchio alone are ~175 MB)
#: and its own peak (VmHWM) after the run. (The rusage of a child is no use here: Linux carries
#: the parent's high-water mark over fork/exec.)
_CHILD = ("import sys\nimport motionstack.execute.executor, motionstack.io.sample_files, motionstack.robot.robot\n"
          "from motionstack.cli import main\n"
          "status = lambda key: next(l for l in open('/proc/self/status') if l.startswith(key))\n"
          "libraries = status('VmRSS')\ntry:\n    main(sys.argv[1:])\nfinally:\n"
          "    sys.stderr.write(libraries + status('VmHWM'))\n")


def run_memory_mb(cycles: int, out: Path) -> float:
    """Peak resident memory (MB) of `motionstack run pack.pdl --cycles N --out FILE` in a
    subprocess, above what its libraries take once imported."""
    cmd = [sys.executable, "-c", _CHILD, "run", str(PROGRAMS / "pack.pdl"), "--start", "first",
           "--cycles", str(cycles), "--out", str(out), "--json"]
    proc = subprocess.run(cmd, env={**os.environ, "PYTHONPATH": str(SRC)}, stdout=subprocess.DEVNULL,
                          stderr=subprocess.PIPE, text=True, check=False)
    assert proc.returncode == 0, proc.stderr
    libraries, peak = (int(line.split()[1]) / 1024 for line in proc.stderr.splitlines()[-2:])
    return peak - libraries


@pytest.mark.slow
def test_thousand_cycles_stream_in_flat_memory(tmp_path):
    rss = {n: run_memory_mb(n, tmp_path / f"s{n}.csv") for n in (10, 100, 1000)}
    rows = sum(1 for _ in open(tmp_path / "s1000.csv")) - 1
    assert rows > 3_000_000  # 1,000 cycles of about 3.4 s at 1 ms, all written
    assert rss[1000] < 100, rss  # the run's own memory, above its libraries'
    assert rss[1000] - rss[10] < 40, rss  # flat: the samples are not held (in memory they would be ~1.5 GB)


def test_hundred_cycles_stream_in_flat_memory(tmp_path):
    """The default run's case of the memory check above: 10 and 100 cycles, the same peak."""
    rss = {n: run_memory_mb(n, tmp_path / f"s{n}.csv") for n in (10, 100)}
    assert rss[100] < 100, rss
    assert rss[100] - rss[10] < 40, rss  # 100 cycles held in memory would be ~150 MB more
