"""Benchmark: the lecture's `pack` program end to end (parse → 1 ms samples → checks → controller).

Prints the wall time and peak memory of 10 cycles (goal: under 1 s and under 200 MB),
the scaling with the cycle count (1, 10, 100 cycles) to show the cost grows linearly, and
the peak RSS of streamed CLI runs ``motionstack run pack.pdl --cycles N --out FILE`` in a
subprocess for 10, 100, 1000 cycles (goal: flat in the number of cycles, under 300 MB;
``--rss-cycles`` changes the list, ``--rss-cycles ''`` skips it).

Run: ``make bench`` or ``.venv/bin/python bench/program.py``.
"""

from __future__ import annotations

import argparse
import resource
import subprocess
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

from motionstack.execute import ExecutionSettings, RunResult, run_program_file
from motionstack.robot import Robot, load_robot

EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "programs"


START = "first"  # the workload of the recorded figures; `--start home` once Robot.home exists


def one_run(robot: Robot, cycles: int, simulate: bool = True) -> tuple[float, float, float]:
    """Wall time (without tracing), traced peak memory (a second, traced run), motion time."""

    def go() -> RunResult:
        return run_program_file(robot, EXAMPLES / "pack.pdl", positions=EXAMPLES / "pack_positions.yaml",
                                io=EXAMPLES / "pack_io.yaml", cycles=cycles, settings=ExecutionSettings(simulate=simulate),
                                start=START)

    t0 = time.perf_counter()
    res = go()
    wall = time.perf_counter() - t0
    tracemalloc.start()  # tracing slows allocation down a lot: measured apart from the timing
    go()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return wall, peak / 2**20, res.duration


#: Runs the CLI and reports the process's own peak RSS (VmHWM) on its last stderr line. (The
#: rusage of a child is no use here: Linux carries the parent's high-water mark over fork/exec.)
_CHILD = ("import sys\nfrom motionstack.cli import main\ntry:\n    main(sys.argv[1:])\nfinally:\n"
          "    sys.stderr.write(next(l for l in open('/proc/self/status') if l.startswith('VmHWM')))\n")


def streamed_rss(cycles: int) -> tuple[float, float, int]:
    """Peak RSS (MB), wall time (s) and CSV rows of a streamed CLI run in a subprocess."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "samples.csv"
        cmd = [sys.executable, "-c", _CHILD, "run", str(EXAMPLES / "pack.pdl"), "--start", START,
               "--cycles", str(cycles), "--out", str(out), "--json"]
        t0 = time.perf_counter()
        proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, check=False)
        wall = time.perf_counter() - t0
        if proc.returncode != 0:
            raise SystemExit(proc.stderr)
        with open(out) as f:
            rows = sum(1 for _ in f) - 1
    return int(proc.stderr.splitlines()[-1].split()[1]) / 1024, wall, rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-cycles", type=int, default=100)
    parser.add_argument("--start", default="first", help="start pose of the run (default: first, as recorded)")
    parser.add_argument("--rss-cycles", default="10,100,1000", help="cycle counts of the streamed RSS runs")
    args = parser.parse_args()
    global START
    START = args.start
    robot = load_robot("puma560")
    one_run(robot, 1)  # warm up imports and caches
    wall, peak, dur = one_run(robot, 10)
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"== pack x 10 cycles on puma560: {dur:.2f} s of motion")
    print(f"wall time      : {wall * 1e3:8.1f} ms   (goal < 1000 ms)")
    print(f"peak memory    : {peak:8.1f} MB traced allocations, {rss:.0f} MB process max RSS (goal < 200 MB)")
    print("== scaling with the number of cycles")
    for cycles in (1, 10, args.max_cycles):
        w, p, d = one_run(robot, cycles)
        print(f"{cycles:4d} cycles: {w * 1e3:9.1f} ms wall, {w / cycles * 1e3:7.1f} ms/cycle, "
              f"{p:7.1f} MB peak, {d:8.1f} s of motion")
    w, _, _ = one_run(robot, 10, simulate=False)
    print(f"(10 cycles without the controller simulation: {w * 1e3:.1f} ms)")
    counts = [int(c) for c in args.rss_cycles.split(",") if c.strip()]
    if counts:
        print("== streamed `motionstack run --out FILE`, peak RSS of the subprocess (goal: flat, < 300 MB)")
    for cycles in counts:
        rss, w, rows = streamed_rss(cycles)
        print(f"{cycles:5d} cycles: {rss:7.1f} MB peak RSS, {w:7.1f} s wall, {rows:,} CSV rows")


if __name__ == "__main__":
    main()
