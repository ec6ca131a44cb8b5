"""Interpretation: a program's AST → a stream of motion instructions (SI units).

:func:`interpret` hands the program to its language's ``lower``
(:mod:`motionstack.program.languages`); for PDL2 and AL that works in two steps:

1. **Check** (eager, when :func:`interpret` is called): PDL2 programs by
   :class:`~motionstack.program.checker.PDL2Checker` — every name is declared, every
   expression has the type its place needs, CIRCULAR moves have a VIA point,
   configuration strings are well formed, every POSITION/JOINTPOS variable gets a value;
   AL programs by :class:`~motionstack.program.al_builder.ALBuilder` — frames exist and
   durations are times. Errors here are found before any motion, in any branch.
2. **Run** (lazy, a generator): :class:`~motionstack.program.pdl2_runner.PDL2Runner`
   executes statements in order and yields each motion, hand, wait, delay, output or
   frame change as an instruction.

Units: programs use mm, degrees, milliseconds and percent; instructions carry m, rad, s
and fractions. Joint values (JNTP, JOINTPOS, MOVE BY) are degrees, or mm for prismatic
joints when ``joint_types`` says so. This module reads no file: positions arrive as a
mapping (files are read by :mod:`motionstack.io`).
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any

from ..errors import InvalidInput, ProgramError, ProgramLocation
from . import ast
from .instructions import Instruction, JointTarget, PoseTarget
from .languages import get_language
from .positions import joint_scale
from .simulated_io import SimulatedIO

__all__ = ["interpret"]


def _positions_arg(positions: Any, joint_types: tuple[str, ...] | None) -> Mapping[str, PoseTarget | JointTarget] | None:
    if positions is None:
        return None
    if isinstance(positions, str | os.PathLike):
        raise InvalidInput(
            f"`positions` must be a mapping of names to targets, got the path {str(positions)[:80]!r}; "
            "read the file with motionstack.io.load_positions(path, joint_types=…)")
    if not isinstance(positions, Mapping):
        raise InvalidInput(f"`positions` must be a mapping of names to targets, got {type(positions).__name__}")
    for k, v in positions.items():
        if not isinstance(k, str) or not isinstance(v, PoseTarget | JointTarget):
            raise InvalidInput(f"`positions[{k!r}]` must be a PoseTarget or JointTarget under a str name, got {type(v).__name__}")
    return positions


def interpret(
    program: ast.Program,
    *,
    positions: Mapping[str, PoseTarget | JointTarget] | None = None,
    io: SimulatedIO | None = None,
    clock: Callable[[], float] | None = None,
    cycles: int = 1,
    joint_types: Sequence[str] | None = None,
    wait_timeout: float = 60.0,
) -> Iterator[Instruction]:
    """Interpret a parsed program into motion instructions, one at a time.

    The whole program is checked first (names, types, CIRCULAR VIA points,
    configuration strings, positions) — those errors raise here, before anything runs.
    The returned generator then executes statements in order; take the next instruction
    only after executing the previous one, since ``IF $DIN[n] …`` reads the I/O at
    ``clock()``.

    Parameters
    ----------
    program : ast.Program
        From :func:`parse` or :func:`motionstack.io.load_program`; its ``language``
        (a registered :class:`Language`) lowers it.
    positions : mapping, optional
        Name → :class:`PoseTarget`/:class:`JointTarget` (:func:`positions_from_dict`, or
        :func:`motionstack.io.load_positions` for a file). PDL2 POSITION/JOINTPOS variables without an initial value
        take the entry of the same name (case-insensitive); an entry replaces a declared
        initial value. AL frames are the entries.
    io : SimulatedIO, optional
        Read for ``$DIN[n]`` in expressions (``io.read(n, clock())``); a fresh all-OFF
        one by default. Outputs and hands are not written here: the executor does that
        when it executes :class:`SetOutput`/:class:`Hand`.
    clock : callable, optional
        Returns the current program time, s (default: always 0).
    cycles : int
        How many times a ``BEGIN CYCLE`` body runs (each after a :class:`CycleStart`);
        other programs run once, after ``CycleStart(0)``.
    joint_types : sequence of {"revolute", "prismatic"}, optional
        The robot's joints (``Robot.joint_types``): checks the number of joint values and
        reads prismatic ones in mm. Without it all joints are revolute (degrees).
    wait_timeout : float
        ``WaitFor.timeout``, s.

    Returns
    -------
    iterator of Instruction
        :class:`CycleStart`, :class:`Move`, :class:`Hand`, :class:`Delay`,
        :class:`WaitFor`, :class:`SetOutput`, :class:`SetFrame`; SI units, each with
        its :class:`SourceRef`.

    Raises
    ------
    ProgramError
        With line and column: undefined names, type mismatches, CIRCULAR without VIA,
        malformed configuration strings, missing positions (here); division by zero,
        overflow, out-of-range values, variables used before assignment (while
        iterating).
    InvalidInput
        Bad arguments (not a Program, cycles < 1, a malformed positions mapping).

    Examples
    --------
    >>> from motionstack.program import interpret, parse
    >>> prog = parse("PROGRAM p\\nBEGIN\\n  MOVE TO JNTP(0, 10, 20, 0, 45, 0) WITH $PROG_SPD_OVR=50\\nEND p\\n")
    >>> start, move = interpret(prog)
    >>> move.kind, move.speed_override, move.source.line
    ('joint', 0.5, 3)
    """
    if not isinstance(program, ast.Program):
        raise InvalidInput(f"`program` must be a parsed Program (see motionstack.program.parse or motionstack.io.load_program), got {type(program).__name__}")
    if isinstance(cycles, bool) or not isinstance(cycles, int) or cycles < 1:
        raise InvalidInput(f"`cycles` must be an integer ≥ 1, got {cycles!r}")
    if isinstance(wait_timeout, bool) or not isinstance(wait_timeout, int | float) or not wait_timeout > 0 \
            or not math.isfinite(wait_timeout):
        raise InvalidInput(f"`wait_timeout` must be a finite time > 0 s, got {wait_timeout!r}")
    if clock is not None and not callable(clock):
        raise InvalidInput("`clock` must be a callable returning the program time in s")
    types = None
    if joint_types is not None:
        joint_scale(len(tuple(joint_types)), joint_types)  # validates the names
        types = tuple(joint_types)
    table = _positions_arg(positions, types)
    lower = get_language(program.language).lower
    try:
        instructions = lower(program, positions=table, io=io if io is not None else SimulatedIO(),
                             clock=clock or (lambda: 0.0), cycles=cycles, joint_types=types,
                             wait_timeout=float(wait_timeout))
    except RecursionError:
        raise _too_deep(program.filename) from None
    return _guard(iter(instructions), program.filename)


def _too_deep(filename: str | None) -> ProgramError:
    return ProgramError("program nests too deeply to interpret", location=ProgramLocation(1, 1, None, filename))


def _guard(gen: Iterator[Instruction], filename: str | None) -> Iterator[Instruction]:
    try:
        yield from gen
    except RecursionError:
        raise _too_deep(filename) from None
