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
from ..program import JointTarget, PoseTarget, SimulatedIO, SourceRef, ast, interpret, parse
from ..robot import Robot
from .executor import execute_instructions
from .path_motion import PathMotion
from .results import RunResult, Sink
from .settings import ExecutionSettings
from .start import StartSpec, start_configuration

__all__ = ["execute_path", "run_program", "run_program_file"]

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
    robot: Robot,
    text: str,
    *,
    language: str | None = None,
    positions: Positions | str | os.PathLike[str] | None = None,
    io: str | os.PathLike[str] | SimulatedIO | Mapping[str, Any] | None = None,
    cycles: int = 1,
    settings: ExecutionSettings | None = None,
    start: StartSpec = "home",
    sink: Sink | None = None,
    scene: Any | None = None,
) -> RunResult:
    """Parse, interpret and execute program text on ``robot``, proving it feasible.

    Every motion is planned (joint laws, Cartesian lines/arcs inverted at 10 ms),
    micro-interpolated to 1 ms, checked against the joint position, velocity,
    acceleration and (with a dynamic model) torque limits at every sample, and tracked by
    the simulated axis controllers. A program file is run by :func:`run_program_file`.

    Parameters
    ----------
    robot : Robot
        The arm; needs joint velocity and acceleration limits.
    text : str
        The program text (never a file name).
    language : str, optional
        A registered language's name (``"pdl2"``, ``"al"``;
        :data:`motionstack.program.LANGUAGES`); default: told from the text
        (:func:`motionstack.program.detect_language`).
    positions : mapping or path-like, optional
        ``{name: PoseTarget | JointTarget}`` (SI), or a positions file (YAML; prismatic
        joint values in mm). Default: none.
    io : SimulatedIO, mapping or path-like, optional
        Scripted digital inputs (the YAML form of :mod:`motionstack.program.simulated_io`,
        or its file); unlisted inputs read OFF. Default: all inputs read OFF.
    cycles : int
        Repetitions of a ``BEGIN CYCLE`` body, ≥ 1.
    settings : ExecutionSettings, optional
        Periods, default Cartesian limits (``$LIN_SPD`` 0.5 m/s), controller law and bandwidth.
    start : str or array_like
        Where the robot stands before the first motion: ``'home'`` (default,
        ``robot.home``), a position name from ``positions``, joint values (rad, m), or
        ``'first'`` (the robot stands at the first destination, so the first motion takes
        no time).
    sink : callable, optional
        Stream the run: ``sink(chunk)`` receives the verified and tracked samples as
        :class:`~motionstack.execute.RunChunk` s of at most ``settings.chunk_samples``,
        in time order, and memory stays bounded however many cycles run. The result then
        holds the summary (events, cycle times, peaks, tracking error — the same values as
        without a sink) but no sample arrays. Without a sink the whole run is kept,
        within ``settings.max_samples``.
    scene : Scene or path-like, optional
        A :class:`motionstack.plan.Scene` (or scene file) for ``robot`` — or a C-space
        scene of its joints: every 1 ms sample is checked for collision with its
        obstacles, and the first contact is a :class:`~motionstack.ProgramError` naming
        the time, the robot body and the obstacle.

    Returns
    -------
    RunResult
        1 ms samples, torques, controller simulation (unless streamed), event log with
        program lines, cycle times, peaks, tracking error.

    Raises
    ------
    ProgramError
        Syntax, names, types and missing positions, with ``location`` (line, column,
        caret context). An error raised while a line runs keeps its class and is also a
        located ``ProgramError``: :class:`~motionstack.Unreachable` (a pose out of
        reach), :class:`~motionstack.LimitViolation` (a destination outside the joint
        range, a limit exceeded at a sample, a controller that diverges, a duration too
        short for the limits), :class:`~motionstack.InvalidInput` (a wait or motion
        beyond the sample budget); an I/O wait that times out and a collision with the
        ``scene`` are plain located ``ProgramError`` s.
    InvalidInput
        Bad arguments (``robot``, ``text``, ``language``, ``cycles``, ``start``,
        ``sink``), malformed positions or I/O, or cycles × samples beyond the sample
        budget (the message says how many would be needed: run fewer cycles, stream with
        ``sink``, or raise ``settings.max_samples``).

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.program.instructions import JointTarget
    >>> from motionstack.robot import load_robot
    >>> puma = load_robot("puma560")
    >>> text = "PROGRAM demo\\nVAR\\n  a, b : JOINTPOS\\nBEGIN\\n  MOVE TO a\\n  MOVE TO b\\nEND demo\\n"
    >>> res = run_program(puma, text, start=np.zeros(6),
    ...                   positions={"a": JointTarget(np.array([0.2, -0.5, 0.3, 0.0, 0.6, 0.0])),
    ...                              "b": JointTarget(np.array([0.6, -0.3, 0.2, 0.2, 0.8, 0.1]))})
    >>> len(res.segments), res.peak_fraction("velocity") <= 1.0, res.tracking_error["max"] < 1e-2
    (2, True, True)
    """
    _check_run(robot, cycles)
    if not isinstance(text, str):
        raise InvalidInput(f"`text` must be the program text (str), got {type(text).__name__}; "
                           "run a program file with run_program_file(robot, path)")
    try:
        prog = parse(text, language=language)
    except InvalidInput as exc:
        if language is None and "\n" not in text.strip() and Path(text.strip()).suffix:
            raise InvalidInput(f"{exc} — `text` {text.strip()[:80]!r} reads like a file name: run a program "
                               "file with run_program_file(robot, path)") from None
        raise
    return _run(robot, prog, positions=positions, io=io, cycles=cycles, settings=settings, start=start,
                sink=sink, scene=scene)


def run_program_file(
    robot: Robot,
    path: str | os.PathLike[str],
    *,
    language: str | None = None,
    positions: Positions | str | os.PathLike[str] | None = None,
    io: str | os.PathLike[str] | SimulatedIO | Mapping[str, Any] | None = None,
    cycles: int = 1,
    settings: ExecutionSettings | None = None,
    start: StartSpec = "home",
    sink: Sink | None = None,
    scene: Any | None = None,
) -> RunResult:
    """Read, parse, interpret and execute a program file on ``robot`` (:func:`run_program` for text).

    Parameters
    ----------
    robot : Robot
        The arm; needs joint velocity and acceleration limits.
    path : path-like
        The program file, read by :func:`motionstack.io.load_program`.
    language : str, optional
        A registered language's name; default: by the file's extension (``.pdl``,
        ``.pdl2`` → pdl2, ``.al`` → al).
    positions : mapping or path-like, optional
        As for :func:`run_program`. Default: ``STEM_positions.yaml`` beside the program,
        if it exists (:func:`motionstack.io.companion_files`); pass ``{}`` for none.
    io : SimulatedIO, mapping or path-like, optional
        As for :func:`run_program`. Default: ``STEM_io.yaml`` beside the program, if it
        exists; pass ``{}`` for none.
    cycles, settings, start, sink, scene
        As for :func:`run_program`.

    Returns
    -------
    RunResult

    Raises
    ------
    ProgramError
        As for :func:`run_program`; locations name the file.
    InvalidInput
        As for :func:`run_program`, and a missing or unreadable file, or an extension no
        registered language has (without ``language``).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import numpy as np
    >>> from motionstack.program import JointTarget
    >>> from motionstack.robot import load_robot
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "two.al"
    >>> _ = f.write_text("move ARM to A;\\nmove ARM to B;\\n", encoding="utf-8")
    >>> frames = {"A": JointTarget(np.array([0.2, -0.5, 0.3, 0.0, 0.6, 0.0])),
    ...           "B": JointTarget(np.array([0.6, -0.3, 0.2, 0.2, 0.8, 0.1]))}
    >>> res = run_program_file(load_robot("puma560"), f, positions=frames, start=np.zeros(6))
    >>> [e.line for e in res.events if e.kind == "move_start"]
    [1, 2]
    """
    _check_run(robot, cycles)
    prog = load_program(path, language=language)
    found = companion_files(path)
    return _run(robot, prog, positions=found.positions if positions is None else positions,
                io=found.io if io is None else io, cycles=cycles, settings=settings, start=start, sink=sink,
                scene=scene)


def _check_run(robot: Robot, cycles: int) -> None:
    if not isinstance(robot, Robot):
        raise InvalidInput(f"`robot` must be a motionstack Robot, got {type(robot).__name__}")
    if isinstance(cycles, bool) or not isinstance(cycles, int) or cycles < 1:
        raise InvalidInput(f"`cycles` must be a positive integer, got {cycles!r}")


def _run(robot: Robot, prog: ast.Program, *, positions: Positions | str | os.PathLike[str] | None,
         io: str | os.PathLike[str] | SimulatedIO | Mapping[str, Any] | None, cycles: int,
         settings: ExecutionSettings | None, start: StartSpec, sink: Sink | None, scene: Any | None) -> RunResult:
    """Execute a parsed program (the shared part of :func:`run_program` and :func:`run_program_file`)."""
    pos = _positions(positions, robot)
    sim = _io(io)
    q_start = start_configuration(robot, start, positions=pos)
    return execute_instructions(
        robot,
        lambda clock: interpret(prog, positions=pos, io=sim, clock=clock, cycles=cycles, joint_types=robot.joint_types),
        io=sim, settings=settings, start="first" if q_start is None else q_start, sink=sink,
        cycles=cycles if prog.cycle else 1, scene=scene,
    )


def execute_path(
    robot: Robot,
    path: Any,
    *,
    settings: ExecutionSettings | None = None,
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
        The program statement the path runs for: errors are then located there and
        events carry its line. By default none: a path from no program gives errors
        without a location and events without a line.

    Returns
    -------
    RunResult

    Raises
    ------
    LimitViolation
        A limit exceeded at a sample, or a controller that diverges.
    InvalidInput
        Malformed waypoints, settings or scene; a path that does not start where the
        robot stands.
    PlanningFailed
        A plan result without an exact path.
    ProgramError
        A collision with the ``scene``. With ``source`` every error above is also a
        :class:`~motionstack.ProgramError` located there.

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.robot import load_robot
    >>> arm = load_robot("puma560")
    >>> path = [[0.0, -0.5, 0.3, 0.0, 0.8, 0.0], [0.4, -0.4, 0.3, 0.0, 0.8, 0.0], [0.4, -0.2, 0.1, 0.2, 0.9, 0.0]]
    >>> res = execute_path(arm, path)
    >>> [e.kind for e in res.events], res.peak_fraction("velocity") <= 1.0
    (['move_start', 'move_end'], True)
    """
    motion = PathMotion(path, source=source)
    return execute_instructions(robot, lambda clock: [motion], settings=settings, start=start, scene=scene, sink=sink)
