"""`motionstack optimize`: the planar example of [ZhaChen] and pose-trajectory optimisation on a robot.

``--plot`` is checked before the optimisation starts and written atomically; ``--json`` is
strict JSON with a ``units`` object. ``pose`` takes the robot options of
:mod:`motionstack.cli.robot_options` (``--robot`` | ``--urdf FILE [--tip LINK]``, ``--limits``).
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Annotated, Any

import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from ..errors import InvalidInput
from .app import commands as new_commands
from .motion_outputs import PlotOpt, dumps, motion_outputs
from .robot_options import (
    LimitsOpt,
    LockOpt,
    PayloadOpt,
    RobotOpt,
    TipOpt,
    UrdfOpt,
    load_robot_options,
)

# numpy and the motion modules are imported inside the functions that use them: start-up cost
# (`motionstack CMD --help` does not wait for them).

__all__ = ["optimize_app"]

optimize_app = new_commands(name="optimize", help="Pose-trajectory optimisation on the pose ruled surface [ZhaChen].",
                            no_args_is_help=True)


@contextmanager
def _progress(label: str, quiet: bool) -> Iterator[Any]:
    """A rich progress bar on stderr (off when stderr is not a terminal or with --json)."""
    console = Console(stderr=True)
    bar = Progress(TextColumn(label), BarColumn(), MofNCompleteColumn(), TextColumn("best {task.fields[best]}"),
                   TimeElapsedColumn(), console=console, disable=quiet or not console.is_terminal)
    with bar:
        task = bar.add_task(label, total=None, best="—")

        def update(done: int, total: int, best: float) -> None:
            bar.update(task, completed=done, total=total, best=f"{best:.6g}")

        yield update


def _payload(result: Any) -> dict[str, Any]:
    d = result.as_dict()
    keys = ("objective", "constraint_violation", "coefficients", "method", "iterations", "solve_time", "status",
            "baseline", "objective_error", "constraints", "starts", "evaluations", "curve")
    return {k: d[k] for k in keys if k in d}


#: Units of each objective's value F [ZhaChen, eqs. 19–21]; W = √det(J Jᵀ), the manipulability
#: of the task Jacobian in its own (model) units.
_OBJECTIVE_UNITS = {
    "surface": "m² per unit of W (∫∫ dA / W)",
    "position": "m per unit of W (∫ |Ṗ| / W dt)",
    "length": "m (∫ |Ṗ| dt)",
    "area": "m² (∫∫ dA)",
    "jerk": "m²/s⁵ (∫ |P⃛|² + |Q⃛|² dt)",
}


def _units(objective_unit: str) -> dict[str, str]:
    return {"objective": objective_unit, "objective_error": objective_unit, "baseline": objective_unit,
            "constraint_violation": "the violated constraint's own unit (0: all met)",
            "constraints": "worst, limit, violation in each constraint's unit",
            "coefficients": "m: ascending powers of u = t / T (polynomial) or B-spline control points",
            "solve_time": "s", "iterations": "count", "evaluations": "count", "starts": "count"}


def _finish(result: Any, payload: dict[str, Any], as_json: bool, title: str) -> None:
    if as_json:
        typer.echo(dumps(payload))
    else:
        table = Table(title=title)
        table.add_column("quantity")
        table.add_column("value", justify="right")
        table.add_row("objective", f"{result.objective:.6g} (± {result.objective_error:.1g})")
        if result.baseline is not None:
            table.add_row("reference (straight line / SLERP)", f"{result.baseline:.6g}")
        for c in result.constraints:
            rel = "≤" if c.kind == "max" else "≥"
            table.add_row(f"{c.name} {rel} {c.limit:.3g}", f"{c.worst:.6g} {'ok' if c.satisfied else 'VIOLATED'}")
        table.add_row("method / starts / iterations", f"{result.method} / {result.starts} / {result.iterations}")
        table.add_row("solve time (s)", f"{result.solve_time:.3g}")
        for name, coef in result.coefficients.items():
            table.add_row(f"coefficients {name}", " ".join(f"{v:.5g}" for v in coef))
        Console().print(table)
    if not result.feasible:
        bad = ", ".join(f"{c.name} (worst {c.worst:.6g}, limit {c.limit:.6g})" for c in result.constraints if not c.satisfied)
        typer.echo(f"motionstack: error: the optimised trajectory violates: {bad}", err=True)
        raise typer.Exit(1)


@optimize_app.command("planar3r-example")
def planar3r_example_command(
    order: Annotated[int, typer.Option("--order", help="polynomial order k (seed: 6)")] = 6,
    method: Annotated[str, typer.Option("--method", help="slsqp | de")] = "slsqp",
    starts: Annotated[int, typer.Option("--starts", help="SLSQP starts (the first is the straight line)")] = 20,
    seed: Annotated[int, typer.Option("--seed", help="random seed of the starts")] = 0,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object (strict JSON, units stated)")] = False,
    plot: PlotOpt = None,
) -> None:
    """The planar 3R of [ZhaChen, Example 1] (0.4, 0.4, 0.2 m), (−0.4, 0.2) → (0.4, 0.2), orientation −π/2."""
    from ..optimize import examples

    outputs = motion_outputs(plot=plot)

    with _progress("starts", as_json) as update:
        result = examples.planar3r_example(order=order, method=method, starts=starts, seed=seed, progress=update)
    payload = _payload(result)
    payload["published"] = result.extra["published"].as_dict()
    payload["end_residuals"] = {k: float(v) for k, v in result.extra["end_residuals"].items()}
    payload["units"] = {**_units("F of [ZhaChen, eq. 31] (∫ |Ṗ| / W dt, W the planar arm's manipulability)"),
                        "end_residuals": "m", "published": "as the fields above"}
    with outputs:
        if plot:
            from ..viz import plot_planar_example

            plot_planar_example(result, outputs.path("--plot"))
    _finish(result, payload, as_json, "planar 3R example [ZhaChen, §5.2]")


def _read_knots(path: str) -> dict[str, Any]:
    import numpy as np

    from ..io import read_yaml_file

    data = read_yaml_file(path, "knots file").data
    if not isinstance(data, dict) or "knots" not in data:
        raise InvalidInput(f"knots file {path!r} must be a mapping with `knots:` — a list of [x, y, z, A, B, C] "
                           "(m, rad, ZYZ); optional `duration` (s), `axis_length` (m), `knot_times`, `units: mm_deg`")
    allowed = {"knots", "duration", "axis_length", "knot_times", "units"}
    extra = set(data) - allowed
    if extra:
        raise InvalidInput(f"knots file {path!r}: unknown key(s) {sorted(extra)}; allowed: {sorted(allowed)}")
    try:
        rows = np.asarray(data["knots"], dtype=float)
    except (TypeError, ValueError) as exc:
        raise InvalidInput(f"knots file {path!r}: `knots` must be rows of six numbers") from exc
    if rows.ndim != 2 or rows.shape[1] != 6 or rows.shape[0] < 2 or not np.all(np.isfinite(rows)):
        raise InvalidInput(f"knots file {path!r}: `knots` must be ≥ 2 finite rows x, y, z, A, B, C, got shape {rows.shape}")
    units = data.get("units", "m_rad")
    if units not in ("m_rad", "mm_deg"):
        raise InvalidInput(f"knots file {path!r}: `units` must be m_rad or mm_deg, got {units!r}")
    if units == "mm_deg":
        rows = rows * np.array([1e-3] * 3 + [np.pi / 180] * 3)
    return {"rows": rows, "duration": float(data.get("duration", 5.0)), "axis_length": float(data.get("axis_length", 0.1)),
            "knot_times": data.get("knot_times")}


@optimize_app.command("pose")
def pose_command(
    knots: Annotated[str, typer.Option("--knots", help="YAML: knots [[x,y,z,A,B,C], …], duration, axis_length")],
    robot: RobotOpt = None,
    urdf: UrdfOpt = None,
    tip: TipOpt = None,
    limits: LimitsOpt = None,
    payload: PayloadOpt = None,
    lock: LockOpt = None,
    order: Annotated[int, typer.Option("--order", help="polynomial order k, or spline control points")] = 6,
    curve: Annotated[str, typer.Option("--curve", help="polynomial | spline")] = "polynomial",
    objective: Annotated[str, typer.Option("--objective", help="surface | position | length | area | jerk")] = "surface",
    free: Annotated[str, typer.Option("--free", help="pose (P and Q) | position (P; SLERP axis)")] = "pose",
    method: Annotated[str, typer.Option("--method", help="slsqp | de")] = "slsqp",
    starts: Annotated[int, typer.Option("--starts", help="SLSQP starts")] = 4,
    maxiter: Annotated[int, typer.Option("--maxiter", help="iterations per start")] = 60,
    seed: Annotated[int, typer.Option("--seed")] = 0,
    epsilon: Annotated[float, typer.Option("--epsilon", help="condition-index bound")] = 1e-3,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object (strict JSON, units stated)")] = False,
    plot: PlotOpt = None,
) -> None:
    """Optimise a pose trajectory through the knot poses on a robot under its joint limits."""
    from ..optimize import optimize_pose_trajectory
    from ..spatial import position_to_pose

    outputs = motion_outputs(plot=plot, inputs=[knots, urdf, limits])
    arm = load_robot_options(robot, urdf, tip, limits, payload=payload, lock=lock)
    spec = _read_knots(knots)
    poses = position_to_pose(spec["rows"])
    with _progress("starts", as_json) as update:
        result = optimize_pose_trajectory(arm, poses, knot_times=spec["knot_times"], duration=spec["duration"],
                                          curve=curve, order=order, objective=objective, free=free,
                                          axis_length=spec["axis_length"], epsilon=epsilon, method=method,
                                          starts=starts, seed=seed, maxiter=maxiter, progress=update)
    with outputs:
        if plot:
            from ..viz import plot_pose_optimization

            plot_pose_optimization(result, outputs.path("--plot"), title=f"{arm.name}: {objective} (m)")
    payload = {**_payload(result), "units": _units(_OBJECTIVE_UNITS.get(objective, "the objective's own unit"))}
    _finish(result, payload, as_json, f"{arm.name} pose-trajectory optimisation ({objective})")
