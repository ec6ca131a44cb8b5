"""`motionstack retime`: the time-optimal timing of a waypoint path on a robot.

The waypoints (CSV: rows = waypoints, columns = joints in rad; an optional ``s`` column
gives their path parameter, else ``s = 0 … 1`` evenly) are joined by a not-a-knot cubic
spline ``q(s)`` and retimed by :func:`motionstack.dynamics.time_optimal` under the
robot's (or the given) velocity, acceleration, jerk and torque limits.

The robot options are those of :mod:`motionstack.cli.robot_options` (``--robot`` |
``--urdf FILE [--tip LINK]``, ``--limits FILE``); ``--vmax``/``--amax``/``--jmax`` then
replace one field each. ``--out`` writes the 1 ms samples in the format of its extension,
``--report`` the HTML report (with torques against their limits where the robot has
dynamics) and ``--animate`` the stick model (:mod:`motionstack.cli.motion_outputs`).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer
from rich.console import Console
from rich.table import Table

from ..errors import InvalidInput
from .app import commands as new_commands
from .motion_outputs import (
    AnimateFramesOpt,
    AnimateOpt,
    OutOpt,
    PlotOpt,
    ReportOpt,
    dumps,
    motion_outputs,
    sample_every,
    write_animation,
    write_motion_report,
    write_table,
)
from .parsing import parse_floats, per_joint
from .robot_options import (
    LimitsOpt,
    LockOpt,
    PayloadOpt,
    RobotOpt,
    TipOpt,
    UrdfOpt,
    load_robot_options,
)

if TYPE_CHECKING:
    import numpy as np

    from ..dynamics import TimeOptimalResult
    from ..limits import JointLimits
    from ..robot import Robot

# numpy, scipy and the motion modules (dynamics, robot, io) are imported inside the functions
# that use them: start-up cost (`motionstack CMD --help` does not wait for them).

__all__ = ["retime_command"]

commands = new_commands()


def _read_waypoints(path: Path) -> tuple[np.ndarray, np.ndarray | None]:
    import numpy as np

    from ..io import display_path, read_text_file
    from ..quoting import short_repr

    text = read_text_file(path, "`--waypoints` file")  # missing, a directory, too large, not UTF-8
    shown = display_path(path, limit=60)
    lines = [ln.strip() for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    header = None
    if lines:
        try:
            [float(c) for c in lines[0].split(",")]
        except ValueError:
            header = [c.strip().lower() for c in lines[0].split(",")]
            lines = lines[1:]
    rows = []
    for i, line in enumerate(lines):
        try:
            rows.append([float(c) for c in line.split(",")])
        except ValueError:
            raise InvalidInput(f"`--waypoints`: {shown} row {i + 1} is not numeric: {short_repr(line, limit=80)}") from None
    if len(rows) < 2:
        raise InvalidInput(f"`--waypoints`: {shown} needs at least 2 waypoint rows, got {len(rows)}")
    if len({len(r) for r in rows}) > 1:
        raise InvalidInput(f"`--waypoints`: {shown} rows have different numbers of columns")
    data = np.array(rows, dtype=float)
    if not np.all(np.isfinite(data)):
        raise InvalidInput(f"`--waypoints`: {shown} holds a non-finite value")
    if header is not None and header[0] == "s":
        return data[:, 1:], data[:, 0]
    return data, None


def _limits(robot: Robot, vmax: str | None, amax: str | None, jmax: str | None, torque_scale: float) -> JointLimits:
    import numpy as np

    from ..limits import JointLimits

    dof = robot.dof
    base = robot.limits.broadcast(dof) if robot.limits.dof in (1, dof) else robot.limits
    v = per_joint("--vmax", parse_floats("--vmax", vmax), dof)
    a = per_joint("--amax", parse_floats("--amax", amax), dof)
    j = per_joint("--jmax", parse_floats("--jmax", jmax), dof)
    if not (np.isfinite(torque_scale) and torque_scale >= 0.0):
        raise InvalidInput(f"`--torque-scale` must be finite and ≥ 0 (0 disables torque limits), got {torque_scale!r}")
    torque = None
    if torque_scale > 0.0 and base.torque is not None and robot.has_dynamics:
        torque = np.asarray(base.torque) * torque_scale
    return JointLimits(velocity=v if v is not None else base.velocity,
                       acceleration=a if a is not None else base.acceleration,
                       jerk=j if j is not None else base.jerk, torque=torque)


def _segments(res: TimeOptimalResult) -> list[dict[str, Any]]:
    """Runs of grid intervals with the same binding limit: ``[{binding, joint, quantity, fraction, s_from, s_to}]``.

    Runs of the same label (a constraint with several path forms, e.g. a torque–speed
    curve) are joined; joints count from 1.
    """
    out: list[dict[str, Any]] = []
    for span in res.binding_spans:
        b = span.binding
        if out and out[-1]["binding"] == b.label:
            out[-1]["s_to"] = span.s1
            out[-1]["fraction"] = max(out[-1]["fraction"], b.fraction)
        else:
            out.append({"binding": b.label, "quantity": b.quantity, "joint": b.joint, "fraction": b.fraction,
                        "s_from": span.s0, "s_to": span.s1})
    return out


@commands.command("retime")
def retime_command(
    waypoints: Annotated[Path, typer.Option("--waypoints", help="CSV of joint waypoints (rad, m), rows = waypoints; optional 's' column")],
    robot_name: RobotOpt = None,
    urdf: UrdfOpt = None,
    tip: TipOpt = None,
    limits_file: LimitsOpt = None,
    payload: PayloadOpt = None,
    lock: LockOpt = None,
    vmax: Annotated[str | None, typer.Option("--vmax", help="velocity limit(s), rad/s: one or one per joint (default: the robot's)")] = None,
    amax: Annotated[str | None, typer.Option("--amax", help="acceleration limit(s), rad/s²")] = None,
    jmax: Annotated[str | None, typer.Option("--jmax", help="jerk limit(s), rad/s³")] = None,
    torque_scale: Annotated[float, typer.Option("--torque-scale", help="fraction of the robot's torque limits (0: ignore torques)")] = 1.0,
    grid: Annotated[int, typer.Option("--grid", help="grid intervals along s")] = 1000,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object (strict JSON, units stated)")] = False,
    plot: PlotOpt = None,
    out: OutOpt = None,
    report: ReportOpt = None,
    animate: AnimateOpt = None,
    animate_frames: AnimateFramesOpt = 120,
) -> None:
    """Time-optimal timing of a waypoint path (TOPP-RA, verified at every 1 ms sample).

    The robot: --robot NAME or --urdf FILE [--tip LINK], optionally --limits FILE.
    """
    import numpy as np
    from scipy.interpolate import CubicSpline

    from ..dynamics import speed_limit_curves, time_optimal

    outputs = motion_outputs(out=out, plot=plot, report=report, animate=animate, animate_frames=animate_frames,
                             inputs=[waypoints, urdf, limits_file])
    robot = load_robot_options(robot_name, urdf, tip, limits_file, payload=payload, lock=lock)
    q, s_knots = _read_waypoints(waypoints)
    if q.shape[1] != robot.dof:
        raise InvalidInput(f"`--waypoints` has {q.shape[1]} columns, {robot.name} has {robot.dof} joints")
    s = np.linspace(0.0, 1.0, q.shape[0]) if s_knots is None else s_knots
    if np.any(np.diff(s) <= 0):
        raise InvalidInput("`--waypoints`: the 's' column must increase strictly")
    path = CubicSpline(s, q) if q.shape[0] > 2 else CubicSpline(s, q, bc_type="natural")
    limits = _limits(robot, vmax, amax, jmax, torque_scale)
    dynamics = robot if robot.has_dynamics else None
    res = time_optimal(path, limits, robot=dynamics, grid=grid)
    smp = sample_every(res.trajectory, what="the retimed path")
    t = smp.t
    peaks = {name: [float(x) for x in p] for name, p in res.report.peak_fractions().items()}
    segs = _segments(res)
    torque = robot.inverse_dynamics(smp.q, smp.qd, smp.qdd) if dynamics is not None else None
    title = f"{robot.name}: {q.shape[0]} waypoints retimed to {res.duration:.4g} s"
    with outputs:
        if out is not None:
            write_table(outputs.path("--out"), smp, joint_types=robot.joint_types, joint_names=robot.joint_names,
                        tcp=robot.fk(smp.q))
        if plot is not None:
            from ..viz import save_retime_figure

            fraction = None if limits.torque is None or torque is None else torque / limits.torque
            save_retime_figure(outputs.path("--plot"), res.s, res.sd, speed_limit_curves(res, limits, robot=dynamics),
                               t=t, torque_fraction=fraction, title=f"{robot.name}: {res.duration:.4g} s")
        if report is not None:
            worst = {name: max(p) for name, p in peaks.items()}
            write_motion_report(outputs.path("--report"), smp, title=title, robot=robot, limits=limits,
                                peak_fractions=worst, torque=torque, max_frames=animate_frames,
                                summary={"grid intervals": grid, "repairs": res.repairs,
                                         "optimality gap": f"{res.optimality_gap:.3g}",
                                         "binding": ", ".join(f"{g['binding']} on s ∈ [{g['s_from']:.3g}, {g['s_to']:.3g}]"
                                                              for g in segs)})
        if animate is not None:
            write_animation(outputs.path("--animate"), smp, robot, title=title, max_frames=animate_frames)
    written = len(t) if out is not None else 0
    if as_json:
        typer.echo(dumps({"robot": robot.name, "duration": res.duration, "grid": grid, "repairs": res.repairs,
                          "optimality_gap": res.optimality_gap, "peak_fractions": peaks, "binding": segs,
                          "samples_written": written,
                          "units": {"duration": "s", "optimality_gap": "fraction of the lower bound on the duration",
                                    "peak_fractions": "per joint (joint 1 first), fraction of its limit",
                                    "binding": "s_from, s_to: path parameter of the waypoint spline (waypoints at "
                                               "0 … 1 or their 's' column); joint from 1 (null for the tool); "
                                               "fraction: largest fraction of the limit on the run",
                                    "samples_written": "1 ms samples"}}))
        return
    console = Console()
    console.print(f"{robot.name}: duration {res.duration:.6g} s on a grid of {grid} (repairs {res.repairs})")
    table = Table("binding constraint", "s from", "s to")
    for seg in segs:
        table.add_row(seg["binding"], f"{seg['s_from']:.4g}", f"{seg['s_to']:.4g}")
    console.print(table)
    for name, p in peaks.items():
        console.print(f"peak {name} / limit: " + ", ".join(f"{x:.4f}" for x in p))
    for option, path_ in (("samples at 1000 Hz", out), ("figure", plot), ("report", report), ("animation", animate)):
        if path_ is not None:
            console.print(f"wrote {written} {option} to {path_}" if option.startswith("samples") else f"wrote {option} {path_}")
