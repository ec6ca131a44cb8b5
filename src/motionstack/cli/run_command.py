"""`motionstack run PROGRAM`: execute a robot program off-line and prove it feasible.

The run is streamed (:func:`motionstack.execute.run_program_file` with a sink): samples are
verified, tracked and, with ``--out``, appended to the CSV a chunk at a time, so memory
stays bounded however many cycles run. All outputs (``--out``, ``--events``, ``--plot``)
are checked against each other and the inputs before anything runs, written into a
staging folder, and renamed onto their targets together only when the whole run
succeeded (:class:`motionstack.io.OutputSet`). The sample budget: without ``--out`` the
run's total is capped by ``--max-samples`` (default
:data:`motionstack.budget.DEFAULT_MAX_SAMPLES`), as if it were held in memory; with
``--out`` the total is capped only by an explicit ``--max-samples`` — it is bounded by the
cycles asked for — and every single wait or motion is still checked against the budget.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from typing import IO, TYPE_CHECKING, Annotated, get_args

import typer
from rich.console import Console
from rich.table import Table

from ..errors import InvalidInput
from ..execute import ControlLaw, DynamicsMode, FlyMode  # the lazy facade: these load .modes only
from ..program import LANGUAGES  # the lazy facade: the registry alone, no grammar
from .app import commands as new_commands
from .robot_options import (
    LimitsOpt,
    LockOpt,
    PayloadOpt,
    RobotOpt,
    TipOpt,
    UrdfOpt,
    joint_values,
    load_robot_options,
)

if TYPE_CHECKING:
    import numpy as np

    from ..execute import RunChunk, RunResult
    from ..robot import Robot

# numpy and the motion modules (execute, io, program) are imported inside the functions that use
# them: start-up cost (`motionstack CMD --help` does not wait for them).

__all__ = ["run"]

commands = new_commands()

# the library's own words (motionstack.execute.modes), so `--controller pid` is `law="pid"`
_CONTROLLERS: tuple[str, ...] = get_args(ControlLaw)
_DYNAMICS: tuple[str, ...] = get_args(DynamicsMode)
_FLY: tuple[str, ...] = get_args(FlyMode)
PLOT_POINTS = 50_000  # a long run's figure is drawn from at most about this many evenly spaced samples


def parse_start(text: str, robot: Robot, *, deg: bool, mm: bool) -> str | np.ndarray:
    """``--start``: ``home``, ``first`` or a position name pass through; numbers are joint values."""
    word = text.strip()
    if word[:1].isdigit() or word[:1] in ("+", "-", "."):  # position names are identifiers
        return joint_values("--start", word, robot, deg=deg, mm=mm)
    return word


class _CsvRows:
    """Appends each chunk's rows to the (staged) samples CSV in the one sample schema of
    :mod:`motionstack.io` (``t_s, q<j>_<unit>, qd<j>_<unit>_per_s, qdd…, tau<j>_<Nm|N>``):
    revolute joints in deg, prismatic joints in mm, each column naming its unit."""

    def __init__(self, path: Path, joint_types: tuple[str, ...]) -> None:
        self.file: IO[str] = open(path, "w", encoding="utf-8", newline="")  # noqa: SIM115 (closed by close())
        self.joint_types = joint_types
        self.header = False

    def __call__(self, chunk: RunChunk) -> None:
        import numpy as np

        from ..io import SampleTable

        s = chunk.samples
        table = SampleTable(s.t, s.q, s.qd, s.qdd, torque=chunk.torque, joint_types=self.joint_types)
        names, values = table.columns(angle_unit="deg", length_unit="mm")
        if not self.header:
            self.file.write(",".join(names) + "\n")
            self.header = True
        np.savetxt(self.file, values, delimiter=",", fmt="%.9g")

    def close(self) -> None:
        self.file.close()


class _KeptSamples:
    """The run's samples kept as chunks arrive: every ``stride``-th one, the stride doubling
    whenever more than ``2·points`` are held (a long run's figure), or all of them
    (``points=None``: an ``--out`` format that is not streamed, JSON, NPZ, Parquet, ROS YAML)."""

    def __init__(self, points: int | None = PLOT_POINTS) -> None:

        self.points = points
        self.stride = 1
        self.seen = 0
        self.parts: dict[str, list[np.ndarray]] = {}

    def __call__(self, chunk: RunChunk) -> None:
        import numpy as np

        n = len(chunk)
        index = np.arange(self.seen, self.seen + n)
        self.seen += n
        keep = index % self.stride == 0
        fields = {"i": index, **{f: getattr(chunk.samples, f) for f in ("t", "q", "qd", "qdd", "qddd")}}
        if chunk.torque is not None:
            fields["torque"] = chunk.torque
        if chunk.controller is not None:
            fields.update(cq=chunk.controller.q, ctau=chunk.controller.tau, cerr=chunk.controller.error)
        for name, values in fields.items():
            self.parts.setdefault(name, []).append(values[keep])
        if self.points is not None and sum(len(p) for p in self.parts["i"]) > 2 * self.points:
            self.stride *= 2
            every = np.concatenate(self.parts["i"]) % self.stride == 0
            self.parts = {name: [np.concatenate(p)[every]] for name, p in self.parts.items()}

    def result(self, result: RunResult) -> RunResult:
        """``result`` with these samples (a streamed result holds none)."""
        import numpy as np

        from ..execute import ControllerResult
        from ..trajectory import JointSamples

        a = {name: np.concatenate(p) for name, p in self.parts.items()}
        controller = ControllerResult(a["cq"], a["ctau"], a["cerr"]) if "cq" in a else None
        return replace(result, samples=JointSamples(a["t"], a["q"], a["qd"], a["qdd"], a["qddd"]),
                       torque=a.get("torque"), controller=controller)


@commands.command()
def run(
    program: Annotated[Path, typer.Argument(help="program file: .pdl (PDL2) or .al (AL)")],
    robot: RobotOpt = None,
    urdf: UrdfOpt = None,
    tip: TipOpt = None,
    limits: LimitsOpt = None,
    payload: PayloadOpt = None,
    lock: LockOpt = None,
    positions: Annotated[Path | None, typer.Option("--positions", help="positions file (default PROGRAM_positions.yaml beside it)")] = None,
    io: Annotated[Path | None, typer.Option("--io", help="simulated I/O file (inputs not listed read OFF)")] = None,
    scene: Annotated[Path | None, typer.Option("--scene", help="scene file (YAML, as for `motionstack plan`): check every 1 ms sample for collision with its obstacles; the scene's robot must be the run's robot, or the scene names none")] = None,
    cycles: Annotated[int, typer.Option("--cycles", help="repetitions of a BEGIN CYCLE body")] = 1,
    language: Annotated[str | None, typer.Option("--language", help="program language: " + " | ".join(f"{n} ({', '.join(lang.extensions)})" for n, lang in LANGUAGES.items()) + " (default: by the file's extension)")] = None,
    out: Annotated[Path | None, typer.Option("--out", help="write the 1 ms joint samples: .csv (streamed in chunks; deg and mm), .json, .npz, .parquet or .yaml (ROS JointTrajectory, SI)")] = None,
    events: Annotated[Path | None, typer.Option("--events", help="write the event log (JSON lines)")] = None,
    plot: Annotated[Path | None, typer.Option("--plot", help=f"write a figure (PNG/SVG/PDF; a long run is drawn from about {PLOT_POINTS:,} evenly spaced samples)")] = None,
    report: Annotated[Path | None, typer.Option("--report", help="write a self-contained HTML report (summary, event log on the program text, interactive plots, 3-D animation)")] = None,
    animate: Annotated[Path | None, typer.Option("--animate", help="write an animation of the arm (GIF; MP4 needs ffmpeg)")] = None,
    no_sim: Annotated[bool, typer.Option("--no-sim", help="skip the axis-controller simulation")] = False,
    start: Annotated[str, typer.Option("--start", help="start pose: home | a position name | j1,…,jn (rad, m; deg, mm with --deg) | first (the first destination, no first motion)")] = "home",
    deg: Annotated[bool, typer.Option("--deg", help="--start values of revolute joints in degrees")] = False,
    mm: Annotated[bool, typer.Option("--mm", help="--start values of prismatic joints in mm")] = False,
    controller: Annotated[str, typer.Option("--controller", help=f"axis controller law: {' | '.join(_CONTROLLERS)}")] = "computed_torque",
    bandwidth: Annotated[float, typer.Option("--bandwidth", help="controller bandwidth, Hz")] = 10.0,
    dynamics: Annotated[str, typer.Option("--dynamics", help=f"torque limits ({' | '.join(_DYNAMICS)}): retime (slow a motion down where its torques would exceed them; a 'retime' event says by how much) | check (fail at the first excess) | off (no torque check); without dynamics or torque limits retime acts as check")] = "retime",
    fly: Annotated[str, typer.Option("--fly", help=f"MOVEFLY between two joint moves ({' | '.join(_FLY)}): fastest (re-plan the second from the moving state where that ends earlier and holds the limits, else superpose) | superpose (the displacements add up); the 'fly' event's method says which")] = "fastest",
    max_samples: Annotated[int | None, typer.Option("--max-samples", help="sample budget (default 20,000,000 samples of 1 ms): caps every wait and motion, and the whole run unless it is streamed with --out (then only when given)")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
) -> None:
    """Run PROGRAM on a robot model: trajectories, 1 ms samples, checks, controller simulation."""
    from ..budget import DEFAULT_MAX_SAMPLES
    from ..execute import ControllerGains, ExecutionSettings, run_program_file
    from ..io import OutputSet, SampleTable, check_samples_path, companion_files, write_samples
    from ..validation import check_choice

    if not program.is_file():
        what = "is a directory" if program.is_dir() else "not found"
        raise InvalidInput(f"program file {str(program)!r} {what}")
    check_choice("--controller", controller, _CONTROLLERS)
    check_choice("--dynamics", dynamics, _DYNAMICS)
    check_choice("--fly", fly, _FLY)
    found = companion_files(program)
    pos_file = positions if positions is not None else found.positions
    io_file = io if io is not None else found.io
    # every output is checked before anything runs: against the others, the inputs, its format
    outputs = OutputSet({"--out": out, "--events": events, "--plot": plot, "--report": report, "--animate": animate},
                        inputs=[program, pos_file, io_file, limits, urdf, scene])
    out_format = check_samples_path(out) if out is not None else None
    if plot is not None:
        from ..viz import check_figure_path

        check_figure_path(plot)
    if report is not None and report.suffix.lower() not in (".html", ".htm"):
        raise InvalidInput(f"`--report` {str(report)!r} must be an .html file")
    if animate is not None and animate.suffix.lower() not in (".gif", ".mp4"):
        raise InvalidInput(f"`--animate` {str(animate)!r} must be a .gif (or .mp4 with ffmpeg) file")
    gains = ControllerGains(bandwidth=bandwidth, law=controller)  # type: ignore[arg-type]
    budget = DEFAULT_MAX_SAMPLES if max_samples is None else max_samples
    total = max_samples if max_samples is not None or out is not None else DEFAULT_MAX_SAMPLES
    settings = ExecutionSettings(simulate=not no_sim, gains=gains, max_samples=budget, max_total_samples=total,
                                 dynamics=dynamics, fly_mode=fly)  # type: ignore[arg-type]
    arm = load_robot_options(robot, urdf, tip, limits, payload=payload, lock=lock, default="puma560")
    q_start = parse_start(start, arm, deg=deg, mm=mm)
    run_scene = None
    if scene is not None:
        from ..execute import CollisionWatch, read_run_scene

        run_scene = read_run_scene(arm, scene, robot_name=robot if robot is not None or urdf is not None else "puma560",
                                   urdf=urdf, tip=tip)
        CollisionWatch(arm, run_scene)  # a scene for another robot is refused before anything runs
    with outputs as outs:  # written into staging; renamed onto the targets together at the end
        rows = _CsvRows(outs.path("--out"), arm.joint_types) if out_format == "csv" else None
        kept = _KeptSamples(points=None) if out is not None and out_format != "csv" else None
        figure = _KeptSamples() if plot is not None or report is not None or animate is not None else None
        sinks = [s for s in (rows, kept, figure) if s is not None]

        def sink(chunk: RunChunk) -> None:
            for s in sinks:
                s(chunk)

        try:
            result = run_program_file(arm, program, language=language, positions=pos_file, io=io_file, cycles=cycles,
                                      settings=settings, start=q_start, sink=sink, scene=run_scene)
        finally:
            if rows is not None:
                rows.close()
        summary = result.summary()
        if events is not None:
            outs.path("--events").write_text("".join(json.dumps(e, allow_nan=False) + "\n" for e in summary["events"]),
                                              encoding="utf-8")
        if kept is not None:
            every = kept.result(result)
            write_samples(outs.path("--out"), SampleTable.from_samples(every.samples, joint_types=arm.joint_types,
                                                                       joint_names=arm.joint_names, torque=every.torque),
                          angle_unit="deg", length_unit="mm")
        title = f"{program.name} on {arm.name}, {cycles} cycle(s)"
        shown = figure.result(result) if figure is not None else None
        if plot is not None:
            from ..viz import plot_run

            plot_run(shown, outs.path("--plot"), title=title, limits=arm.limits, joint_types=arm.joint_types)
        if report is not None:
            from ..viz import write_report

            write_report(outs.path("--report"), shown, title=title, program_text=program.read_text(encoding="utf-8"),
                         program_name=program.name, limits=arm.limits, joint_types=arm.joint_types,
                         joint_origins=arm.joint_origins)
        if animate is not None:
            from ..viz import animate as write_animation

            write_animation(shown.samples.t, shown.samples.q, arm.joint_origins, outs.path("--animate"), title=title)
    for w in result.warnings:
        typer.echo(f"motionstack: warning: {w}", err=True)
    if as_json:
        typer.echo(json.dumps(summary, allow_nan=False))
        return
    table = Table(title=f"{program.name} on {arm.name}: {len(result.cycle_times)} cycle(s), {result.duration:.3f} s")
    table.add_column("quantity")
    table.add_column("value", justify="right")
    for i, ct in enumerate(result.cycle_times):
        table.add_row(f"cycle {i + 1} time (s)", f"{ct:.3f}")
    table.add_row("motions", str(sum(1 for e in result.events if e.kind == "move_start")))
    table.add_row("fly points", str(sum(1 for e in result.events if e.kind == "fly")))
    retimed = [e for e in result.events if e.kind == "retime"]
    if retimed:
        added = sum(float(e.detail["seconds_added"]) for e in retimed)
        table.add_row("motions slowed for torque", f"{len(retimed)} (+{added:.3f} s)")
    for name, value in summary["peak_fractions"].items():
        table.add_row(f"peak joint {name} (fraction of limit)", "—" if value is None else f"{value:.3f}")
    table.add_row("binding limit", result.binding_text())
    te = result.tracking_error["max"]
    table.add_row("max tracking error (mrad)", "—" if te is None else f"{te * 1e3:.4f}")
    table.add_row("controller samples", f"{result.sample_count} @ 1 ms")
    Console().print(table)
