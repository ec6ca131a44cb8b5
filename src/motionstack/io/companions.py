"""Companion files of a program: the one discovery rule that ``motionstack run`` and
:func:`motionstack.execute.run_program` share.

For a program file ``DIR/STEM.pdl`` (or ``.al``):

- the positions file is ``DIR/STEM_positions.yaml``,
- the simulated-I/O file is ``DIR/STEM_io.yaml``,

each used only when it exists as a file and the caller did not name one. Nothing else is
searched (no other folder, no other extension), so what a run reads is predictable.
Program *text* has no companions.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from ..errors import InvalidInput

__all__ = ["POSITIONS_SUFFIX", "IO_SUFFIX", "CompanionFiles", "companion_files"]

#: Appended to the program's stem to name its positions file.
POSITIONS_SUFFIX = "_positions.yaml"
#: Appended to the program's stem to name its simulated-I/O file.
IO_SUFFIX = "_io.yaml"


@dataclass(frozen=True, slots=True)
class CompanionFiles:
    """The companion files found beside a program (None where there is none).

    Attributes
    ----------
    positions : Path or None
        ``STEM_positions.yaml``.
    io : Path or None
        ``STEM_io.yaml``.
    """

    positions: Path | None
    io: Path | None


def companion_files(program: str | os.PathLike[str]) -> CompanionFiles:
    """The positions and I/O files beside the program file ``program``, where they exist.

    Parameters
    ----------
    program : path-like
        The program file (it need not exist; only its name and folder are used).

    Returns
    -------
    CompanionFiles

    Raises
    ------
    InvalidInput
        ``program`` is not a path.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (d / "pack_io.yaml").write_text("inputs: {}\\n")
    >>> found = companion_files(d / "pack.pdl")
    >>> found.positions is None, found.io.name
    (True, 'pack_io.yaml')
    """
    if not isinstance(program, str | os.PathLike):
        raise InvalidInput(f"`program` must be a path, got {type(program).__name__}")
    p = Path(program)

    def beside(suffix: str) -> Path | None:
        candidate = p.with_name(p.stem + suffix)
        return candidate if candidate.is_file() else None

    return CompanionFiles(positions=beside(POSITIONS_SUFFIX), io=beside(IO_SUFFIX))
