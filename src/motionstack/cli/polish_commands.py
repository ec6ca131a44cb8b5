"""`motionstack polish`: optimal template fitting of a section, polishing path points and motion.

``polish path`` takes the robot options of :mod:`motionstack.cli.robot_options`; its
``--out FILE`` writes the executed motion (controller samples with the TCP pose, format by
extension, :func:`motionstack.io.write_samples`) and ``--points-out FILE.csv`` the path points
``X,Y,Z,A,B,C`` (m, rad, ZYZ). Every output is checked before any work and written atomically
together; ``--json`` is strict JSON with a ``units`` object.
"""

from __future__ import annotations

import csv
from typing import TYPE_CHECKING, Annotated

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
    joint_units,
    motion_outputs,
    write_animation,
    write_motion_report,
    write_table,
)
from .parsing import DEG, parse_floats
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

# numpy and the motion modules are imported inside the functions that use them: start-up cost
# (`motionstack CMD --help` does not wait for them).

__all__ = ["polish_app"]

polish_app = new_commands(name="polish", help="Robotic polishing [ZhaChen, §7]: template fitting and path generation.",
                          no_args_is_help=True)


def _read_csv(path: str, columns: tuple[str, ...], what: str, *, allow_missing: bool = False) -> np.ndarray:
    import numpy as np

    from ..io import read_text_file

    text = read_text_file(path, what)
    rows = list(csv.reader(text.splitlines()))
    if not rows:
        raise InvalidInput(f"{what} {path!r} is empty; it needs a header row with {', '.join(columns)}")
    header = [h.strip().lower() for h in rows[0]]
    missing = [c for c in columns if c not in header]
    if missing:
        raise InvalidInput(f"{what} {path!r}: header {rows[0]} lacks column(s) {missing}")
    idx = [header.index(c) for c in columns]
    out = []
    for n, row in enumerate(rows[1:], start=2):
        if not row or (not any(cell.strip() for cell in row) and not allow_missing):
            continue                      # a blank line; "," is a missing point where allowed
        vals = []
        for i, c in zip(idx, columns, strict=True):
            cell = row[i].strip() if i < len(row) else ""
            if cell == "" and allow_missing:
                vals.append(np.nan)
                continue
            try:
                v = float(cell)
            except ValueError:
                raise InvalidInput(f"{what} {path!r} line {n}: `{c}` must be a number, got {cell!r}") from None
            if not np.isfinite(v) and not allow_missing:
                raise InvalidInput(f"{what} {path!r} line {n}: `{c}` must be finite, got {cell!r}")
            vals.append(v)
        out.append(vals)
    if not out:
        raise InvalidInput(f"{what} {path!r} has no data rows")
    return np.asarray(out, dtype=float)


@polish_app.command("fit")
def fit_command(
    section: Annotated[str, typer.Option("--section", help="template CSV (header x,y; mm)")],
    measurements: Annotated[str, typer.Option("--measurements", help="measured points CSV (x,y; mm; empty = missing)")],
    weights: Annotated[str | None, typer.Option("--weights", help="CSV with column w, one row per measurement")] = None,
    table3: Annotated[str | None, typer.Option("--table3", help="use seed Table 3 weights: convex | concave (10 points)")] = None,
    height: Annotated[str | None, typer.Option("--height", help="height point X,Y (mm), weight --height-weight")] = None,
    height_weight: Annotated[float, typer.Option("--height-weight", help="w_h")] = 10.0,
    center: Annotated[str | None, typer.Option("--center", help="rotation centre X,Y (mm); default template centroid")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object (strict JSON, units stated)")] = False,
    plot: PlotOpt = None,
) -> None:
    """Fit the section template to the measurements: measured ≈ R(rot)(template − c) + c + (dx, dy)."""
    import numpy as np

    from ..optimize import examples, fit_template

    outputs = motion_outputs(plot=plot, inputs=[section, measurements, weights])

    tpl = _read_csv(section, ("x", "y"), "section file")
    meas = _read_csv(measurements, ("x", "y"), "measurements file", allow_missing=True)
    w = None
    wh = height_weight
    if weights is not None and table3 is not None:
        raise InvalidInput("give at most one of `--weights` and `--table3`")
    if weights is not None:
        w = _read_csv(weights, ("w",), "weights file")[:, 0]
    if table3 is not None:
        if table3 not in examples.TABLE3_WEIGHTS:
            raise InvalidInput(f"`--table3` must be convex or concave, got {table3!r}")
        w = np.asarray(examples.TABLE3_WEIGHTS[table3][0])
        wh = examples.TABLE3_WEIGHTS[table3][1]
        if meas.shape[0] != w.size:
            raise InvalidInput(f"`--table3` weights ten measure points; the measurements file has {meas.shape[0]}")
    h = parse_floats("--height", height)
    c = parse_floats("--center", center)
    fit = fit_template(tpl, meas, weights=w, height=h, height_weight=wh, center=c)
    with outputs:
        if plot:
            from ..viz import plot_template_fit

            plot_template_fit(tpl, meas, fit, outputs.path("--plot"))
    payload = fit.as_dict()
    if as_json:
        typer.echo(dumps({**payload, "units": {"dx": "mm", "dy": "mm", "rotation_deg": "deg", "center": "mm",
                                               "d_sum": "mm² (w_h·h² + Σ wᵢ·dᵢ²)", "residuals": "mm (null: missing row)",
                                               "h": "mm (null: no height point)", "used": "count"}}))
        return
    table = Table(title="optimal template fit [ZhaChen, eq. 32]")
    table.add_column("quantity")
    table.add_column("value", justify="right")
    for k in ("dx", "dy", "rotation_deg", "d_sum", "used"):
        table.add_row(k, f"{payload[k]:.6g}")
    table.add_row("center", ", ".join(f"{v:.6g}" for v in fit.center))
    Console().print(table)


def _frame(option: str, text: str, mm: bool, deg: bool) -> np.ndarray:
    import numpy as np

    from ..spatial import position_to_pose

    v = parse_floats(option, text)
    if v is None or v.size != 6:
        raise InvalidInput(f"`{option}` needs six values X,Y,Z,A,B,C (ZYZ), got {0 if v is None else v.size}")
    v = v * np.array([1e-3 if mm else 1.0] * 3 + [DEG if deg else 1.0] * 3)
    return position_to_pose(v)


@polish_app.command("path")
def path_command(
    part_frame: Annotated[str, typer.Option("--part-frame", help="part frame D in the end-effector frame, X,Y,Z,A,B,C")],
    tool_frame: Annotated[str, typer.Option("--tool-frame", help="tool frame C in the world, X,Y,Z,A,B,C")],
    points: Annotated[str, typer.Option("--points", help="CSV of polishing points in the part frame: x,y,z[,nx,ny,nz,tx,ty,tz]")],
    robot: RobotOpt = None,
    urdf: UrdfOpt = None,
    tip: TipOpt = None,
    limits: LimitsOpt = None,
    payload: PayloadOpt = None,
    lock: LockOpt = None,
    feed: Annotated[float, typer.Option("--feed", help="feed along the path, m/s (mm/s with --mm)")] = 0.05,
    mm: Annotated[bool, typer.Option("--mm", help="lengths in mm (also --out)")] = False,
    deg: Annotated[bool, typer.Option("--deg", help="angles in degrees (also --out)")] = False,
    out: OutOpt = None,
    points_out: Annotated[str | None, typer.Option("--points-out", help="write the path points X,Y,Z,A,B,C (m, rad, ZYZ) to CSV", show_default=False)] = None,
    execute: Annotated[bool, typer.Option("--execute/--no-execute", help="run the spline motion on the robot")] = True,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object (strict JSON, units stated)")] = False,
    plot: PlotOpt = None,
    report: ReportOpt = None,
    animate: AnimateOpt = None,
    animate_frames: AnimateFramesOpt = 120,
) -> None:
    """Robot coordinates of the polishing points (frame inversion) and the cubic-spline motion through them.

    The robot that holds the part: --robot NAME or --urdf FILE [--tip LINK] (--limits FILE).
    """
    import numpy as np

    from ..execute import follow
    from ..optimize import part_frames, polishing_points, polishing_trajectory

    shows = [o for o, p in (("--out", out), ("--plot", plot), ("--report", report), ("--animate", animate)) if p]
    if not execute and shows:
        raise InvalidInput(f"`{shows[0]}` shows the executed motion: drop `--no-execute`")
    outputs = motion_outputs(out=out, plot=plot, report=report, animate=animate, animate_frames=animate_frames,
                             more={"--points-out": points_out}, inputs=[points, urdf, limits])
    arm = load_robot_options(robot, urdf, tip, limits, payload=payload, lock=lock)
    T_ee_D = _frame("--part-frame", part_frame, mm, deg)
    T_w_C = _frame("--tool-frame", tool_frame, mm, deg)
    header = _read_text_header(points)
    cols = ("x", "y", "z", "nx", "ny", "nz", "tx", "ty", "tz") if {"nx", "tx"} <= set(header) else ("x", "y", "z")
    data = _read_csv(points, cols, "points file")
    scale = 1e-3 if mm else 1.0
    p = data[:, :3] * scale
    if data.shape[1] == 9:
        local = part_frames(p, data[:, 3:6], data[:, 6:9])
    else:
        local = np.tile(np.eye(4), (p.shape[0], 1, 1))
        local[:, :3, 3] = p
    T_ee_part = T_ee_D[None] @ local          # each polishing point's frame in the end-effector frame
    xyzabc = polishing_points(T_w_C, T_ee_part)
    payload: dict[str, object] = {"points": [[float(v) for v in row] for row in xyzabc]}
    res = None
    if execute and xyzabc.shape[0] >= 2:
        traj = polishing_trajectory(T_w_C, T_ee_part, feed=feed * scale)
        res = follow(arm, traj, q0=None if arm.closed_form is not None else arm.home)
        fractions = {q: float(np.max(v)) for q, v in res.report.peak_fractions().items()
                     if q in ("velocity", "acceleration")}
        payload.update(duration=res.duration, max_path_deviation=res.max_path_deviation, peak_fractions=fractions,
                       warnings=list(res.warnings))
    elif shows:
        raise InvalidInput(f"`{shows[0]}`: {xyzabc.shape[0]} polishing point(s) make no motion — give at least 2")
    with outputs:
        if points_out:
            lines = ["X,Y,Z,A,B,C"] + [",".join(f"{v:.9g}" for v in row) for row in xyzabc]
            outputs.path("--points-out").write_text("\n".join(lines) + "\n", encoding="utf-8")
        if out is not None:
            write_table(outputs.path("--out"), res.samples, joint_types=arm.joint_types, joint_names=arm.joint_names,
                        deg=deg, mm=mm, tcp=arm.fk(res.samples.q))
        if plot is not None:
            from ..viz import plot_motion_profile

            plot_motion_profile(res.samples, outputs.path("--plot"), joint_types=arm.joint_types,
                                units=joint_units(arm.joint_types, deg=deg, mm=mm), limits=arm.limits,
                                title=f"{arm.name}: polishing path, {res.duration:.3g} s")
        title = f"{arm.name}: polishing path through {xyzabc.shape[0]} points, {res.duration:.3g} s" if res else ""
        if report is not None:
            write_motion_report(outputs.path("--report"), res.samples, title=title, robot=arm, limits=arm.limits,
                                units=joint_units(arm.joint_types, deg=deg, mm=mm), peak_fractions=fractions,
                                warnings=res.warnings, max_frames=animate_frames,
                                summary={"max path deviation": f"{res.max_path_deviation * 1e3:.4g} mm"})
        if animate is not None:
            write_animation(outputs.path("--animate"), res.samples, arm, title=title, max_frames=animate_frames)
    payload["units"] = {"points": "X, Y, Z m; A, B, C rad (ZYZ)", "duration": "s", "max_path_deviation": "m",
                       "peak_fractions": "largest fraction of the joint limit over the joints"}
    if as_json:
        typer.echo(dumps(payload))
        return
    table = Table(title=f"polishing path for {arm.name} (X, Y, Z m; A, B, C deg, ZYZ)")
    for c in ("X", "Y", "Z", "A", "B", "C"):
        table.add_column(c, justify="right")
    for row in xyzabc:
        table.add_row(*(f"{v:.5g}" for v in row[:3]), *(f"{np.degrees(v):.4g}" for v in row[3:]))
    Console().print(table)
    if "duration" in payload:
        typer.echo(f"spline motion: {payload['duration']:.4g} s, max path deviation {payload['max_path_deviation']:.3g} m")


def _read_text_header(path: str) -> list[str]:
    from ..io import read_text_file

    first = read_text_file(path, "points file").splitlines()[:1]
    return [h.strip().lower() for h in first[0].split(",")] if first else []
