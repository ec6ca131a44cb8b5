"""`motionstack profile` (one joint) and `motionstack ptp` (several joints, synchronised).

Both write their motion with ``--out FILE`` (1 ms samples, format by extension) and a figure
with ``--plot``, both checked before any work (:mod:`motionstack.cli.motion_outputs`).
``ptp`` optionally takes a robot (``--robot | --urdf FILE [--tip LINK]``) or a limits
file (``--limits FILE``): its joint types give the units (revolute: rad, deg with
``--deg``; prismatic: m, mm with ``--mm``) and its limits time the move, each of
``--vmax``/``--amax``/``--jmax`` replacing one field.
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer
from rich.console import Console
from rich.table import Table

from ..errors import InvalidInput, LimitWarning
from ..timing import POINT_TO_POINT_SYNC, PointToPointSync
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
    sample_every,
    write_animation,
    write_motion_report,
    write_table,
)
from .parsing import DEG, parse_floats, per_joint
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

    from ..joint import PointToPoint
    from ..limits import JointLimits
    from ..robot import Robot

# numpy and the motion modules (joint, limits) are imported inside the functions that use them:
# start-up cost (`motionstack CMD --help` does not wait for them).

__all__ = ["profile", "ptp"]

commands = new_commands()

_ORDERS = ("velocity", "acceleration", "jerk")
_SUFFIX = {"velocity": "/s", "acceleration": "/s²", "jerk": "/s³"}


def _limits(dof: int, vmax: np.ndarray | None, amax: np.ndarray | None, jmax: np.ndarray | None,
            factor: float | np.ndarray, base: JointLimits | None = None) -> JointLimits | None:
    """The limits of the move: ``base`` (a robot's or a file's) with each given option replacing its field."""
    from ..limits import JointLimits

    if base is None:
        if vmax is None and amax is None and jmax is None:
            return None
        if vmax is None or amax is None:
            raise InvalidInput("give both `--vmax` and `--amax` (and optionally `--jmax`), or `--duration`")
    b = None if base is None else (base.broadcast(dof) if base.dof == 1 and dof > 1 else base)

    options = {"velocity": per_joint("--vmax", vmax, dof, factor), "acceleration": per_joint("--amax", amax, dof, factor),
               "jerk": per_joint("--jmax", jmax, dof, factor)}
    given = {name: value for name, value in options.items() if value is not None}
    # the base's fields as given (signed velocity/acceleration bounds kept unless an option replaces them)
    return JointLimits(**given) if b is None else b.updated(**given)


def _run(law: str, q0: np.ndarray, q1: np.ndarray, v0: np.ndarray | None, v1: np.ndarray | None,
         a0: np.ndarray | None, a1: np.ndarray | None, duration: float | None, lim: JointLimits | None,
         factor: float | np.ndarray, sync: PointToPointSync = "phase") -> PointToPoint:
    from ..joint import point_to_point

    def scaled(x: np.ndarray | None) -> np.ndarray | None:
        return None if x is None else x * factor

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", LimitWarning)
        traj = point_to_point(
            q0 * factor, q1 * factor, limits=lim, duration=duration, law=law,
            v0=scaled(v0), v1=scaled(v1), a0=scaled(a0), a1=scaled(a1), sync=sync,
        )
    for w in caught:
        typer.echo(f"motionstack: warning: {w.message}", err=True)
    return traj


def _plot(traj: PointToPoint, path: Path, units: list[str], title: str, labels: list[str] | None = None) -> None:
    import numpy as np

    from ..viz import plot_motion_profile

    t = np.linspace(0.0, traj.duration, 1001)
    plot_motion_profile(traj.sample(t), path, title=title, units=units, limits=traj.limits, joint_labels=labels)


def _floats(option: str, text: str | None, *, size: int | None = None) -> np.ndarray | None:
    arr = parse_floats(option, text)
    if arr is not None and size is not None and arr.size != size:
        raise InvalidInput(f"`{option}` needs {size} value(s), got {arr.size}")
    return arr


def _scale(units: list[str]) -> np.ndarray:
    """Factor SI → display unit per joint."""
    import numpy as np

    return np.array([{"deg": 1.0 / DEG, "mm": 1e3}.get(u, 1.0) for u in units])


def _peak_units(units: list[str]) -> dict[str, list[str]]:
    return {n: [u + _SUFFIX[n] for u in units] for n in _ORDERS}


def _binding(traj: PointToPoint, duration: float | None) -> tuple[str, int | None]:
    """What set the duration, in the user's words: the limit's quantity and its joint (from 1,
    ``None`` for no single joint) — or ``"duration"`` (given by --duration) or ``"none"`` (no motion)."""
    b = traj.binding
    if b is None:
        return ("duration" if duration is not None else "none"), None
    return b.quantity, b.joint


@commands.command()
def profile(
    law: Annotated[str, typer.Argument(help="cubic | quintic | septic | harmonic | cycloidal | trapezoidal | double_s")],
    q0: Annotated[float, typer.Option("--q0", help="start position, rad (deg with --deg)")],
    q1: Annotated[float, typer.Option("--q1", help="end position, rad (deg with --deg)")],
    v0: Annotated[float | None, typer.Option("--v0", help="start velocity")] = None,
    v1: Annotated[float | None, typer.Option("--v1", help="end velocity")] = None,
    a0: Annotated[float | None, typer.Option("--a0", help="start acceleration (quintic)")] = None,
    a1: Annotated[float | None, typer.Option("--a1", help="end acceleration (quintic)")] = None,
    duration: Annotated[float | None, typer.Option("--duration", help="duration, s")] = None,
    vmax: Annotated[float | None, typer.Option("--vmax", help="velocity limit")] = None,
    amax: Annotated[float | None, typer.Option("--amax", help="acceleration limit")] = None,
    jmax: Annotated[float | None, typer.Option("--jmax", help="jerk limit")] = None,
    deg: Annotated[bool, typer.Option("--deg", help="positions and limits in degrees (also --out)")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object (strict JSON, units stated)")] = False,
    plot: PlotOpt = None,
    out: OutOpt = None,
) -> None:
    """One joint: time a point-to-point law by a duration or as fast as the limits allow.

    --out writes the 1 ms samples (t, q, q̇, q̈) in the format of its extension.
    """
    import numpy as np

    outputs = motion_outputs(out=out, plot=plot)

    def arr(x: float | None) -> np.ndarray | None:
        return None if x is None else np.array([x], dtype=float)

    f = DEG if deg else 1.0
    lim = _limits(1, arr(vmax), arr(amax), arr(jmax), f)
    traj = _run(law, arr(q0), arr(q1), arr(v0), arr(v1), arr(a0), arr(a1), duration, lim, f)
    u = "deg" if deg else "rad"
    unit = 1.0 / f
    peak = {n: float(traj.peak[n][0] * unit) for n in _ORDERS}
    with outputs:
        if out is not None:
            write_table(outputs.path("--out"), sample_every(traj), deg=deg)
        if plot is not None:
            _plot(traj, outputs.path("--plot"), [u], f"{law}: {q0:g} → {q1:g} {u} in {traj.duration:.3g} s")
    binding, _ = _binding(traj, duration)
    if as_json:
        typer.echo(dumps({"law": law, "duration": traj.duration, "binding": binding, "peak": peak,
                          "units": {"duration": "s", "peak": {n: u + _SUFFIX[n] for n in _ORDERS}}}))
        return
    table = Table(title=f"{law} profile {q0:g} → {q1:g} {u}")
    table.add_column("quantity")
    table.add_column("value", justify="right")
    table.add_row("duration (s)", f"{traj.duration:.6g}")
    table.add_row("binding", binding)
    for n in _ORDERS:
        table.add_row(f"peak {n} ({u}{_SUFFIX[n]})", f"{peak[n]:.6g}")
    Console().print(table)


def _ptp_robot(robot: str | None, urdf: Path | None, tip: str | None, limits: Path | None, payload: str | None,
               lock: str | None, dof: int) -> tuple[Robot | None, JointLimits | None]:
    """The robot (or only a limits file) of ``ptp``; ``(None, None)`` without either."""
    if robot is not None or urdf is not None:
        arm = load_robot_options(robot, urdf, tip, limits, payload=payload, lock=lock)
        if arm.dof != dof:
            raise InvalidInput(f"`--q0` has {dof} value(s), {arm.name} has {arm.dof} joints (give j1,…,j{arm.dof})")
        return arm, arm.limits
    if tip is not None:
        load_robot_options(robot, urdf, tip, None)  # the one-line error: --tip needs --urdf
    if payload is not None:
        raise InvalidInput("`--payload` is carried by a robot: give it with `--robot NAME` or `--urdf FILE`")
    if lock is not None:
        raise InvalidInput("`--lock` holds joints of a URDF off the arm's chain: give it with `--urdf FILE`")
    if limits is not None:
        from ..io import load_limits

        return None, load_limits(limits, dof)
    return None, None


def _ratio(peak: np.ndarray, limit: Any) -> list[float | None]:
    import numpy as np

    if limit is None:
        return [None] * peak.size
    return [round(float(v), 9) for v in peak / np.broadcast_to(np.asarray(limit, dtype=float), peak.shape)]


@commands.command()
def ptp(
    q0: Annotated[str, typer.Option("--q0", help="start, comma-separated per joint (rad, m; deg/mm with --deg/--mm)")],
    q1: Annotated[str, typer.Option("--q1", help="goal, comma-separated per joint")],
    law: Annotated[str | None, typer.Option("--law", help="cubic | quintic | septic | harmonic | cycloidal | trapezoidal | double_s (default: double_s, trapezoidal when the limits give no jerk)", show_default=False)] = None,
    vmax: Annotated[str | None, typer.Option("--vmax", help="velocity limit(s): one value or one per joint (default: the robot's or --limits)")] = None,
    amax: Annotated[str | None, typer.Option("--amax", help="acceleration limit(s)")] = None,
    jmax: Annotated[str | None, typer.Option("--jmax", help="jerk limit(s)")] = None,
    duration: Annotated[float | None, typer.Option("--duration", help="duration, s")] = None,
    sync: Annotated[str, typer.Option("--sync", help=" | ".join(POINT_TO_POINT_SYNC))] = "phase",
    robot: RobotOpt = None,
    urdf: UrdfOpt = None,
    tip: TipOpt = None,
    limits: LimitsOpt = None,
    payload: PayloadOpt = None,
    lock: LockOpt = None,
    deg: Annotated[bool, typer.Option("--deg", help="revolute positions and limits in degrees (in and out)")] = False,
    mm: Annotated[bool, typer.Option("--mm", help="prismatic positions and limits in mm (in and out)")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object (strict JSON, units stated, joints from 1)")] = False,
    plot: PlotOpt = None,
    out: OutOpt = None,
    report: ReportOpt = None,
    animate: AnimateOpt = None,
    animate_frames: AnimateFramesOpt = 120,
) -> None:
    """Several joints: start and stop together; the slowest joint sets the duration.

    Limits: --vmax and --amax (and --jmax), or the robot's (--robot NAME | --urdf FILE [--tip LINK]),
    or a --limits FILE; the options replace the robot's or the file's fields one by one.
    --out writes the 1 ms samples in the format of its extension; --report the HTML report
    (with the 3-D stick model when a robot is given), --animate the robot's stick model.
    """
    if animate is not None and robot is None and urdf is None:
        raise InvalidInput("`--animate` draws the robot: give `--robot NAME` or `--urdf FILE`")
    from ..validation import check_choice

    check_choice("--sync", sync, POINT_TO_POINT_SYNC)
    outputs = motion_outputs(out=out, plot=plot, report=report, animate=animate, animate_frames=animate_frames,
                             inputs=[urdf, limits])
    start = _floats("--q0", q0)
    goal = _floats("--q1", q1, size=start.size)
    dof = start.size
    arm, base = _ptp_robot(robot, urdf, tip, limits, payload, lock, dof)
    types = list(arm.joint_types) if arm is not None else ["revolute"] * dof
    units = joint_units(types, deg=deg, mm=mm)
    shown = _scale(units)
    factor = 1.0 / shown
    lim = _limits(dof, _floats("--vmax", vmax), _floats("--amax", amax), _floats("--jmax", jmax), factor, base)
    if law is None:
        law = "trapezoidal" if lim is not None and lim.jerk is None else "double_s"
    traj = _run(law, start, goal, None, None, None, None, duration, lim, factor, sync)
    peaks = {n: (traj.peak[n] * shown).tolist() for n in _ORDERS}
    names = list(arm.joint_names) if arm is not None else [f"joint{j + 1}" for j in range(dof)]
    binding, binding_joint = _binding(traj, duration)
    used = traj.limits
    ratio = {n: _ratio(traj.peak[n], None if used is None else getattr(used, n)) for n in _ORDERS}
    who = f"{arm.name}: " if arm is not None else ""
    title = f"{who}{law} point-to-point in {traj.duration:.3g} s, {traj.sync} synchronised"
    smp = sample_every(traj) if (out or report or animate) else None
    with outputs:
        if out is not None:
            write_table(outputs.path("--out"), smp, joint_types=types, joint_names=names, deg=deg, mm=mm,
                        tcp=None if arm is None else arm.fk(smp.q))
        if plot is not None:
            _plot(traj, outputs.path("--plot"), units, title)
        if report is not None:
            worst = {n: max((r for r in ratio[n] if r is not None), default=None) for n in _ORDERS}
            write_motion_report(outputs.path("--report"), smp, title=title, robot=arm, limits=used, joint_types=types,
                                units=units, joint_labels=names, peak_fractions=worst, max_frames=animate_frames,
                                summary={"binding": binding + (f" of joint {binding_joint}" if binding_joint else "")})
        if animate is not None:
            write_animation(outputs.path("--animate"), smp, arm, title=title, max_frames=animate_frames)
    if as_json:
        typer.echo(dumps({
            "law": law, "robot": None if arm is None else arm.name, "duration": traj.duration,
            "binding": binding, "binding_joint": binding_joint, "sync": traj.sync,
            "peak": peaks, "peak_fractions": ratio,
            "joints": [{"joint": j + 1, "name": names[j], "unit": units[j], "q0": float(start[j]), "q1": float(goal[j])}
                       for j in range(dof)],
            "units": {"duration": "s", "peak": _peak_units(units), "peak_fractions": "fraction of the joint's limit "
                      "(null: no limit)", "binding_joint": "joint number from 1 (null: no single joint)",
                      "joints": "q0/q1 in each joint's unit"},
        }))
        return
    table = Table(title=f"{law}: {traj.duration:.6g} s, bound by {binding}"
                  + (f" of joint {binding_joint}" if binding_joint is not None else "")
                  + f", {traj.sync} synchronised")
    for col in ("joint", "unit", "q0", "q1", "peak vel (/s)", "peak acc (/s²)", "peak jerk (/s³)"):
        table.add_column(col, justify="right")
    for j in range(dof):
        table.add_row(str(j + 1), units[j], f"{start[j]:.6g}", f"{goal[j]:.6g}",
                      *(f"{peaks[n][j]:.6g}" for n in _ORDERS))
    Console().print(table)
