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
    "ast": "ast",
    "instructions": "instructions",
    "AwayTarget": "instructions",
    "CycleStart": "instructions",
    "Delay": "instructions",
    "Hand": "instructions",
    "Instruction": "instructions",
    "JointDelta": "instructions",
    "JointTarget": "instructions",
    "Move": "instructions",
    "NearTarget": "instructions",
    "PartialTarget": "instructions",
    "PoseTarget": "instructions",
    "RelativeTarget": "instructions",
    "RotateTarget": "instructions",
    "SetFrame": "instructions",
    "SetOutput": "instructions",
    "SourceRef": "instructions",
    "Target": "instructions",
    "WaitFor": "instructions",
    "interpret": "interpreter",
    "LANGUAGES": "languages",
    "Language": "languages",
    "detect_language": "languages",
    "get_language": "languages",
    "language_for_extension": "languages",
    "parse": "languages",
    "register_language": "languages",
    "caret_context": "parser",
    "NAME_PATTERN": "positions",
    "check_config": "positions",
    "format_position_entry": "positions",
    "lookup_position": "positions",
    "positions_from_dict": "positions",
    "POLL_PERIOD": "simulated_io",
    "IOEvent": "simulated_io",
    "ReadListInput": "simulated_io",
    "SimulatedIO": "simulated_io",
    "TimedInput": "simulated_io",
}

__all__ = [
    "NAME_PATTERN",
    "ast",
    "AwayTarget",
    "caret_context",
    "check_config",
    "CycleStart",
    "Delay",
    "detect_language",
    "format_position_entry",
    "get_language",
    "Hand",
    "Instruction",
    "instructions",
    "interpret",
    "IOEvent",
    "JointDelta",
    "JointTarget",
    "Language",
    "language_for_extension",
    "LANGUAGES",
    "lookup_position",
    "Move",
    "NearTarget",
    "parse",
    "PartialTarget",
    "POLL_PERIOD",
    "PoseTarget",
    "positions_from_dict",
    "ReadListInput",
    "register_language",
    "RelativeTarget",
    "RotateTarget",
    "SetFrame",
    "SetOutput",
    "SimulatedIO",
    "SourceRef",
    "Target",
    "TimedInput",
    "WaitFor",
]

if TYPE_CHECKING:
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
        NAME_PATTERN,
        check_config,
        format_position_entry,
        lookup_position,
        positions_from_dict,
    )
    from .simulated_io import POLL_PERIOD, IOEvent, ReadListInput, SimulatedIO, TimedInput


__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)
