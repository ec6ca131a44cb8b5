"""`motionstack robots`, `motionstack fk` and `motionstack ik`: the robot models at the shell.

Units at this boundary: joint values in rad and m (degrees for revolute joints with
``--deg``, mm for prismatic joints with ``--mm``); positions ``x,y,z,A,B,C`` with ZYZ Euler
angles ``R = Rz(A)·Ry(B)·Rz(C)`` in m and rad (mm with ``--mm``, deg with ``--deg``), as
PDL2 ``POSITION`` values. Every ``--json`` object states the unit of each field in
``units``; joints are numbered from 1. The robot options (``--robot``, ``--urdf``,
``--tip``, ``--limits``) are those of :mod:`motionstack.cli.robot_options`.
"""

from __future__ import annotations

import json
import warnings
from typing import TYPE_CHECKING, Annotated, Any

import typer
from rich.console import Console
from rich.table import Table

from ..errors import InvalidInput, LimitWarning
from .app import commands as new_commands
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
    show_joints,
)

if TYPE_CHECKING:
    import numpy as np

    from ..robot import Robot

# numpy, pinocchio (`motionstack.robot`) and `motionstack.spatial` are imported inside the
# functions that use them: start-up cost (`motionstack CMD --help` does not wait for them).

__all__ = ["fk", "ik", "robots"]

commands = new_commands()

_DegOpt = Annotated[bool, typer.Option("--deg", help="Revolute joint values and A,B,C angles in degrees.")]
_MmOpt = Annotated[bool, typer.Option("--mm", help="Positions x,y,z and prismatic joint values in millimetres.")]
_JsonOpt = Annotated[bool, typer.Option("--json", help="Print JSON instead of a table.")]
_FrameHelp = "as x,y,z,A,B,C (same units as the pose; ZYZ angles)."
_BaseOpt = Annotated[str | None, typer.Option("--base", help=f"$BASE: the robot base in the world, {_FrameHelp}")]
_ToolOpt = Annotated[str | None, typer.Option("--tool", help=f"$TOOL: the TCP on the flange, {_FrameHelp}")]


def _position(option: str, text: str, mm: bool, deg: bool) -> np.ndarray:
    import numpy as np

    x = parse_floats(option, text)
    if x is None or x.size != 6:
        n = 0 if x is None else x.size
        raise InvalidInput(f"`{option}` needs 6 comma-separated values x,y,z,A,B,C, got {n}")
    return np.concatenate([x[:3] * (1e-3 if mm else 1.0), x[3:] * (DEG if deg else 1.0)])


def _robot(robot: str | None, urdf, tip, limits, payload: str | None, lock: str | None, base: str | None,
           tool: str | None, mm: bool, deg: bool) -> Robot:
    from ..spatial import position_to_pose

    r = load_robot_options(robot, urdf, tip, limits, payload=payload, lock=lock)
    if base is not None:
        r = r.with_base(position_to_pose(_position("--base", base, mm, deg)))
    if tool is not None:
        r = r.with_tool(position_to_pose(_position("--tool", tool, mm, deg)))
    return r


def _show_position(T: np.ndarray, mm: bool, deg: bool) -> dict[str, float]:
    import numpy as np

    from ..spatial import pose_to_position

    x = pose_to_position(T)
    x = np.concatenate([x[:3] * (1e3 if mm else 1.0), x[3:] / (DEG if deg else 1.0)])
    return {k: round(float(v), 9) for k, v in zip(("x", "y", "z", "A", "B", "C"), x, strict=True)}


def _position_units(mm: bool, deg: bool) -> dict[str, str]:
    length, angle = ("mm" if mm else "m"), ("deg" if deg else "rad")
    return {"x": length, "y": length, "z": length, "A": angle, "B": angle, "C": angle}


def _si_units(r: Robot, per: str = "") -> list[str]:
    return [("rad" if t == "revolute" else "m") + per for t in r.joint_types]


def _dumps(payload: Any) -> str:
    return json.dumps(payload, indent=2, allow_nan=False)


def _model_row(r: Robot) -> dict[str, Any]:

    lim = r.limits

    def values(a: np.ndarray | None, digits: int) -> list[float] | None:
        return None if a is None else [round(float(v), digits) for v in a]

    return {
        "name": r.name,
        "dof": r.dof,
        "joints": "".join("R" if t == "revolute" else "P" for t in r.joint_types),
        "joint_names": list(r.joint_names),
        "reach_m": round(r.reach(), 3),
        "closed_form_ik": None if r.closed_form is None else r.closed_form.family,
        "dynamics": r.has_dynamics,
        "position_min": values(lim.position_min, 4),
        "position_max": values(lim.position_max, 4),
        "velocity": values(lim.velocity, 3),
        "acceleration": values(lim.acceleration, 3),
        "jerk": values(lim.jerk, 3),
        "assumed_limits": list(r.assumed_limits),
        "home": values(r.home, 6),
        "torque": values(lim.torque, 1),
        "payload": None if r.payload is None else {"mass": r.payload.mass, "com": r.payload.com.tolist()},
        "description": r.description,
        "units": {"reach_m": "m", "position_min": _si_units(r), "position_max": _si_units(r), "home": _si_units(r),
                  "velocity": _si_units(r, "/s"), "acceleration": _si_units(r, "/s^2"), "jerk": _si_units(r, "/s^3"),
                  "torque": ["N*m" if t == "revolute" else "N" for t in r.joint_types]},
    }


@commands.command()
def robots(
    robot: RobotOpt = None,
    urdf: UrdfOpt = None,
    tip: TipOpt = None,
    limits: LimitsOpt = None,
    payload: PayloadOpt = None,
    lock: LockOpt = None,
    as_json: _JsonOpt = False,
) -> None:
    """List the robot models: joints, reach, limits (assumed ones marked), solvers.

    Without options: every built-in model. With --robot NAME or --urdf FILE [--tip LINK]
    [--limits FILE]: that robot only, with the limits it would run with. These robot
    options are the same for every command that takes a robot: --robot NAME (a built-in
    model), --urdf FILE with --tip LINK (the flange; default: the obvious tool frame),
    --limits FILE (YAML {velocity: [...], acceleration: [...], jerk: [...], torque: [...]},
    SI, one value per joint, any field optional, replacing the model's values).
    """
    import numpy as np

    from ..robot import ROBOT_NAMES

    if robot is None and urdf is None:
        if tip is not None or limits is not None or payload is not None or lock is not None:
            raise InvalidInput("`--tip`, `--limits`, `--payload` and `--lock` need the robot they apply to: `--robot NAME` or "
                               "`--urdf FILE`")
        with warnings.catch_warnings():     # assumed limits are listed, marked "(assumed)"
            warnings.simplefilter("ignore", LimitWarning)
            models = [load_robot_options(name) for name in ROBOT_NAMES]
    else:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", LimitWarning)
            models = [load_robot_options(robot, urdf, tip, limits, payload=payload, lock=lock)]
    rows = [_model_row(r) for r in models]
    if as_json:
        typer.echo(_dumps(rows))
        return
    title = "built-in robot models" if len(models) > 1 else f"robot {models[0].name}"
    table = Table(title=f"{title} (ranges in deg for R joints, m for P; limits in rad or m based SI)")
    for col in ("name", "dof", "joints", "reach (m)", "closed-form IK", "dynamics", "range", "v max", "a max",
                "τ max (N·m, N)"):
        table.add_column(col)
    for row, r in zip(rows, models, strict=True):
        types = r.joint_types

        def deg(v: float, t: str) -> str:
            return f"{np.degrees(v):.0f}" if t == "revolute" else f"{v:.3f}"

        rng = " ".join(f"[{deg(a, t)},{deg(b, t)}]" for a, b, t in zip(row["position_min"], row["position_max"], types, strict=True))
        vel = "—" if row["velocity"] is None else " ".join(f"{v:g}" for v in row["velocity"])
        acc = "—" if row["acceleration"] is None else " ".join(f"{v:.4g}" for v in row["acceleration"])
        if "acceleration" in row["assumed_limits"]:
            acc += " (assumed)"
        tau = "—" if row["torque"] is None else " ".join(f"{v:g}" for v in row["torque"])
        table.add_row(row["name"], str(row["dof"]), row["joints"], f"{row['reach_m']:.3f}",
                      row["closed_form_ik"] or "numeric only", "yes" if row["dynamics"] else "no", rng, vel, acc, tau)
    Console(width=200).print(table)


@commands.command()
def fk(
    q: Annotated[str, typer.Option("--q", help="Joint values j1,…,jn (rad and m; --deg, --mm).")],
    robot: RobotOpt = None,
    urdf: UrdfOpt = None,
    tip: TipOpt = None,
    limits: LimitsOpt = None,
    payload: PayloadOpt = None,
    lock: LockOpt = None,
    deg: _DegOpt = False,
    mm: _MmOpt = False,
    base: _BaseOpt = None,
    tool: _ToolOpt = None,
    as_json: _JsonOpt = False,
) -> None:
    """Forward kinematics: the TCP pose as x,y,z,A,B,C and as a 4×4 transform (m).

    The robot: --robot NAME or --urdf FILE [--tip LINK], optionally --limits FILE (see
    `motionstack robots --help`).
    """
    r = _robot(robot, urdf, tip, limits, payload, lock, base, tool, mm, deg)
    qv = joint_values("--q", q, r, deg=deg, mm=mm)
    T = r.fk(qv)
    inside = bool(r.within_limits(qv))
    shown, units = show_joints(qv, r, deg=deg, mm=mm)
    out = {"robot": r.name, "q": shown, "position": _show_position(T, mm, deg),
           "T": [[round(float(v), 12) for v in row] for row in T], "within_limits": inside,
           "units": {"q": units, "position": _position_units(mm, deg), "T": "m (translation; rotation unitless)"}}
    if not inside:
        from ..robot import violations_summary

        typer.echo("motionstack: warning: q is outside the joint limits: " + violations_summary(r.limit_violations(qv)),
                   err=True)
    if as_json:
        typer.echo(_dumps(out))
        return
    typer.echo(f"{r.name} TCP pose ({'mm' if mm else 'm'}, {'deg' if deg else 'rad'}; ZYZ A,B,C):")
    typer.echo("  " + "  ".join(f"{k}={v:.6f}" for k, v in out["position"].items()))
    typer.echo("T_world_tcp (m):")
    for row in T:
        typer.echo("  [" + "  ".join(f"{v: .9f}" for v in row) + "]")


@commands.command()
def ik(
    pose: Annotated[str, typer.Option("--pose", help="Target x,y,z,A,B,C (m and rad; --mm, --deg).")],
    robot: RobotOpt = None,
    urdf: UrdfOpt = None,
    tip: TipOpt = None,
    limits: LimitsOpt = None,
    payload: PayloadOpt = None,
    lock: LockOpt = None,
    deg: _DegOpt = False,
    mm: _MmOpt = False,
    config: Annotated[str | None, typer.Option("--config", help="Configuration flags, e.g. 'S E W' or 'left,down'.")] = None,
    seed: Annotated[str | None, typer.Option("--seed", help="Seed joints j1,…,jn: use the numeric solver from here.")] = None,
    base: _BaseOpt = None,
    tool: _ToolOpt = None,
    as_json: _JsonOpt = False,
) -> None:
    """Inverse kinematics: every closed-form solution with its flags (or numeric with --seed).

    The robot: --robot NAME or --urdf FILE [--tip LINK], optionally --limits FILE (see
    `motionstack robots --help`).
    """
    from ..spatial import position_to_pose

    r = _robot(robot, urdf, tip, limits, payload, lock, base, tool, mm, deg)
    T = position_to_pose(_position("--pose", pose, mm, deg))
    rows = []
    units: list[str] = show_joints(r.home, r, deg=deg, mm=mm)[1]
    if seed is not None:
        if config is not None:
            raise InvalidInput("`--config` selects closed-form branches; it cannot be combined with `--seed`")
        res = r.ik_numeric(T, joint_values("--seed", seed, r, deg=deg, mm=mm))
        qv = res.unwrap()
        cfg = r.configuration(qv) if r.closed_form is not None else None
        rows.append({"q": show_joints(qv, r, deg=deg, mm=mm)[0], "config": None if cfg is None else str(cfg),
                     "pdl2": None if cfg is None else cfg.pdl2, "singular": None,
                     "position_error_m": res.position_error, "orientation_error_rad": res.orientation_error,
                     "solver": f"numeric ({res.iterations} iterations, {res.restarts} restarts)"})
    else:
        sols = r.ik(T, config=config)
        sols.unwrap()  # no solution: the one-line Unreachable with the reason
        for s in sols:
            rows.append({"q": show_joints(s.q, r, deg=deg, mm=mm)[0], "config": str(s.config), "pdl2": s.config.pdl2,
                         "singular": s.singular, "position_error_m": s.position_error,
                         "orientation_error_rad": s.orientation_error, "solver": "closed form"})
    if as_json:
        typer.echo(_dumps({"robot": r.name, "solutions": rows,
                           "units": {"q": units, "pose": _position_units(mm, deg), "position_error_m": "m",
                                     "orientation_error_rad": "rad"}}))
        return
    table = Table(title=f"{r.name}: {len(rows)} solution(s), joints in {', '.join(dict.fromkeys(units))}")
    for col in ("#", "config", "PDL2", "q", "singular", "pos. err (m)"):
        table.add_column(col)
    for i, row in enumerate(rows, 1):
        q_text = ", ".join(f"{v:.4f}" for v in row["q"])
        sing = "—" if row["singular"] is None else ("yes" if row["singular"] else "no")
        table.add_row(str(i), row["config"] or "—", row["pdl2"] if row["pdl2"] is not None else "—",
                      q_text, sing, f"{row['position_error_m']:.1e}")
    Console(width=160).print(table)
