"""`motionstack interpolate`: multi-point joint trajectories through knots.

Degrees only here, at the boundary (``--deg``); the library works in radians. ``--out``
writes the samples at ``--rate`` in the format of its extension (CSV, JSON, NPZ, Parquet,
ROS YAML; :mod:`motionstack.cli.motion_outputs`), checked with ``--plot`` before any work.
"""

from __future__ import annotations

import warnings
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer
from rich.console import Console
from rich.table import Table

from ..errors import InvalidInput, LimitViolation
from ..joint import METHODS, SPLINE_ENDS
from .app import commands as new_commands
from .motion_outputs import (
    OutOpt,
    PlotOpt,
    ReportOpt,
    dumps,
    motion_outputs,
    write_motion_report,
    write_table,
)
from .parsing import DEG, parse_floats, per_joint

if TYPE_CHECKING:
    import numpy as np

    from ..joint import InterpolatedTrajectory

# numpy and the motion modules (joint, limits) are imported inside the functions that use them:
# start-up cost (`motionstack CMD --help` does not wait for them).

__all__ = ["interpolate_command"]

commands = new_commands()

#: `motionstack.joint.METHODS`, spelt out for the help (tests/cli/test_startup.py checks they agree).

_ORDERS = ("velocity", "acceleration", "jerk")
_TIME_HEADERS = ("t", "time", "times")


def _read_points_csv(path: Path) -> tuple[np.ndarray, np.ndarray | None]:
    """Points (n, dof) from a CSV file (rows = knots, columns = joints) and optional times.

    A first line that is not numeric is a header; if its first column is named ``t`` or
    ``time``, that column holds the knot times.
    """
    import numpy as np

    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise InvalidInput(f"`--q`: cannot read {str(path)!r}: {exc.strerror}") from exc
    lines = [ln.strip() for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        raise InvalidInput(f"`--q`: {str(path)!r} holds no rows")
    header: list[str] | None = None
    first = [c.strip() for c in lines[0].split(",")]
    try:
        [float(c) for c in first]
    except ValueError:
        header = [c.lower() for c in first]
        lines = lines[1:]
    rows = []
    for i, line in enumerate(lines):
        cells = [c.strip() for c in line.split(",")]
        try:
            rows.append([float(c) for c in cells])
        except ValueError:
            raise InvalidInput(f"`--q`: {str(path)!r} row {i + 1} is not numeric: {line!r}") from None
    widths = {len(r) for r in rows}
    if len(widths) > 1:
        raise InvalidInput(f"`--q`: {str(path)!r} rows have different numbers of columns: {sorted(widths)}")
    data = np.array(rows, dtype=float)
    if data.ndim != 2 or data.shape[0] == 0:
        raise InvalidInput(f"`--q`: {str(path)!r} holds no numeric rows")
    if header is not None and header[0] in _TIME_HEADERS:
        return data[:, 1:], data[:, 0]
    return data, None


def _looks_like_file(text: str) -> bool:
    if text.lower().endswith(".csv"):
        return True
    if "," in text:
        return False
    try:
        return Path(text).is_file()
    except OSError:
        return False


def _points(q: list[str]) -> tuple[np.ndarray, np.ndarray | None]:
    """Knot positions from repeated ``--q`` (one joint each) or one CSV file."""
    import numpy as np

    if len(q) == 1 and _looks_like_file(q[0]):
        return _read_points_csv(Path(q[0]))
    joints = [parse_floats(f"--q (joint {j + 1})", text) for j, text in enumerate(q)]
    sizes = {a.size for a in joints}
    if len(sizes) > 1:
        raise InvalidInput(
            f"every `--q` needs the same number of knots, got {[a.size for a in joints]} — hint: "
            "one --q per joint, one value per knot"
        )
    return np.stack(joints, axis=1), None


def _per_joint(option: str, text: str | None, dof: int, factor: float) -> np.ndarray | None:
    return per_joint(option, parse_floats(option, text), dof, factor)


def _velocity_options(method: str, bc: str, v: list[str] | None, n: int, dof: int, f: float) -> dict[str, Any]:
    """Map repeated ``--v`` (one per joint) to the method's velocity options."""
    import numpy as np

    if not v:
        return {}
    rows = [parse_floats(f"--v (joint {j + 1})", text) for j, text in enumerate(v)]
    if len(rows) == 1 and dof > 1:
        rows = rows * dof
    if len(rows) != dof:
        raise InvalidInput(f"give one `--v` per joint ({dof}), or one for all, got {len(rows)}")
    if method == "cubic":
        bad = [r.size for r in rows if r.size != n]
        if bad:
            raise InvalidInput(f"`--v` for method 'cubic' needs one velocity per knot ({n}), got {bad[0]}")
        return {"velocities": np.stack(rows, axis=1) * f}
    if method in ("spline", "353", "434"):
        if method == "spline" and bc != "clamped":
            raise InvalidInput(f"`--v` (end velocities) applies to --bc clamped, not --bc {bc}")
        bad = [r.size for r in rows if r.size != 2]
        if bad:
            raise InvalidInput(f"`--v` for method {method!r} needs two values per joint (start,end), got {bad[0]}")
        ends = np.stack(rows, axis=1) * f
        return {"v0": ends[0], "v1": ends[1]}
    raise InvalidInput(f"`--v` does not apply to method {method!r}; it sets knot velocities (cubic) or end velocities (spline, 353, 434)")


@contextmanager
def _si_note(deg: bool) -> Iterator[None]:
    """With ``--deg``, say that a limit message's numbers are in radians."""
    try:
        yield
    except LimitViolation as exc:
        if not deg:
            raise
        raise LimitViolation(f"{exc} (values in rad, rad/s, rad/s²: --deg converts inputs and outputs only)") from exc


def _tidy(values: np.ndarray) -> np.ndarray:
    """Values with rounding noise (below 1e-9 of the column's scale) shown as 0."""
    import numpy as np

    scale = np.maximum(np.max(np.abs(values), axis=0, keepdims=True), 1.0)
    return np.where(np.abs(values) < 1e-9 * scale, 0.0, values)


def _sample_times(duration: float, rate: float) -> np.ndarray:
    import numpy as np

    count = int(np.floor(duration * rate + 1e-9))
    t = np.arange(count + 1) / rate
    if duration - t[-1] > 1e-12:
        t = np.append(t, duration)
    return t


def _write_samples(traj: InterpolatedTrajectory, path: Path, rate: float, deg: bool) -> int:
    from ..budget import check_sample_budget, sample_count

    check_sample_budget(sample_count(traj.duration, 1.0 / rate), dof=traj.dof,
                        what=f"`--rate` {rate:g} Hz over {traj.duration:.6g} s")
    t = _sample_times(traj.duration, rate)
    write_table(path, traj.sample(t), deg=deg)
    return int(t.shape[0])


@commands.command("interpolate")
def interpolate_command(
    q: Annotated[list[str], typer.Option("--q", help="knot positions of one joint, comma-separated (repeat per joint), or a CSV file (rows = knots, columns = joints, optional 't' column)")],
    t: Annotated[str | None, typer.Option("--t", help="knot times, s, comma-separated (omit with --vmax/--amax: fastest timing)")] = None,
    method: Annotated[str, typer.Option("--method", help=" | ".join(METHODS))] = "spline",
    v: Annotated[list[str] | None, typer.Option("--v", help="cubic: knot velocities of one joint; spline/353/434: start,end velocity (repeat per joint)")] = None,
    bc: Annotated[str, typer.Option("--bc", help="spline ends: " + " | ".join(SPLINE_ENDS))] = "clamped",
    acc: Annotated[str | None, typer.Option("--acc", help="lspb: blend acceleration; tvp: acceleration bound (one or per joint)")] = None,
    accel_time: Annotated[float | None, typer.Option("--accel-time", help="tvp: common ramp time, s")] = None,
    exact_via: Annotated[bool, typer.Option("--exact-via", help="lspb: pass exactly through the via points [Niku, Fig. 5.9]")] = False,
    vmax: Annotated[str | None, typer.Option("--vmax", help="velocity limit(s): one value or one per joint")] = None,
    amax: Annotated[str | None, typer.Option("--amax", help="acceleration limit(s)")] = None,
    jmax: Annotated[str | None, typer.Option("--jmax", help="jerk limit(s)")] = None,
    min_time: Annotated[bool, typer.Option("--min-time", help="spline: optimise the segment durations under --vmax/--amax")] = False,
    deg: Annotated[bool, typer.Option("--deg", help="positions, velocities and limits in degrees (in and out)")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    plot: PlotOpt = None,
    out: OutOpt = None,
    rate: Annotated[float, typer.Option("--rate", help="sample rate for --out and --report, Hz")] = 1000.0,
    report: ReportOpt = None,
) -> None:
    """Interpolate knots with one of the multi-point methods [Rocco, pp. 63–82], [Niku, §5.5]."""
    import numpy as np

    from ..joint import METHODS, TravelTimeResult, interpolate, min_time_spline
    from ..limits import JointLimits

    if method not in METHODS:
        raise InvalidInput(f"unknown `--method` {method!r}; choose one of: {', '.join(METHODS)}")
    if not (np.isfinite(rate) and rate > 0.0):
        raise InvalidInput(f"`--rate` must be finite and > 0 Hz, got {rate!r}")
    outputs = motion_outputs(out=out, plot=plot, report=report, inputs=[q[0]] if len(q) == 1 and _looks_like_file(q[0]) else [])
    f = DEG if deg else 1.0
    unit = 1.0 / f
    points, csv_times = _points(q)
    n, dof = points.shape
    times = parse_floats("--t", t)
    if times is not None and csv_times is not None:
        raise InvalidInput("knot times given twice: by `--t` and by the CSV file's 't' column — keep one")
    if times is None:
        times = csv_times
    lim_v, lim_a, lim_j = (_per_joint(o, x, dof, f) for o, x in (("--vmax", vmax), ("--amax", amax), ("--jmax", jmax)))
    limits = None
    if any(x is not None for x in (lim_v, lim_a, lim_j)):
        limits = JointLimits(velocity=lim_v, acceleration=lim_a, jerk=lim_j)
    options = _velocity_options(method, bc, v, n, dof, f)
    if method == "spline":
        options["bc"] = bc
    elif bc != "clamped":
        raise InvalidInput(f"`--bc` applies to method 'spline', not {method!r}")
    if acc is not None:
        if method not in ("lspb", "tvp"):
            raise InvalidInput(f"`--acc` applies to methods 'lspb' and 'tvp', not {method!r}")
        options["acceleration"] = _per_joint("--acc", acc, dof, f)
    if accel_time is not None:
        if method != "tvp":
            raise InvalidInput(f"`--accel-time` applies to method 'tvp', not {method!r}")
        options["accel_time"] = accel_time
    if exact_via:
        if method != "lspb":
            raise InvalidInput(f"`--exact-via` applies to method 'lspb', not {method!r}")
        options["exact_via"] = True

    result: TravelTimeResult | None = None
    with warnings.catch_warnings(record=True) as caught, _si_note(deg):
        warnings.simplefilter("always")
        if min_time:
            if method != "spline":
                raise InvalidInput(f"`--min-time` applies to method 'spline', not {method!r}")
            if limits is None:
                raise InvalidInput("`--min-time` needs `--vmax` and `--amax`")
            result = min_time_spline(points * f, limits, times=times, **options)
            traj = result.trajectory  # its knots and exact peaks (the result samples as it)
        else:
            traj = interpolate(points * f, method=method, limits=limits, times=times, **options)
    messages = [str(w.message) for w in caught if issubclass(w.category, UserWarning)]
    for m in messages:
        typer.echo(f"motionstack: warning: {m}", err=True)

    u = "deg" if deg else "rad"
    peak = {k: (val * unit).tolist() for k, val in traj.peak.items()}
    written = 0
    with outputs:
        if out:
            written = _write_samples(traj, outputs.path("--out"), rate, deg)
        if plot:
            from ..viz import plot_interpolation

            plot_interpolation(traj, outputs.path("--plot"), unit=u, scale=unit, limits=limits,
                               title=f"{method}: {n} knots in {u}, {traj.duration:.4g} s")
        if report:
            write_motion_report(outputs.path("--report"), traj.sample(_sample_times(traj.duration, rate)),
                                title=f"{method}: {n} knots, {traj.duration:.4g} s", limits=limits,
                                units=u, warnings=messages)
    if as_json:
        payload: dict[str, Any] = {
            "method": method,
            "duration": traj.duration,
            "knot_times": traj.knot_times.tolist(),
            "knot_velocities": (traj.knot_velocities.T * unit).tolist(),
            "peak": peak,
            "passes_through_points": traj.passes_through_points,
            "max_knot_error": traj.max_knot_error * unit,
            "unit": u,
            "warnings": messages,
            "units": {"duration": "s", "knot_times": "s", "knot_velocities": f"{u}/s", "max_knot_error": u,
                      "peak": {"velocity": f"{u}/s", "acceleration": f"{u}/s²", "jerk": f"{u}/s³"},
                      "segment_durations": "s", "uniform_duration": "s", "condition_number": "1"},
        }
        if traj.condition_number is not None:
            payload["condition_number"] = traj.condition_number
        if result is not None:
            payload["uniform_duration"] = result.uniform_duration
            payload["segment_durations"] = result.durations.tolist()
        if out:
            payload["samples_written"] = written
        typer.echo(dumps(payload))
        return
    through = "passes through the points" if traj.passes_through_points else f"passes near the via points (max {traj.max_knot_error * unit:.4g} {u} off)"
    title = f"{method}: {n} knots, {traj.duration:.6g} s, {through}"
    if result is not None:
        title += f"; uniform scaling would take {result.uniform_duration:.6g} s"
    table = Table()
    table.add_column("knot", justify="right")
    table.add_column("t (s)", justify="right")
    for j in range(dof):
        table.add_column(f"q{j + 1} ({u})", justify="right")
        table.add_column(f"q̇{j + 1} ({u}/s)", justify="right")
    q_shown = _tidy(traj.knot_positions * unit)
    v_shown = _tidy(traj.knot_velocities * unit)
    for k in range(n):
        cells = [str(k), f"{traj.knot_times[k]:.6g}"]
        for j in range(dof):
            cells += [f"{q_shown[k, j]:.6g}", f"{v_shown[k, j]:.6g}"]
        table.add_row(*cells)
    console = Console()
    console.print(title)
    console.print(table)
    for k, suffix in zip(_ORDERS, ("/s", "/s²", "/s³"), strict=True):
        console.print(f"peak {k} ({u}{suffix}): " + ", ".join(f"{x:.6g}" for x in peak[k]))
    if out:
        console.print(f"wrote {written} samples at {rate:g} Hz to {out}")
