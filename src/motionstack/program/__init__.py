"""Robot programs: registered languages (PDL2 and AL subsets) → AST → motion instructions.

Every language is a :class:`Language` in :data:`LANGUAGES` (name, file extensions,
detection, parse, lower into the shared instructions, emit). This package works on text
and mappings only; program, positions and I/O files are read (and positions written) by
:mod:`motionstack.io`.

>>> from motionstack.program import interpret, parse
>>> prog = parse("move ARM to C via B with duration = 6*seconds;")
>>> from motionstack.program import PoseTarget
>>> import numpy as np
>>> frames = {"B": PoseTarget(np.eye(4)), "C": PoseTarget(np.eye(4))}
>>> [type(i).__name__ for i in interpret(prog, positions=frames)]
['CycleStart', 'Move']
"""

from . import ast, instructions
from .instructions import (
    AwayTarget,
    CycleStart,
    Delay,
    Hand,
    Instruction,
    JointDelta,
    JointTarget,
    Move,
    NearTarget,
    PartialTarget,
    PoseTarget,
    RelativeTarget,
    RotateTarget,
    SetFrame,
    SetOutput,
    SourceRef,
    Target,
    WaitFor,
)
from .interpreter import interpret
from .languages import (
    LANGUAGES,
    Language,
    detect_language,
    get_language,
    language_for_extension,
    parse,
    register_language,
)
from .parser import caret_context
from .positions import (
    check_config,
    format_position_entry,
    lookup_position,
    positions_from_dict,
)
from .simulated_io import POLL_PERIOD, IOEvent, ReadListInput, SimulatedIO, TimedInput

__all__ = [
    "LANGUAGES",
    "POLL_PERIOD",
    "AwayTarget",
    "CycleStart",
    "Delay",
    "Hand",
    "Instruction",
    "JointDelta",
    "JointTarget",
    "Language",
    "Move",
    "NearTarget",
    "PartialTarget",
    "PoseTarget",
    "RelativeTarget",
    "RotateTarget",
    "SetFrame",
    "SetOutput",
    "SourceRef",
    "Target",
    "IOEvent",
    "ReadListInput",
    "SimulatedIO",
    "TimedInput",
    "WaitFor",
    "ast",
    "instructions",
    "caret_context",
    "check_config",
    "detect_language",
    "format_position_entry",
    "get_language",
    "interpret",
    "language_for_extension",
    "lookup_position",
    "parse",
    "positions_from_dict",
    "register_language",
]
