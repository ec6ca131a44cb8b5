"""Benchmark: how soon the ``motionstack`` command answers, as whole processes.

Each figure is the wall time of a fresh process (min and median of ``--runs``):
``python -c "import numpy"`` as the yardstick, ``motionstack --help``, ``--version``,
``motionstack CMD --help`` for every command (the ``mobile``/``optimize``/``polish``
subcommands too), and three real commands — ``ptp``, ``retime``, ``run`` — cold (numba's
cache in a fresh empty ``NUMBA_CACHE_DIR``, so every kernel compiles; the shared cache is
not touched) and warm (the shared cache filled by one unmeasured run first).

Every help and the version run beside the yardstick (one yardstick run before each of
theirs), so a loaded machine slows both alike; the ratio is min over min of the pair.
Exits 1 when any ``--help`` or ``--version`` takes more than ``LIMIT`` times the yardstick.

Run: ``.venv/bin/python bench/startup.py [--runs N] [--cold-runs N]``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from motionstack.cli.lazy_group import load_command
from motionstack.cli.registry import COMMANDS

LIMIT = 3.0  # a --help may take at most this many times `python -c "import numpy"`
ROOT = Path(__file__).resolve().parents[1]
MOTIONSTACK = str(Path(sys.executable).with_name("motionstack"))
NUMPY = [sys.executable, "-c", "import numpy"]
EX = ROOT / "examples"
WORK = {  # real commands, as in the README
    "ptp": ["ptp", "--q0", "0,0,0,0,0,0", "--q1", "90,-45,30,120,10,-60", "--vmax", "150,150,180,300,300,400",
            "--amax", "500", "--jmax", "5000", "--deg"],
    "retime": ["retime", "--robot", "ur5", "--waypoints", str(EX / "waypoints_ur5.csv"), "--amax", "4",
               "--grid", "500"],
    "run": ["run", str(EX / "programs/pack.pdl"), "--robot", "puma560",
            "--positions", str(EX / "programs/pack_positions.yaml"), "--io", str(EX / "programs/pack_io.yaml")],
}


def wall(argv: list[str], env: dict[str, str] | None = None) -> float:
    """Seconds from start to exit of one process (its output discarded; a failure stops the benchmark)."""
    t0 = time.perf_counter()
    proc = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env, cwd=ROOT, text=True)
    seconds = time.perf_counter() - t0
    if proc.returncode != 0:
        sys.exit(f"{' '.join(argv)} failed ({proc.returncode}): {proc.stderr.strip()[-300:]}")
    return seconds


def help_lines() -> list[list[str]]:
    """``--help``, ``--version`` and ``CMD --help`` for every command and subcommand."""
    lines = [["--help"], ["--version"]]
    for entry in COMMANDS:
        lines.append([entry.name, "--help"])
        if entry.group:  # the bench may import the group: it is not the process being timed
            lines += [[entry.name, sub, "--help"] for sub in load_command(entry).commands]
    return lines


def beside_numpy(args: list[str], runs: int) -> tuple[list[float], list[float]]:
    """``runs`` timings of ``motionstack ARGS``, each right after one of the yardstick."""
    base, times = [], []
    for _ in range(runs):
        base.append(wall(NUMPY))
        times.append(wall([MOTIONSTACK, *args]))
    return base, times


def cold_and_warm(args: list[str], runs: int, cold_runs: int) -> tuple[list[float], list[float]]:
    cold = []
    for _ in range(cold_runs):
        with tempfile.TemporaryDirectory(prefix="numba-cold-") as cache:
            cold.append(wall([MOTIONSTACK, *args], env={**os.environ, "NUMBA_CACHE_DIR": cache}))
    wall([MOTIONSTACK, *args])  # fills the shared cache (if it was not already)
    return cold, [wall([MOTIONSTACK, *args]) for _ in range(runs)]


def row(name: str, times: list[float], base: float | None = None, flag: str = "") -> str:
    ratio = f"{min(times) / base:6.2f}×" if base else " " * 7
    return f"{name:<44} {min(times):8.3f} {statistics.median(times):8.3f}  {ratio} {flag}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5, help="timed runs per line (default 5)")
    parser.add_argument("--cold-runs", type=int, default=2, help="cold runs of each real command (default 2)")
    parser.add_argument("--skip-work", action="store_true", help="only the start-up lines, not ptp/retime/run")
    opts = parser.parse_args()
    wall(NUMPY)  # the first process after a while pays for the disk cache; not timed
    print(f"{'process (wall time, s)':<44} {'min':>8} {'median':>8}  {'÷ numpy':>7}")
    numpy_all: list[float] = []
    worst: tuple[float, str] = (0.0, "")
    failed = []
    lines = []
    for args in help_lines():
        base, times = beside_numpy(args, opts.runs)
        numpy_all += base
        ratio = min(times) / min(base)
        name = "motionstack " + " ".join(args)
        if args[0] not in ("--help", "--version"):
            worst = max(worst, (ratio, name))
        flag = f"> {LIMIT:g}×" if ratio > LIMIT else ""
        if flag:
            failed.append(name)
        lines.append(row(name, times, min(base), flag))
    print(row('python -c "import numpy"', numpy_all))
    print(*lines, sep="\n")
    print(f"worst CMD --help: {worst[1]} at {worst[0]:.2f}× the numpy import")
    if not opts.skip_work:
        base = min(numpy_all)
        for name, args in WORK.items():
            cold, warm = cold_and_warm(args, opts.runs, opts.cold_runs)
            print(row(f"motionstack {name} … (cold: empty numba cache)", cold, base))
            print(row(f"motionstack {name} … (warm)", warm, base))
    if failed:
        print(f"slower than {LIMIT:g}× `import numpy`: {', '.join(failed)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
