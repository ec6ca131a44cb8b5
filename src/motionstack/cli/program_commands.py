"""`motionstack teach`: record a position by showing — the FK pose of a joint configuration.

Teach-by-showing without a pendant: give the joint values the robot would be jogged to,
and the TCP pose they reach (mm, ZYZ degrees) is written under a name in a positions
file, with the configuration string of that branch, ready for ``MOVE TO name``.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from ..errors import InvalidInput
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

# numpy and the motion modules (io, program) are imported inside the functions that use them:
# start-up cost (`motionstack CMD --help` does not wait for them).

__all__ = ["teach"]

commands = new_commands()


def _configuration_string(robot, q: np.ndarray) -> str | None:
    """PDL2 letters of the branch (``'S W'``), or its words when every flag is the default."""
    if robot.closed_form is None:
        return None
    cfg = robot.configuration(q)
    return cfg.pdl2 or str(cfg)


@commands.command()
def teach(
    q: Annotated[str, typer.Option("--q", help="Joint values j1,…,jn (rad and m; --deg, --mm).")],
    name: Annotated[str, typer.Option("--name", help="Entry name, e.g. feeder (letters, digits, _).")],
    file: Annotated[Path, typer.Option("--file", help="Positions file (YAML); created if missing, other entries kept.")],
    robot: RobotOpt = None,
    urdf: UrdfOpt = None,
    tip: TipOpt = None,
    limits: LimitsOpt = None,
    payload: PayloadOpt = None,
    lock: LockOpt = None,
    deg: Annotated[bool, typer.Option("--deg", help="Revolute joint values in degrees.")] = False,
    mm: Annotated[bool, typer.Option("--mm", help="Prismatic joint values in millimetres.")] = False,
    joints: Annotated[bool, typer.Option("--joints", help="Record the joint values (a JOINTPOS) instead of the pose.")] = False,
) -> None:
    """Record the TCP pose reached at joint values --q under --name in --file (atomic write).

    The robot: --robot NAME or --urdf FILE [--tip LINK], optionally --limits FILE (see
    `motionstack robots --help`).
    """
    from ..io import save_position
    from ..program import JointTarget, PoseTarget
    from ..robot import violations_summary

    r = load_robot_options(robot, urdf, tip, limits, payload=payload, lock=lock)
    qv = joint_values("--q", q, r, deg=deg, mm=mm)
    if not r.within_limits(qv):
        raise InvalidInput(
            "`--q` is outside the joint limits: " + violations_summary(r.limit_violations(qv))
            + " — teach a configuration the robot can reach"
        )
    if joints:
        value: PoseTarget | JointTarget = JointTarget(q=qv, name=name)
    else:
        value = PoseTarget(T=r.fk(qv), config=_configuration_string(r, qv), name=name)
    line = save_position(file, name, value, joint_types=r.joint_types)
    typer.echo(f"taught `{name}` on {r.name} → {file}")
    typer.echo(f"  {line}")
