"""Robot programs: registered languages (PDL2 and AL subsets) → AST → motion instructions.

Every language is a :class:`Language` in :data:`LANGUAGES` (name, file extensions,
detection, parse, lower into the shared instructions, emit). This package works on text
and mappings only; program, positions and I/O files are read (and positions written) by
:mod:`motionstack.io`.

The names below load on first use (PEP 562, :mod:`motionstack.lazy_exports`): reading
:data:`LANGUAGES` imports no grammar, and lark is imported on the first parse.

>>> from motionstack.program import interpret, parse
>>> prog = parse("move ARM to C via B with duration = 6*seconds;")
>>> from motionstack.program import PoseTarget
>>> import numpy as np
>>> frames = {"B": PoseTarget(np.eye(4)), "C": PoseTarget(np.eye(4))}
>>> [type(i).__name__ for i in interpret(prog, positions=frames)]
['CycleStart', 'Move']
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

_EXPORTS = {
    "AwayTarget": "instructions",
    "CycleStart": "instructions",
    "Delay": "instructions",
    "Hand": "instructions",
    "IOEvent": "simulated_io",
    "Instruction": "instructions",
    "JointDelta": "instructions",
    "JointTarget": "instructions",
    "LANGUAGES": "languages",
    "Language": "languages",
    "Move": "instructions",
    "NAME_PATTERN": "positions",
    "NearTarget": "instructions",
    "POLL_PERIOD": "simulated_io",
    "PartialTarget": "instructions",
    "PoseTarget": "instructions",
    "ReadListInput": "simulated_io",
    "RelativeTarget": "instructions",
    "RotateTarget": "instructions",
    "SetFrame": "instructions",
    "SetPayload": "instructions",
    "SetOutput": "instructions",
    "SimulatedIO": "simulated_io",
    "SourceRef": "instructions",
    "Target": "instructions",
    "TimedInput": "simulated_io",
    "WaitFor": "instructions",
    "ast": "ast",
    "caret_context": "parser",
    "check_config": "positions",
    "detect_language": "languages",
    "format_position_entry": "positions",
    "get_language": "languages",
    "instructions": "instructions",
    "interpret": "interpreter",
    "language_for_extension": "languages",
    "lookup_position": "positions",
    "parse": "languages",
    "positions_from_dict": "positions",
    "register_language": "languages",
}

__all__ = [
    "AwayTarget",
    "CycleStart",
    "Delay",
    "Hand",
    "IOEvent",
    "Instruction",
    "JointDelta",
    "JointTarget",
    "LANGUAGES",
    "Language",
    "Move",
    "NAME_PATTERN",
    "NearTarget",
    "POLL_PERIOD",
    "PartialTarget",
    "PoseTarget",
    "ReadListInput",
    "RelativeTarget",
    "RotateTarget",
    "SetFrame",
    "SetPayload",
    "SetOutput",
    "SimulatedIO",
    "SourceRef",
    "Target",
    "TimedInput",
    "WaitFor",
    "ast",
    "caret_context",
    "check_config",
    "detect_language",
    "format_position_entry",
    "get_language",
    "instructions",
    "interpret",
    "language_for_extension",
    "lookup_position",
    "parse",
    "positions_from_dict",
    "register_language",
]

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

if TYPE_CHECKING:  # the names as static analysers and the API docs see them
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
        SetPayload,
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
        NAME_PATTERN,
        check_config,
        format_position_entry,
        lookup_position,
        positions_from_dict,
    )
    from .simulated_io import POLL_PERIOD, IOEvent, ReadListInput, SimulatedIO, TimedInput
