"""`motionstack plan SCENE.yaml`: a certified collision-free path through a scene file.

Exit codes: 0 for an EXACT path, 1 when the planner reports APPROXIMATE, TIMEOUT or
INFEASIBLE (an outcome, printed like a success), 2 for a user error.

Outputs (every path checked before planning, all written together; see
:mod:`motionstack.cli.motion_outputs`):

``--waypoints-out FILE.csv``
    The certified waypoints, one row each, ``q1 [rad],…`` (``C-space`` for C-space scenes).
``--out FILE``
    Arm scenes: the path *timed* — one synchronised rest-to-rest motion per certified
    straight edge under the robot's limits (:func:`motionstack.plan.time_path`; jerk-limited
    where the robot has jerk limits) — as 1 ms samples in the format of the extension.
``--report FILE.html``, ``--animate FILE.gif``
    Arm scenes: the report of the timed path (with the obstacles' bounding boxes in the 3-D
    view) and the stick-model animation.

A C-space scene has no robot, so no units and no limits to time it with: ``--out``,
``--report`` and ``--animate`` need an arm scene. The robot options replace the scene's
robot (same joint count; the scene's C-space bounds stay) or, with ``--limits`` alone, its
limits.
"""

from __future__ import annotations

import dataclasses
import io
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from ..errors import InvalidInput
from ..plan import BUILTIN_PLANNERS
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
from .robot_options import (
    LimitsOpt,
    LockOpt,
    PayloadOpt,
    RobotOpt,
    TipOpt,
    UrdfOpt,
    carrying,
    load_robot_options,
    warn_assumed_limits,
)

if TYPE_CHECKING:
    import numpy as np

    from ..plan import Scene

# numpy and the planning modules (plan: numba kernels, coal; io) are imported inside the
# functions that use them: start-up cost (`motionstack CMD --help` does not wait for them).
# The `--planner` choices are the library's own (motionstack.plan.BUILTIN_PLANNERS, the
# `PlannerName` Literal of the registry's built-in planners); `plan()` checks the value
# against the registry and lists the registered planners for a misspelt one.

__all__ = ["plan_command"]

commands = new_commands()



def _units(scene: Scene) -> list[str]:
    if not scene.is_arm:
        return ["C-space"] * scene.dof
    return ["m" if t == "prismatic" else "rad" for t in scene.robot.joint_types]


def _write_waypoints(path: Path, waypoints: np.ndarray, scene: Scene) -> None:
    import numpy as np

    from ..io import atomic_write_text

    header = ",".join(f"q{j + 1} [{u}]" for j, u in enumerate(_units(scene)))
    buf = io.StringIO()
    np.savetxt(buf, waypoints, delimiter=",", fmt="%.12g", header=header, comments="")
    atomic_write_text(path, buf.getvalue())


def _arm_segments(scene: Scene, waypoints: np.ndarray) -> list[np.ndarray]:
    import numpy as np

    from ..plan import make_checker

    checker = make_checker(scene)
    out = []
    for q in waypoints:
        segs = []
        for _, T, geo in checker.body_poses(q):
            h = float(getattr(geo, "halfLength", 0.0))
            segs.append(np.stack([T[:3, 3] - h * T[:3, 2], T[:3, 3] + h * T[:3, 2]]))
        out.append(np.array(segs))
    return out


def _with_robot(scene: Scene, robot: str | None, urdf: Path | None, tip: str | None, limits: Path | None,
                payload: str | None, lock: str | None) -> Scene:
    """The scene with the robot of the options (or only the limits and payload of ``--limits``, ``--payload``)."""
    if robot is None and urdf is None and tip is None and limits is None and payload is None and lock is None:
        return scene
    if not scene.is_arm:
        raise InvalidInput(f"scene {scene.name!r} is a C-space scene (no robot): `--robot`, `--urdf`, `--tip`, "
                           "`--limits` and `--payload` apply to arm scenes")
    if robot is None and urdf is None and tip is None:
        from ..io import load_limits

        if lock is not None:
            raise InvalidInput("`--lock` holds joints of a URDF off the arm's chain: give it with `--urdf FILE`")
        arm = scene.robot if limits is None else scene.robot.with_limits(load_limits(limits, scene.dof))
        return dataclasses.replace(scene, robot=carrying(arm, payload))
    arm = load_robot_options(robot, urdf, tip, limits, payload=payload, lock=lock)
    if arm.dof != scene.dof:
        raise InvalidInput(f"{arm.name} has {arm.dof} joints, scene {scene.name!r} plans for {scene.dof} "
                           f"({scene.robot.name}) — give a robot with {scene.dof} joints")
    return dataclasses.replace(scene, robot=arm, urdf=urdf)


def _obstacles(scene: Scene) -> tuple[np.ndarray | None, np.ndarray | None]:
    """Boxes (k, 2, 3) and spheres (k, 4), m, of the workspace obstacles for the 3-D views.

    Boxes and cylinders are drawn as their axis-aligned bounding boxes; meshes are not drawn.
    """
    import numpy as np

    from ..plan import WBox, WCylinder, WSphere

    boxes, spheres = [], []
    for ob in scene.obstacles:
        if isinstance(ob, WSphere):
            spheres.append([*ob.center, ob.radius])
            continue
        if isinstance(ob, WBox):
            half = np.abs(ob.pose[:3, :3]) @ (np.asarray(ob.size) / 2.0)
        elif isinstance(ob, WCylinder):
            axis = ob.pose[:3, 2]
            half = ob.radius * np.sqrt(np.clip(1.0 - axis**2, 0.0, None)) + 0.5 * ob.length * np.abs(axis)
        else:
            continue
        c = ob.pose[:3, 3]
        boxes.append([c - half, c + half])
    return (np.array(boxes) if boxes else None), (np.array(spheres) if spheres else None)


def _timing_units(scene: Scene, deg: bool, mm: bool) -> dict[str, Any]:
    if not scene.is_arm:
        return {"solve_time": "s", "length": "C-space units (Euclidean)", "clearance": "C-space units",
                "waypoints": "C-space units", "stats": "counts; *_time in s"}
    return {"solve_time": "s", "length": "joint space, Euclidean over rad (m for prismatic joints)",
            "clearance": "m (workspace distance)", "waypoints": _units(scene), "stats": "counts; *_time in s",
            "duration": "s", "knot_times": "s", "samples_written": "1 ms samples",
            "out": joint_units(scene.robot.joint_types, deg=deg, mm=mm)}


@commands.command("plan")
def plan_command(
    scene_file: Annotated[Path, typer.Argument(help="scene YAML (C-space boxes/polygons, or robot + obstacles)")],
    planner: Annotated[str, typer.Option("--planner", help=" | ".join(BUILTIN_PLANNERS) + " | ompl:NAME")] = "rrt-connect",
    seed: Annotated[int, typer.Option("--seed", help="random seed (same seed, same path)")] = 0,
    time_limit: Annotated[float, typer.Option("--time-limit", help="search budget, s")] = 5.0,
    smoothing: Annotated[int, typer.Option("--smooth", help="rounds of certified corner cutting")] = 0,
    no_shortcut: Annotated[bool, typer.Option("--no-shortcut", help="return the raw planner path")] = False,
    robot: RobotOpt = None,
    urdf: UrdfOpt = None,
    tip: TipOpt = None,
    limits: LimitsOpt = None,
    payload: PayloadOpt = None,
    lock: LockOpt = None,
    deg: Annotated[bool, typer.Option("--deg", help="--out: revolute joints in degrees")] = False,
    mm: Annotated[bool, typer.Option("--mm", help="--out: prismatic joints in mm")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object (strict JSON, units stated)")] = False,
    plot: PlotOpt = None,
    waypoints_out: Annotated[str | None, typer.Option("--waypoints-out", help="write the waypoints to CSV (one row each)", show_default=False)] = None,
    out: OutOpt = None,
    report: ReportOpt = None,
    animate: AnimateOpt = None,
    animate_frames: AnimateFramesOpt = 120,
) -> None:
    """Plan a certified collision-free path from the scene's start to its goal.

    Arm scenes: --out writes the path timed under the robot's limits (1 ms samples, format by
    extension), --report and --animate show it; --waypoints-out writes the waypoints.
    """
    import numpy as np

    from ..io import load_scene
    from ..plan import PlanStatus, plan

    if seed < 0:
        raise InvalidInput(f"`--seed` must be ≥ 0, got {seed}")
    outputs = motion_outputs(out=out, plot=plot, report=report, animate=animate, animate_frames=animate_frames,
                             more={"--waypoints-out": waypoints_out}, inputs=[scene_file, urdf, limits])
    scene = _with_robot(load_scene(scene_file), robot, urdf, tip, limits, payload, lock)
    if scene.is_arm and scene.robot.assumed_limits:
        warn_assumed_limits(scene.robot)
    timed = [o for o, p in (("--out", out), ("--report", report), ("--animate", animate)) if p is not None]
    if timed and not scene.is_arm:
        raise InvalidInput(f"`{timed[0]}` times the path on a robot; scene {scene.name!r} is a C-space scene "
                           "(no robot, no units) — write its path with `--waypoints-out FILE.csv`")
    res = plan(scene, planner=planner, seed=seed, time_limit=time_limit, simplify=not no_shortcut, smoothing=smoothing)
    wanted = [o for o, p in (("--waypoints-out", waypoints_out), *zip(timed, timed, strict=True)) if p is not None]
    if wanted and res.path is None:
        raise InvalidInput(f"`{wanted[0]}`: no path to write ({res.status.name}: {res.reason})")
    doc = res.to_dict()
    traj = smp = None
    if scene.is_arm and res.path is not None:
        from ..plan import time_path

        traj = time_path(res.path, robot=scene.robot)
        doc["duration"] = traj.duration
        doc["knot_times"] = traj.knot_times
        if timed:
            smp = sample_every(traj, what="the timed path")
    arm = scene.robot
    title = f"{scene.name}: {planner} path, {0 if res.path is None else res.path.shape[0]} waypoints"
    with outputs:
        if waypoints_out is not None:
            _write_waypoints(outputs.path("--waypoints-out"), res.path, scene)
        if out is not None:
            write_table(outputs.path("--out"), smp, joint_types=arm.joint_types, joint_names=arm.joint_names,
                        deg=deg, mm=mm, tcp=arm.fk(smp.q))
        if plot is not None:
            segments = _arm_segments(scene, res.path) if scene.is_arm and res.path is not None else None
            from ..viz import plot_plan

            plot_plan(res, scene, outputs.path("--plot"), arm_segments=segments)
        if report is not None:
            lim = arm.limits
            peaks = {n: float(np.max(np.abs(getattr(smp, a)) / np.asarray(getattr(lim, n))))
                     for n, a in (("velocity", "qd"), ("acceleration", "qdd"), ("jerk", "qddd"))
                     if getattr(lim, n) is not None}
            write_motion_report(outputs.path("--report"), smp, title=f"{title}, timed to {traj.duration:.4g} s",
                                robot=arm, limits=lim, units=joint_units(arm.joint_types, deg=deg, mm=mm),
                                peak_fractions=peaks, max_frames=animate_frames, obstacles=_obstacles(scene),
                                summary={"status": res.status.name, "planner": res.planner,
                                         "clearance": f"{res.clearance * 1e3:.4g} mm",
                                         "waypoints": res.path.shape[0],
                                         "solve time": f"{res.solve_time * 1e3:.3g} ms"})
        if animate is not None:
            write_animation(outputs.path("--animate"), smp, arm, title=title, max_frames=animate_frames,
                            obstacles=_obstacles(scene))
    if out is not None:
        doc["samples_written"] = len(smp)
    doc["units"] = _timing_units(scene, deg, mm)
    if as_json:
        typer.echo(dumps(doc))
    else:
        typer.echo(f"{res.status.name}  planner {res.planner}  {res.reason}")
        if res.path is not None:
            typer.echo(f"  waypoints {res.path.shape[0]}  length {res.length:.6g}  clearance {res.clearance:.4g}  "
                       f"solve time {res.solve_time * 1e3:.3g} ms")
        if traj is not None:
            typer.echo(f"  timed under {arm.name}'s limits: {traj.duration:.6g} s, stopping at every waypoint")
        stats = ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in res.stats.items())
        typer.echo(f"  {stats}")
    if res.status is not PlanStatus.EXACT:
        raise typer.Exit(1)
