"""The pack program on a PUMA 560: the run figure, the arm animation and the HTML report.

    python examples/report_demo.py [--out DIR] [--cycles N]

Writes ``pack.png`` (joint profiles against each joint's limits, cycles, targets and
fly-bys marked), ``pack.gif`` (the arm as a stick model with its TCP trace) and
``pack_report.html`` (one self-contained file: summary, event log linked to the program,
interactive plots and a 3-D view with play/pause/scrub) and prints their paths.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from motionstack.execute import run_program_file
from motionstack.robot import load_robot
from motionstack.viz import animate, plot_run
from motionstack.viz.report import write_report

PROGRAMS = Path(__file__).resolve().parent / "programs"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("."))
    parser.add_argument("--cycles", type=int, default=2)
    args = parser.parse_args()
    robot = load_robot("puma560")
    program = PROGRAMS / "pack.pdl"
    result = run_program_file(robot, program, cycles=args.cycles)
    origins = robot.joint_origins          # q (M, dof) -> (M, dof + 1, 3): joints, then the TCP
    args.out.mkdir(parents=True, exist_ok=True)
    title = f"pack on {robot.name}, {args.cycles} cycle(s)"
    figure, gif, report = args.out / "pack.png", args.out / "pack.gif", args.out / "pack_report.html"
    plot_run(result, figure, title=title, limits=robot.limits, joint_types=robot.joint_types)
    table = [[[0.35, -0.25, -0.1], [0.75, 0.25, 0.05]]]  # a table under the work area, m
    info = animate(result.samples.t, result.samples.q, origins, gif, fps=8, max_frames=60, boxes=table, title=title, dpi=60)
    write_report(report, result, title=title, program_text=program.read_text(encoding="utf-8"), program_name=program.name,
                 limits=robot.limits, joint_types=robot.joint_types, joint_origins=origins, boxes=table,
                 summary={"robot": robot.name})
    print(f"figure:    {figure}")
    print(f"animation: {gif} ({info.frames} frames at {info.fps:.3g} frames/s)")
    print(f"report:    {report}")


if __name__ == "__main__":
    main()
