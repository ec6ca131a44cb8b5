"""Running a robot program off-line: the whole controller chain of [Rocco, pp. 95–97].

program text → parse → interpret (against positions and simulated I/O) → motion
instructions → trajectory generator (joint laws; Cartesian lines/arcs inverted at the
generator rate) → fly-by blending → 1 ms samples → verification (joint position, velocity,
acceleration at every sample; torques by inverse dynamics) → axis-controller simulation →
:class:`~motionstack.execute.RunResult`. This module loads the inputs (program, positions,
I/O script, start) and hands the interpreter to :func:`~motionstack.execute.execute_instructions`.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ..errors import InvalidInput
from ..io import companion_files, load_io_script, load_positions, load_program
from ..program import SimulatedIO, interpret
from ..program.instructions import JointTarget, PoseTarget, SourceRef
from ..robot import Robot
from .executor import execute_instructions
from .path_motion import PathMotion
from .results import RunResult, Sink
from .settings import ExecutionSettings
from .start import StartSpec, start_configuration

__all__ = ["execute_path", "run_program"]

Positions = Mapping[str, PoseTarget | JointTarget]


def _positions(positions: str | os.PathLike[str] | Positions | None, robot: Robot) -> dict[str, Any]:
    if positions is None:
        return {}
    if isinstance(positions, Mapping):
        return dict(positions)
    return load_positions(positions, joint_types=robot.joint_types)


def _io(io: str | os.PathLike[str] | SimulatedIO | Mapping[str, Any] | None) -> SimulatedIO:
    if io is None:
        return SimulatedIO()
    if isinstance(io, SimulatedIO):
        return io
    if isinstance(io, Mapping):
        return SimulatedIO.from_dict(dict(io))
    return load_io_script(io)


def run_program(
    program: str | os.PathLike[str],
    robot: Robot,
    *,
    positions: str | os.PathLike[str] | Positions | None = None,
    io: str | os.PathLike[str] | SimulatedIO | Mapping[str, Any] | None = None,
    cycles: int = 1,
    dialect: str | None = None,
    settings: ExecutionSettings | None = None,
    start: StartSpec = "home",
    sink: Sink | None = None,
    scene: Any | None = None,
) -> RunResult:
    """Parse, interpret and execute a robot program on ``robot``, proving it feasible.

    Every motion is planned (joint laws, Cartesian lines/arcs inverted at 10 ms),
    micro-interpolated to 1 ms, checked against the joint position, velocity,
    acceleration and (with a dynamic model) torque limits at every sample, and tracked by
    the simulated axis controllers.

    Parameters
    ----------
    program : str or path-like
        Program file (``.pdl`` PDL2 / ``.al`` AL) or program text (then give ``dialect``).
    robot : Robot
        The arm; needs joint velocity and acceleration limits.
    positions : path-like or mapping, optional
        The positions file (YAML; prismatic joint values in mm) or an already-loaded
        ``{name: PoseTarget | JointTarget}`` mapping (SI). Default for a program file:
        ``STEM_positions.yaml`` beside it, if it exists (:func:`motionstack.io.companion_files`);
        pass ``{}`` for none.
    io : path-like, SimulatedIO or mapping, optional
        Scripted digital inputs (the YAML form of :mod:`motionstack.program.simulated_io`);
        unlisted inputs read OFF. Default for a program file: ``STEM_io.yaml`` beside it, if
        it exists; pass ``{}`` for none.
    cycles : int
        Repetitions of a ``BEGIN CYCLE`` body, ≥ 1.
    dialect : {'pdl2', 'al'}, optional
        Needed when ``program`` is text; a file's extension decides otherwise.
    settings : ExecutionSettings, optional
        Periods, default Cartesian limits (``$LIN_SPD`` 0.5 m/s), controller law and bandwidth.
    start : str or array_like
        Where the robot stands before the first motion: ``'home'`` (default,
        ``robot.home``), a position name from ``positions``, joint values (rad, m), or
        ``'first'`` (the old rule: the robot stands at the first destination, so the first
        motion takes no time).
    sink : callable, optional
        Stream the run: ``sink(chunk)`` receives the verified and tracked samples as
        :class:`~motionstack.execute.RunChunk` s of at most ``settings.chunk_samples``,
        in time order, and memory stays bounded however many cycles run. The result then
        holds the summary (events, cycle times, peaks, tracking error — the same values as
        without a sink) but no sample arrays (``samples``, ``torque``, ``controller`` are
        None). Without a sink the whole run is kept, within ``settings.max_samples``.
    scene : Scene or path-like, optional
        A :class:`motionstack.plan.Scene` (or scene file) for ``robot`` — or a C-space
        scene of its joints: every 1 ms sample is checked for collision with its
        obstacles, and the first contact is a :class:`ProgramError` naming the time, the
        robot body and the obstacle.

    Returns
    -------
    RunResult
        1 ms samples, torques, controller simulation (unless streamed), event log with
        program lines, cycle times, peak fractions of the limits (``None`` where unknown),
        tracking error.

    Raises
    ------
    ProgramError
        Syntax, names, unreachable or out-of-range targets, limit violations, controller
        divergence, I/O waits that time out, collisions with the ``scene`` — always with
        the program line and column.
    InvalidInput
        Bad arguments (``cycles``, ``robot``, ``start``, ``sink``), missing files, malformed
        positions or I/O files, or cycles × samples beyond the sample budget (the message
        says how many would be needed: run fewer cycles, stream with ``sink``, or raise
        ``settings.max_samples``).

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.program.instructions import JointTarget
    >>> from motionstack.robot import load
    >>> puma = load("puma560")
    >>> text = "PROGRAM demo\\nVAR\\n  a, b : JOINTPOS\\nBEGIN\\n  MOVE TO a\\n  MOVE TO b\\nEND demo\\n"
    >>> res = run_program(text, puma, dialect="pdl2", start=np.zeros(6),
    ...                   positions={"a": JointTarget(np.array([0.2, -0.5, 0.3, 0.0, 0.6, 0.0])),
    ...                              "b": JointTarget(np.array([0.6, -0.3, 0.2, 0.2, 0.8, 0.1]))})
    >>> len(res.segments), res.peaks["velocity"] <= 1.0, res.tracking_error["max"] < 1e-2
    (2, True, True)
    """
    if isinstance(cycles, bool) or not isinstance(cycles, int) or cycles < 1:
        raise InvalidInput(f"`cycles` must be a positive integer, got {cycles!r}")
    if not isinstance(robot, Robot):
        raise InvalidInput(f"`robot` must be a motionstack Robot, got {type(robot).__name__}")
    prog = load_program(program, dialect=dialect)
    if isinstance(program, str | os.PathLike) and "\n" not in str(program) and Path(program).is_file():
        found = companion_files(program)
        positions = found.positions if positions is None else positions
        io = found.io if io is None else io
    pos = _positions(positions, robot)
    sim = _io(io)
    q_start = start_configuration(robot, start, pos)
    return execute_instructions(
        lambda clock: interpret(prog, positions=pos, io=sim, clock=clock, cycles=cycles, joint_types=robot.joint_types),
        robot, sim, settings, start="first" if q_start is None else q_start, sink=sink,
        cycles=cycles if getattr(prog, "cycle", False) else 1, scene=scene,
    )


def execute_path(
    robot: Robot,
    path: Any,
    settings: ExecutionSettings | None = None,
    *,
    start: StartSpec = "first",
    scene: Any | None = None,
    sink: Sink | None = None,
    source: SourceRef | None = None,
) -> RunResult:
    """Execute a planned joint path like a program motion, proving it feasible.

    Parameters
    ----------
    robot : Robot
        Needs joint velocity and acceleration limits.
    path : array_like (n, dof) or PlanResult
        The waypoints (rad, m), e.g. ``plan(scene, …).path``.
    settings : ExecutionSettings, optional
        As for :func:`~motionstack.execute.run_program` (``dynamics`` retimes the path's
        edges where torques saturate, along the same straight edges).
    start : {'first', 'home'} or array_like
        Where the robot stands: the path's first waypoint (default), its home, or joint
        values — the path must start there.
    scene : Scene or path-like, optional
        Check every controller sample for collision with the scene's obstacles
        (:class:`~motionstack.execute.collision_watch.CollisionWatch`).
    sink : callable, optional
        Stream the verified chunks (see :func:`~motionstack.execute.run_program`).
    source : SourceRef, optional
        Where events and errors point (line 1 by default).

    Returns
    -------
    RunResult

    Raises
    ------
    ProgramError
        A limit violation, a collision, controller divergence, or a path that does not
        start where the robot stands — at ``source``.
    InvalidInput
        Malformed waypoints, settings or scene; a plan result without an exact path
        (:class:`~motionstack.PlanningFailed`).

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.robot import load
    >>> arm = load("puma560")
    >>> path = [[0.0, -0.5, 0.3, 0.0, 0.8, 0.0], [0.4, -0.4, 0.3, 0.0, 0.8, 0.0], [0.4, -0.2, 0.1, 0.2, 0.9, 0.0]]
    >>> res = execute_path(arm, path)
    >>> [e.kind for e in res.events], res.peaks["velocity"] <= 1.0
    (['move_start', 'move_end'], True)
    """
    motion = PathMotion(path) if source is None else PathMotion(path, source=source)
    return execute_instructions(lambda clock: [motion], robot, SimulatedIO(), settings, start=start, scene=scene,
                                sink=sink)
