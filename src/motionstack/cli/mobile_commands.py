"""`motionstack mobile accessibility | plan | track` — wheeled mobile robots [Chowdhury].

``mobile plan --out FILE.csv`` keeps the mobile sample schema (``time_s, x_m, y_m,
theta_…, phi_…, v_m_per_s, omega_…_per_s``: a vehicle has no joints, so the joint sample
formats do not apply). ``--report FILE.html`` on ``plan`` and ``track`` writes the
self-contained report of the pose x, y, θ against time (its derivatives by finite
differences of the samples). Every output path is checked before any work.
"""

from __future__ import annotations

import io
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from ..budget import check_sample_budget, sample_count
from ..errors import InvalidInput
from .app import commands as new_commands
from .motion_outputs import PlotOpt, ReportOpt, dumps, motion_outputs, write_motion_report
from .parsing import DEG, parse_floats

if TYPE_CHECKING:
    import numpy as np

    from ..mobile import Perturbation
    from ..trajectory import JointSamples

# numpy and the motion modules (mobile, io, program) are imported inside the functions that use
# them: start-up cost (`motionstack CMD --help` does not wait for them).

__all__ = ["mobile_app"]

mobile_app = new_commands(name="mobile", help="Wheeled mobile robots: accessibility, flat-output planning, tracking.",
                          no_args_is_help=True)

#: `motionstack.mobile.MODEL_NAMES`, spelt out for the help (tests/cli/test_startup.py checks they agree).
_MODEL_NAMES = ("unicycle", "diffdrive", "car", "car-fd", "rhombic")
_MODEL_HELP = " | ".join(_MODEL_NAMES)
#: The reference curves of `motionstack.mobile.references` (the same check).
_CURVES = ("line", "ellipse", "circle", "sinusoid")


def _model(name: str, wheelbase: float | None):  # noqa: ANN202
    from ..mobile import make_model

    params = {}
    if wheelbase is not None:
        if name not in ("car", "car-fd"):
            raise InvalidInput(f"`--wheelbase` applies to car and car-fd, not {name!r}")
        params["wheelbase"] = wheelbase
    return make_model(name, **params)


def _config(option: str, text: str, model, deg: bool) -> np.ndarray:  # noqa: ANN001
    import numpy as np

    arr = parse_floats(option, text)
    if arr.size not in (3, 4):
        raise InvalidInput(f"`{option}` needs x,y,θ or x,y,θ,φ (m, {'deg' if deg else 'rad'}), got {arr.size} values")
    if arr.size == 4 and not model.has_steering and arr[3] != 0.0:
        raise InvalidInput(f"`{option}`: a {model.name} has no steering angle; give x,y,θ (or φ = 0)")
    arr = arr.astype(float)
    if deg:
        arr[2:] *= DEG
    return arr[: model.n] if arr.size >= model.n else np.append(arr, 0.0)


@mobile_app.command("accessibility")
def accessibility_command(
    model: Annotated[str, typer.Option("--model", help=_MODEL_HELP)] = "unicycle",
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
) -> None:
    """Lie brackets of the input fields, the accessibility rank and the holonomy verdict."""
    from ..mobile import accessibility, make_model

    res = accessibility(make_model(model))
    if as_json:
        out = res.to_dict()
        out["model"] = model
        typer.echo(dumps(out))
        return
    table = Table(title=f"{model}: rank {res.rank} of {res.dimension} — {res.verdict}")
    table.add_column("field")
    table.add_column("components")
    for b in res.brackets:
        table.add_row(escape(b.name), escape(", ".join(b.as_strings())))
    Console().print(table)


def _pose_samples(t: np.ndarray, x: np.ndarray, y: np.ndarray, theta: np.ndarray) -> JointSamples:
    """x, y (m), θ (rad) against t as joint-like samples, derivatives by finite differences."""
    import numpy as np

    from ..trajectory import JointSamples

    q = np.column_stack([x, y, theta])
    keep = np.concatenate([[True], np.diff(t) > 0])         # the end sample may repeat the last time
    t, q = t[keep], q[keep]
    qd = np.gradient(q, t, axis=0)
    qdd = np.gradient(qd, t, axis=0)
    return JointSamples(t=t, q=q, qd=qd, qdd=qdd, qddd=np.gradient(qdd, t, axis=0))


def _report(path, samples: JointSamples, title: str, deg: bool, summary: dict) -> None:  # noqa: ANN001
    write_motion_report(path, samples, title=title, units=["m", "m", "deg" if deg else "rad"],
                        joint_labels=["x", "y", "θ"], summary=summary)


def _check_csv(out: str | None) -> None:
    if out is not None and not out.lower().endswith(".csv"):
        raise InvalidInput(f"`--out` {out!r}: mobile plans are written as CSV (time, x, y, θ, φ, v, ω) — "
                           "give a name ending in .csv")


def _csv(path: str, smp, deg: bool) -> None:  # noqa: ANN001
    import numpy as np

    a, unit = (1.0 / DEG, "deg") if deg else (1.0, "rad")
    header = ["time_s", "x_m", "y_m", f"theta_{unit}", f"phi_{unit}", "v_m_per_s", f"omega_{unit}_per_s"]
    tab = smp.table() * np.array([1, 1, 1, a, a, 1, a])
    buf = io.StringIO()
    np.savetxt(buf, tab, delimiter=",", header=",".join(header), comments="", fmt="%.10g")
    path.write_text(buf.getvalue(), encoding="utf-8")  # a staging file of an OutputSet


@mobile_app.command("plan")
def plan_command(
    model: Annotated[str, typer.Option("--model", help=_MODEL_HELP)] = "car",
    start: Annotated[str, typer.Option("--from", help="x,y,θ[,φ] (m, rad or --deg)")] = "0,0,0",
    goal: Annotated[str, typer.Option("--to", help="x,y,θ[,φ] (m, rad or --deg)")] = "1,0,0",
    deg: Annotated[bool, typer.Option("--deg", help="angles of --from/--to and of the CSV in degrees")] = False,
    reverse: Annotated[bool, typer.Option("--reverse", help="drive backwards")] = False,
    vmax: Annotated[float, typer.Option("--vmax", help="driving-speed bound, m/s")] = 1.0,
    yaw_rate: Annotated[float | None, typer.Option(
        "--yaw-rate", help="yaw-rate bound |θ̇|, rad/s (default 1 for unicycle, diffdrive, rhombic; none for cars)")] = None,
    steering_rate: Annotated[float | None, typer.Option(
        "--steering-rate", help="a car's steering-rate bound |φ̇|, rad/s (default 1; cars only)")] = None,
    timing: Annotated[str, typer.Option("--timing", help="uniform (s = t/T) | optimal (non-uniform s(t))")] = "uniform",
    gains: Annotated[str | None, typer.Option("--gains", help="free gains k_i[,k_f], m (default: the distance)")] = None,
    degree: Annotated[int | None, typer.Option("--degree", help="3 (cubic) or 5 (quintic, end steering imposed)")] = None,
    wheelbase: Annotated[float | None, typer.Option("--wheelbase", help="car wheelbase ℓ, m (default 0.5)")] = None,
    period: Annotated[float, typer.Option("--period", help="sample period of --out and --report, s")] = 0.01,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object (SI units, stated)")] = False,
    plot: PlotOpt = None,
    out: Annotated[str | None, typer.Option("--out", help="write the sampled motion as CSV (time, x, y, θ, φ, v, ω with units)")] = None,
    report: ReportOpt = None,
) -> None:
    """Plan a parking manoeuvre with Cartesian polynomials and time it under the bounds."""
    import numpy as np

    from ..limits import CartesianLimits
    from ..mobile import plan_trajectory

    _check_csv(out)
    outputs = motion_outputs(plot=plot, report=report, more={"--out": out})
    for option, value in (("--period", period), ("--vmax", vmax), ("--yaw-rate", yaw_rate),
                          ("--steering-rate", steering_rate)):
        if value is not None and not (np.isfinite(value) and value > 0):
            raise InvalidInput(f"`{option}` must be finite and > 0, got {value!r}")
    m = _model(model, wheelbase)
    if m.has_steering:
        steering_rate = 1.0 if steering_rate is None else steering_rate
    elif steering_rate is not None:
        raise InvalidInput(f"`--steering-rate` applies to car and car-fd, not {model!r}: bound its yaw rate with "
                           "`--yaw-rate`")
    else:
        yaw_rate = 1.0 if yaw_rate is None else yaw_rate
    qi, qf = _config("--from", start, m, deg), _config("--to", goal, m, deg)
    k = parse_floats("--gains", gains)
    traj = plan_trajectory(m, qi, qf, cartesian=CartesianLimits(linear_velocity=vmax, angular_velocity=yaw_rate),
                           steering_velocity=steering_rate, timing=timing,
                           gains=None if k is None else tuple(k), reverse=reverse, degree=degree)
    check_sample_budget(sample_count(traj.duration, period), dof=7,
                        what=f"`--period` {period:g} s over the {traj.duration:.4g} s plan",
                        hint="use a larger `--period`")
    t = np.append(np.arange(0.0, traj.duration, period), traj.duration)
    omega_bound = steering_rate if m.has_steering else yaw_rate      # ω: a car's steering rate, else the yaw rate
    smp = traj.sample(t)
    summary = traj.summary()
    with outputs:
        if out:
            _csv(outputs.path("--out"), smp, deg)
        if plot:
            from ..viz import plot_mobile_plan

            plot_mobile_plan(smp, outputs.path("--plot"), wheelbase=getattr(m, "wheelbase", 0.3),
                             title=f"{model}: {start} → {goal} (m, {'deg' if deg else 'rad'})")
        if report:
            _report(outputs.path("--report"), _pose_samples(smp.t, smp.x, smp.y, smp.theta),
                    f"{model} {'reverse ' if reverse else ''}plan, {timing} timing: {summary['duration']:.4g} s", deg,
                    {"length": f"{summary['length']:.4g} m", "max |v|": f"{summary['max_v']:.4g} m/s (bound {vmax:g})",
                     "max |ω|": f"{summary['max_omega']:.4g} rad/s (bound {omega_bound:g})"})
    if as_json:
        summary["units"] = {"duration": "s", "length": "m", "final_state": ["m", "m", "rad", "rad"],
                            "max_v": "m/s", "max_omega": "rad/s (a car's steering rate)", "max_steering": "rad"}
        typer.echo(dumps(summary))
        return
    a, u = (1.0 / DEG, "deg") if deg else (1.0, "rad")
    f = summary["final_state"]
    table = Table(title=f"{model} {'reverse ' if reverse else ''}plan, {timing} timing")
    table.add_column("quantity")
    table.add_column("value", justify="right")
    table.add_row("duration (s)", f"{summary['duration']:.6g}")
    table.add_row("length (m)", f"{summary['length']:.6g}")
    table.add_row(f"final x, y (m), θ, φ ({u})", f"{f[0]:.4g}, {f[1]:.4g}, {f[2] * a:.4g}, {f[3] * a:.4g}")
    table.add_row("max |v| (m/s)", f"{summary['max_v']:.4g}")
    table.add_row(f"max |ω| ({u}/s)", f"{summary['max_omega'] * a:.4g}")
    table.add_row(f"max |φ| ({u})", f"{summary['max_steering'] * a:.4g}")
    Console().print(table)


def _perturbation(text: str | None, seed: int) -> Perturbation:
    from ..mobile import Perturbation

    vals = {"offset": 0.0, "noise": 0.0, "slip": 0.0}
    if text:
        for item in text.split(","):
            key, sep, value = item.partition("=")
            key = key.strip()
            if not sep or key not in vals:
                raise InvalidInput(f"`--perturb` item {item!r} must be offset=…, noise=… or slip=… (e.g. offset=0.2,slip=0.05)")
            vals[key] = float(parse_floats("--perturb", value)[0])
    return Perturbation(**vals, seed=seed)


def _reference(text: str):  # noqa: ANN202
    import numpy as np

    from ..io import display_path, read_text_file
    from ..mobile import references
    from ..quoting import short_repr

    if text in _CURVES:
        return getattr(references, text)()
    path = Path(text)
    if path.suffix.lower() != ".csv":
        raise InvalidInput(f"unknown `--reference` {short_repr(text, limit=60)}; choose one of: "
                           f"{', '.join(_CURVES)} or a FILE.csv")
    shown = display_path(path, limit=60)
    body = read_text_file(path, "`--reference` file")  # missing, a directory, too large, not UTF-8
    try:
        data = np.loadtxt(io.StringIO(body), delimiter=",", skiprows=1, ndmin=2)
    except ValueError as exc:
        raise InvalidInput(f"`--reference` {shown}: not a numeric CSV with a header line (time, x, y, …): "
                           f"{short_repr(str(exc), limit=80)}") from None
    if data.shape[1] < 3:
        raise InvalidInput(f"`--reference` {shown} needs the columns time, x, y; got {data.shape[1]} column(s)")
    if data.shape[0] < 2 or not np.all(np.isfinite(data)):
        raise InvalidInput(f"`--reference` {shown} needs at least 2 rows of finite numbers")
    return references.from_samples(data[:, 0], data[:, 1], data[:, 2], name=path.name)


@mobile_app.command("track")
def track_command(
    model: Annotated[str, typer.Option("--model", help=_MODEL_HELP)] = "car",
    reference: Annotated[str, typer.Option("--reference", help="ellipse | circle | line | sinusoid | FILE.csv")] = "circle",
    offset: Annotated[float, typer.Option("--offset", help="offset b (Δ for cars) of the controlled point, m")] = 0.1,
    gains: Annotated[str, typer.Option("--gains", help="k1[,k2], 1/s")] = "2,2",
    perturb: Annotated[str | None, typer.Option("--perturb", help="offset=M,noise=SIGMA,slip=RATIO")] = None,
    seed: Annotated[int, typer.Option("--seed", help="seed of the perturbations")] = 0,
    duration: Annotated[float | None, typer.Option("--duration", help="simulated time, s (default 10, or the CSV span)")] = None,
    controller: Annotated[str, typer.Option("--controller", help="iolin | pursuit")] = "iolin",
    wheelbase: Annotated[float | None, typer.Option("--wheelbase", help="car wheelbase ℓ, m")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object (SI units, stated)")] = False,
    plot: PlotOpt = None,
    report: ReportOpt = None,
    deg: Annotated[bool, typer.Option("--deg", help="θ in degrees in the report")] = False,
) -> None:
    """Closed-loop tracking by input–output linearisation (or pure pursuit); diffdrive runs two-level control."""
    from ..mobile import DifferentialDrive, IOLinearization, PurePursuit, track, track_two_level

    outputs = motion_outputs(plot=plot, report=report,
                             inputs=[reference] if reference.lower().endswith(".csv") else [])
    m = _model(model, wheelbase)
    ref = _reference(reference)
    pert = _perturbation(perturb, seed)
    k = parse_floats("--gains", gains)
    if controller == "iolin":
        ctrl = IOLinearization(offset=offset, gains=tuple(k))
    elif controller == "pursuit":
        ctrl = PurePursuit()
    else:
        raise InvalidInput(f"unknown `--controller` {controller!r}; choose one of: iolin, pursuit")
    T = duration if duration is not None else (ref.duration or 10.0)
    if isinstance(m, DifferentialDrive) and controller == "iolin":
        res = track_two_level(m, ref, controller=ctrl, duration=T, perturbation=pert)
    else:
        res = track(m, ref, controller=ctrl, duration=T, perturbation=pert)
    s = res.summary()
    with outputs:
        if plot:
            from ..viz import plot_tracking

            plot_tracking(res, outputs.path("--plot"), title=f"{model} tracking {ref.name} (m)")
        if report:
            _report(outputs.path("--report"), _pose_samples(res.t, res.state[:, 0], res.state[:, 1], res.state[:, 2]),
                    f"{model} tracking {ref.name} with {controller}", deg,
                    {k.replace("_", " "): "never" if v is None else f"{v:.4g} {'s' if k == 'settled_time' else 'm'}"
                     for k, v in s.items()})
    if as_json:
        typer.echo(dumps({**s, "units": {"rms_error": "m", "max_error": "m", "final_error": "m",
                                         "settled_time": "s (null: never settles)"}}))
        return
    table = Table(title=escape(repr(res)))
    table.add_column("quantity")
    table.add_column("value", justify="right")
    for key, unit in (("rms_error", "m"), ("max_error", "m"), ("final_error", "m"), ("settled_time", "s")):
        v = s[key]
        table.add_row(f"{key} ({unit})", "never" if v is None else f"{v:.4g}")
    Console().print(table)
