"""Shared inputs for the program tests: a positions table, program builders, runners."""

from __future__ import annotations

import numpy as np

from motionstack.program import (
    JointTarget,
    PoseTarget,
    SimulatedIO,
    interpret,
    parse,
    positions_from_dict,
)
from motionstack.spatial import position_from_mm_deg, position_to_pose

#: Position-file entries (mm, deg) used by most tests, and the same in SI.
ENTRIES = {
    "home": {"joints": [0, 20, -160, 0, -40, 0]},
    "feeder": {"pos": [450, -150, 350, 0, 180, 0]},
    "table": {"pos": [450, 250, 350, 0, 180, 0], "config": "S E W"},
    "discard": {"pos": [600, 0, 300, 10, 170, -20]},
    "A": {"pos": [650, -120, 450, 0, 180, 0]},
    "B": {"pos": [720, 0, 400, 0, 180, 0]},
    "C": {"pos": [650, 120, 450, 0, 180, 0]},
    "D": {"joints": [0, 25, -165, 0, -40, 0]},
}
POSITIONS: dict[str, PoseTarget | JointTarget] = positions_from_dict(ENTRIES)

DECLS = "  home : JOINTPOS\n  feeder, table, discard : POSITION\n"


def pose_mm_deg(*x: float) -> np.ndarray:
    """4×4 pose (m) from x, y, z (mm) and ZYZ A, B, C (deg)."""
    return position_to_pose(position_from_mm_deg(np.array(x, dtype=float)))


def program_text(body: str, decls: str = DECLS, *, cycle: bool = False, name: str = "t") -> str:
    """A PDL2 program around ``body`` (statement lines) with the VAR lines ``decls``."""
    var = f"VAR\n{decls}" if decls else ""
    return f"PROGRAM {name}\n{var}BEGIN{' CYCLE' if cycle else ''}\n{body}\nEND {name}\n"


def line_of(text: str, fragment: str) -> int:
    """1-based line of the first line containing ``fragment``."""
    for i, line in enumerate(text.splitlines(), 1):
        if fragment in line:
            return i
    raise LookupError(fragment)


def run(body: str, decls: str = DECLS, *, positions=POSITIONS, io=None, cycles: int = 1, cycle: bool = False,
        **kwargs) -> list:
    """Interpret a PDL2 body; all instructions after the first CycleStart."""
    prog = parse(program_text(body, decls, cycle=cycle), language="pdl2", filename="t.pdl")
    out = list(interpret(prog, positions=positions, io=io if io is not None else SimulatedIO(), cycles=cycles,
                         **kwargs))
    return out[1:] if not cycle else out
