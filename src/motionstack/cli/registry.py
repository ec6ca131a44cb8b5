"""Every ``motionstack`` command: its name, the module that defines it, its one-line help.

The top-level ``--help`` is written from this table alone, and a command's module is
imported only when that command runs or shows its own help (:class:`~.lazy_group.LazyGroup`).
A command module keeps its top level light (typer, stdlib, small ``cli`` helpers) and
imports what it computes with inside the command. ``tests/cli/test_startup.py`` checks
that each entry's module defines the command and that ``help`` is its first docstring line.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["COMMANDS", "CommandEntry", "entry"]


@dataclass(frozen=True, slots=True)
class CommandEntry:
    """One command: ``name`` is defined by the :class:`typer.Typer` ``attribute`` of ``module``.

    A plain command is looked up by its name among that Typer's commands; a ``group`` is
    the Typer itself (``motionstack mobile …``).
    """

    name: str
    module: str
    help: str
    attribute: str = "commands"
    group: bool = False


_PACKAGE = __name__.rpartition(".")[0]


def _entry(name: str, module: str, help: str, **kw: object) -> CommandEntry:
    return CommandEntry(name, f"{_PACKAGE}.{module}", help, **kw)  # type: ignore[arg-type]


#: In the order of ``motionstack --help``.
COMMANDS: tuple[CommandEntry, ...] = (
    _entry("batch", "batch_command",
           "Run every job of JOBS (each a motionstack command line) and record each result as it finishes."),
    _entry("move", "cartesian_commands",
           "Plan a Cartesian motion, invert it on the robot every --period and micro-interpolate to --micro-period."),
    _entry("interpolate", "interpolate_command",
           "Interpolate knots with one of the multi-point methods [Rocco, pp. 63–82], [Niku, §5.5]."),
    _entry("plan", "plan_command", "Plan a certified collision-free path from the scene's start to its goal."),
    _entry("teach", "program_commands",
           "Record the TCP pose reached at joint values --q under --name in --file (atomic write)."),
    _entry("retime", "retime_command",
           "Time-optimal timing of a waypoint path (TOPP-RA, verified at every 1 ms sample)."),
    _entry("robots", "robot_commands",
           "List the robot models: joints, reach, limits (assumed ones marked), solvers."),
    _entry("fk", "robot_commands",
           "Forward kinematics: the TCP pose as x,y,z,A,B,C and as a 4×4 transform (m)."),
    _entry("ik", "robot_commands",
           "Inverse kinematics: every closed-form solution with its flags (or numeric with --seed)."),
    _entry("run", "run_command",
           "Run PROGRAM on a robot model: trajectories, 1 ms samples, checks, controller simulation."),
    _entry("profile", "timing_commands",
           "One joint: time a point-to-point law by a duration or as fast as the limits allow."),
    _entry("ptp", "timing_commands",
           "Several joints: start and stop together; the slowest joint sets the duration."),
    _entry("mobile", "mobile_commands", "Wheeled mobile robots: accessibility, flat-output planning, tracking.",
           attribute="mobile_app", group=True),
    _entry("optimize", "optimize_commands", "Pose-trajectory optimisation on the pose ruled surface [ZhaChen].",
           attribute="optimize_app", group=True),
    _entry("polish", "polish_commands",
           "Robotic polishing [ZhaChen, §7]: template fitting and path generation.",
           attribute="polish_app", group=True),
)

_BY_NAME = {e.name: e for e in COMMANDS}


def entry(name: str) -> CommandEntry | None:
    """The registry entry of command ``name`` (None: no such command)."""
    return _BY_NAME.get(name)
