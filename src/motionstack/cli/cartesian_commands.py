"""`motionstack move`: a Cartesian line or arc, inverted on a robot at 10 ms, micro-interpolated.

The robot options (``--robot``, ``--urdf``, ``--tip``, ``--limits``) are those of
:mod:`motionstack.cli.robot_options`. ``--out`` writes the controller samples with the TCP
pose in the format of its extension (:func:`motionstack.io.write_samples`); ``--out`` and
``--plot`` are checked before any work and written together (:class:`motionstack.io.OutputSet`). ``--report FILE.html`` writes the self-contained report
(plotly inline, the 3-D stick model of ``Robot.joint_origins``) and ``--animate FILE.gif`` the
arm following the move (:mod:`motionstack.cli.motion_outputs`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated

import typer
from rich.console import Console
from rich.table import Table

from ..cartesian import ORIENTATION_METHODS
from ..errors import InvalidInput
from .app import commands as new_commands
from .motion_outputs import (
    AnimateFramesOpt,
    AnimateOpt,
    ReportOpt,
    dumps,
    joint_units,
    motion_outputs,
    write_animation,
    write_motion_report,
)
from .parsing import DEG, parse_floats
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

# numpy and the motion modules are imported inside the functions that use them: start-up cost
# (`motionstack CMD --help` does not wait for them).

__all__ = ["move"]

commands = new_commands()

_QUANTITIES = ("velocity", "acceleration")  # the joint limits a Cartesian motion is slowed down for


def _position(option: str, text: str | None, mm: bool, deg: bool) -> np.ndarray | None:
    arr = parse_floats(option, text)
    if arr is None:
        return None
    if arr.size != 6:
        raise InvalidInput(f"`{option}` needs six values x,y,z,A,B,C (ZYZ Euler angles), got {arr.size}")
    out = arr.copy()
    out[:3] *= 1e-3 if mm else 1.0
    out[3:] *= DEG if deg else 1.0
    return out


def _joint_report(arm, samples, report, *, deg: bool, mm: bool) -> list[dict[str, object]]:
    """Per joint (numbered from 1): name, unit, start and end value, peak velocity/acceleration
    as a fraction of its limit — exact peaks of the 1 ms spline, as the summary's."""
    import numpy as np

    rev = np.array([t == "revolute" for t in arm.joint_types])
    scale = np.where(rev, 1.0 / DEG if deg else 1.0, 1e3 if mm else 1.0)
    fractions = report.peak_fractions()

    def fraction(name: str, j: int) -> float | None:
        peak = fractions.get(name)
        return None if peak is None else round(float(peak[j]), 6)

    return [{"joint": j + 1, "name": arm.joint_names[j],
             "unit": ("deg" if deg else "rad") if rev[j] else ("mm" if mm else "m"),
             "start": round(float(samples.q[0, j] * scale[j]), 9), "end": round(float(samples.q[-1, j] * scale[j]), 9),
             "peak_fractions": {name: fraction(name, j) for name in _QUANTITIES}} for j in range(arm.dof)]


def _binding(report, arm) -> dict[str, object] | None:
    """The binding joint limit: quantity, joint (from 1) and its name, fraction."""
    b = report.binding
    if b is None:
        return None
    name = arm.joint_names[b.joint - 1] if b.joint is not None else None
    return {"quantity": b.quantity, "joint": b.joint, "joint_name": name, "fraction": b.fraction}


def _largest_fractions(report) -> dict[str, float | None]:
    """The largest fraction of its limit over the joints, per quantity (``None``: no limit)."""
    import numpy as np

    fractions = report.peak_fractions()
    return {name: (float(np.max(fractions[name])) if name in fractions else None) for name in _QUANTITIES}


@commands.command()
def move(
    start: Annotated[str, typer.Option("--from", help="start pose x,y,z,A,B,C")],
    goal: Annotated[str, typer.Option("--to", help="goal pose x,y,z,A,B,C")],
    robot: RobotOpt = None,
    urdf: UrdfOpt = None,
    tip: TipOpt = None,
    limits: LimitsOpt = None,
    payload: PayloadOpt = None,
    lock: LockOpt = None,
    via: Annotated[str | None, typer.Option("--via", help="via pose (arc with --circular, else an over-flown corner)")] = None,
    circular: Annotated[bool, typer.Option("--circular", help="move on the arc through --via")] = False,
    speed: Annotated[float | None, typer.Option("--speed", help="linear speed limit, m/s (mm/s with --mm); default $LIN_SPD of `run`, 0.5 m/s")] = None,
    accel: Annotated[float | None, typer.Option("--accel", help="linear acceleration limit, m/s² (mm/s² with --mm); default 2 m/s² as in `run`")] = None,
    jerk: Annotated[float | None, typer.Option("--jerk", help="linear jerk limit (double-S timing)")] = None,
    angular_speed: Annotated[float | None, typer.Option("--angular-speed", help="rad/s (deg/s with --deg); default π rad/s")] = None,
    angular_accel: Annotated[float | None, typer.Option("--angular-accel", help="rad/s² (deg/s² with --deg); default 4π rad/s²")] = None,
    blend: Annotated[float | None, typer.Option("--blend", help="over-fly distance at a linear via (default ¼ of the shorter segment)")] = None,
    orientation: Annotated[str, typer.Option("--orientation", help=" | ".join(ORIENTATION_METHODS))] = "slerp",
    period: Annotated[float, typer.Option("--period", help="generator period, s")] = 0.01,
    micro_period: Annotated[float, typer.Option("--micro-period", help="controller period, s")] = 0.001,
    config: Annotated[str | None, typer.Option("--config", help="configuration flags, e.g. 'S E W'")] = None,
    joints: Annotated[str | None, typer.Option("--start", help="joints before the move, j1,…,jn (rad, m; deg/mm with --deg/--mm): keeps their IK branch and seeds numeric IK; default: home for robots with numeric IK only, the --config branch otherwise")] = None,
    strict: Annotated[bool, typer.Option("--strict", help="fail instead of slowing down at joint limits")] = False,
    mm: Annotated[bool, typer.Option("--mm", help="positions (and speeds) in mm")] = False,
    deg: Annotated[bool, typer.Option("--deg", help="angles in degrees (also joint output)")] = False,
    out: Annotated[str | None, typer.Option("--out", help="write the controller samples and TCP pose: .csv, .json, .npz, .parquet or .yaml (ROS JointTrajectory, SI); units follow --deg/--mm")] = None,
    plot: Annotated[str | None, typer.Option("--plot", help="write a figure (3-D path and joint profiles): PNG, SVG, PDF …")] = None,
    report: ReportOpt = None,
    animate: AnimateOpt = None,
    animate_frames: AnimateFramesOpt = 120,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object (strict JSON, units stated)")] = False,
) -> None:
    """Plan a Cartesian motion, invert it on the robot every --period and micro-interpolate to --micro-period.

    The robot: --robot NAME or --urdf FILE [--tip LINK], optionally --limits FILE (see
    `motionstack robots --help`).
    """
    import numpy as np

    from ..cartesian import (
        Arc,
        Line,
        OrientationSpline,
        Stationary,
        orientation_interpolator,
        plan_pose_trajectory,
        polyline,
    )
    from ..execute import DEFAULT_CARTESIAN_LIMITS, follow
    from ..io import SampleTable, write_samples
    from ..limits import CartesianLimits
    from ..spatial import position_to_pose

    outputs = motion_outputs(out=out, plot=plot, report=report, animate=animate, animate_frames=animate_frames,
                             inputs=[urdf, limits])  # every output is checked before any work
    arm = load_robot_options(robot, urdf, tip, limits, payload=payload, lock=lock)
    q_start = joint_values("--start", joints, arm, deg=deg, mm=mm) if joints is not None else None
    if q_start is None and arm.closed_form is None:
        q_start = arm.home  # numeric IK needs a seed: the robot's home
    p0 = _position("--from", start, mm, deg)
    p1 = _position("--to", goal, mm, deg)
    pv = _position("--via", via, mm, deg)
    if circular and pv is None:
        raise InvalidInput("`--circular` needs `--via` (the arc passes through it)")
    length_scale = 1e-3 if mm else 1.0
    angle_scale = DEG if deg else 1.0
    d = DEFAULT_CARTESIAN_LIMITS  # the defaults of `run`
    limits = CartesianLimits(
        linear_velocity=d.linear_velocity if speed is None else speed * length_scale,
        linear_acceleration=d.linear_acceleration if accel is None else accel * length_scale,
        linear_jerk=None if jerk is None else jerk * length_scale,
        angular_velocity=d.angular_velocity if angular_speed is None else angular_speed * angle_scale,
        angular_acceleration=d.angular_acceleration if angular_accel is None else angular_accel * angle_scale,
    )
    T0, T1 = position_to_pose(p0), position_to_pose(p1)
    R0, R1 = T0[:3, :3], T1[:3, :3]
    if pv is None:
        same = np.linalg.norm(T1[:3, 3] - T0[:3, 3]) < 1e-9
        path = Stationary(T0[:3, 3]) if same else Line(T0[:3, 3], T1[:3, 3])
        rot = orientation_interpolator(R0, R1, method=orientation)
    else:
        Tv = position_to_pose(pv)
        if circular:
            path = Arc.through(T0[:3, 3], Tv[:3, 3], T1[:3, 3])
            rot = orientation_interpolator(R0, R1, method=orientation)
        else:
            pts = np.stack([T0[:3, 3], Tv[:3, 3], T1[:3, 3]])
            shorter = float(np.min(np.linalg.norm(np.diff(pts, axis=0), axis=1)))
            d = 0.25 * shorter if blend is None else blend * length_scale
            path = polyline(pts, blend=d)
            rot = OrientationSpline(np.stack([R0, Tv[:3, :3], R1]))
    law = "double_s" if jerk is not None else "trapezoidal"
    pose_traj = plan_pose_trajectory(path, rot, limits, law=law)
    warnings = []
    if pose_traj.time_scale > 1.0:
        warnings.append(f"slowed the motion by {pose_traj.time_scale:.4g}× to keep Cartesian accelerations within limits")
    result = follow(arm, pose_traj, period=period, micro_period=micro_period, config=config, strict=strict,
                    q0=q_start)
    warnings += result.warnings
    jscale = 1.0 / DEG if deg else 1.0
    with outputs:
        if out is not None:
            table = SampleTable.from_samples(result.samples, joint_types=arm.joint_types, joint_names=arm.joint_names,
                                             tcp=arm.fk(result.samples.q))
            write_samples(outputs.path("--out"), table, angle_unit="deg" if deg else "rad",
                          length_unit="mm" if mm else "m")
        if plot is not None:
            from ..viz import plot_cartesian_move

            ps = pose_traj.sample(np.linspace(0.0, pose_traj.duration * result.time_scale, 400) / result.time_scale)
            plot_cartesian_move(ps.position, ps.rotation, result.samples, outputs.path("--plot"),
                                title=f"{arm.name}: {'arc' if circular else 'line'} move, {result.duration:.3f} s",
                                joint_scale=jscale, joint_unit="deg" if deg else "rad")
        what = f"{arm.name}: {'arc' if circular else 'line'} move, {pose_traj.path_length:.4g} m in {result.duration:.3f} s"
        if report is not None:
            write_motion_report(outputs.path("--report"), result.samples, title=what, robot=arm, limits=arm.limits,
                                units=joint_units(arm.joint_types, deg=deg, mm=mm),
                                peak_fractions=_largest_fractions(result.report),
                                warnings=warnings, max_frames=animate_frames,
                                summary={"path length": f"{pose_traj.path_length:.6g} m",
                                         "max path deviation": f"{result.max_path_deviation * 1e3:.4g} mm",
                                         "configuration": result.config or "numeric IK"})
        if animate is not None:
            write_animation(outputs.path("--animate"), result.samples, arm, title=what, max_frames=animate_frames)
    for w in warnings:
        typer.echo(f"motionstack: warning: {w}", err=True)
    payload = {
        "robot": arm.name,
        "duration": result.duration,
        "path_length": pose_traj.path_length,
        "peak_fractions": _largest_fractions(result.report),
        "binding": _binding(result.report, arm),
        "max_path_deviation": result.max_path_deviation,
        "joints": _joint_report(arm, result.samples, result.report, deg=deg, mm=mm),
        "warnings": list(warnings),
        "units": {"duration": "s", "path_length": "m",
                  "peak_fractions": "largest fraction of the joint limit over the joints (exact peaks)",
                  "binding": "the joint limit closest to being reached, joint numbered from 1",
                  "max_path_deviation": "m",
                  "joints": "start/end in each joint's unit; peak_fractions of its limits"},
    }
    if as_json:
        typer.echo(dumps(payload))
        return
    table = Table(title=f"{arm.name} {'circular' if circular else 'linear'} move ({result.config or 'numeric IK'})")
    table.add_column("quantity")
    table.add_column("value", justify="right")
    table.add_row("duration (s)", f"{result.duration:.6g}")
    table.add_row("path length (m)", f"{pose_traj.path_length:.6g}")
    for name, value in payload["peak_fractions"].items():
        table.add_row(f"peak joint {name} (fraction of limit)", "—" if value is None else f"{value:.4f}")
    table.add_row("max path deviation (mm)", f"{result.max_path_deviation * 1000:.6f}")
    table.add_row("controller samples", f"{len(result.samples)} @ {micro_period * 1000:g} ms")
    Console().print(table)
