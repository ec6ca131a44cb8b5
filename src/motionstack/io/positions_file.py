"""The positions file (YAML): taught POSITION and JOINTPOS values by name — read and write.

The form (mm and degrees, as PDL2 writes them) is described in
:mod:`motionstack.program.positions`::

    home:   {joints: [0, -45, 180, 0, 45, 0]}
    feeder: {pos: [450, -150, 350, 0, 180, 0], config: "S E W"}
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from ..errors import InvalidInput
from ..program import (
    NAME_PATTERN,
    JointTarget,
    PoseTarget,
    format_position_entry,
    positions_from_dict,
)
from .atomic import atomic_write_text
from .text_file import display_path, read_text_file
from .yaml_loader import YamlDocument, load_yaml_document, load_yaml_text, read_yaml_file

__all__ = ["load_positions", "positions_from_document", "save_position"]


def load_positions(
    path: str | os.PathLike[str], *, joint_types: Sequence[str] | None = None
) -> dict[str, PoseTarget | JointTarget]:
    """Read a positions file; values in SI.

    Parameters
    ----------
    path : path-like
        The YAML file (see :mod:`motionstack.program.positions` for its form).
    joint_types : sequence of {"revolute", "prismatic"}, optional
        The robot's joints (``Robot.joint_types``): prismatic ``joints`` values are mm.

    Returns
    -------
    dict
        Name → :class:`PoseTarget` (4×4 world TCP pose, m) or :class:`JointTarget`
        (rad; m for prismatic joints), in file order.

    Raises
    ------
    InvalidInput
        The file is missing, a directory or not YAML, or an entry is malformed (the
        message names the entry and the field).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "p.yaml"
    >>> _ = f.write_text("feeder: {pos: [450, -150, 350, 0, 180, 0]}\\n")
    >>> load_positions(f)["feeder"].T[:3, 3].round(6).tolist()
    [0.45, -0.15, 0.35]
    """
    return positions_from_document(read_yaml_file(path, "positions file"), joint_types=joint_types)


def positions_from_document(
    doc: YamlDocument, *, joint_types: Sequence[str] | None = None
) -> dict[str, PoseTarget | JointTarget]:
    """Convert a parsed positions file (:func:`~motionstack.io.yaml_loader.read_yaml_file`) to SI
    targets, locating any error at its entry's line and column.

    The rules are those of :func:`motionstack.program.positions_from_dict` (one set of
    rules for files and for mappings given in Python); this adds where in the file.

    Raises
    ------
    InvalidInput
        ``"<file>, line L, column C: entry `name`: …"``.
    """
    data = doc.data
    if isinstance(data, Mapping):
        first: dict[str, Any] = {}
        for name, entry in data.items():
            bad_name = not isinstance(name, str) or not NAME_PATTERN.match(name)
            if not bad_name and name.lower() in first and first[name.lower()] != name:
                earlier = first[name.lower()]
                doc.located((name,), lambda n=name, e=entry, f=earlier: positions_from_dict(
                    {f: data[f], n: e}, origin=doc.origin, joint_types=joint_types), key=True)
            if not bad_name:
                first.setdefault(name.lower(), name)
            doc.located((name,), lambda n=name, e=entry: positions_from_dict(
                {n: e}, origin=doc.origin, joint_types=joint_types), key=bad_name)
    return doc.located((), lambda: positions_from_dict(data, origin=doc.origin, joint_types=joint_types))


def save_position(
    path: str | os.PathLike[str],
    name: str,
    value: PoseTarget | JointTarget,
    *,
    joint_types: Sequence[str] | None = None,
) -> str:
    """Record ``value`` under ``name`` in a positions file, atomically.

    Other entries (and comments) are kept: an existing one-line entry of that name is
    replaced in place, a new name is appended. A file whose entry spans several lines is
    rewritten from its parsed content (comments are then lost). The new text is parsed
    back and checked before it replaces the file.

    Parameters
    ----------
    path : path-like
        The positions file; created if it does not exist (its folder must).
    name : str
        Entry name, usable in programs: letters, digits and ``_``.
    value : PoseTarget or JointTarget
        SI: a 4×4 world TCP pose (m) with optional configuration string, or joint values
        (rad; m for prismatic joints).
    joint_types : sequence of {"revolute", "prismatic"}, optional

    Returns
    -------
    str
        The line written for the entry.

    Raises
    ------
    InvalidInput
        Bad name or value, or an existing file that is not a valid positions file.
    """
    line = format_position_entry(name, value, joint_types=joint_types)
    p = Path(path)
    old = ""
    if p.exists():
        old = read_text_file(p, "positions file")
    origin = f"positions file {display_path(p)}"
    existing = positions_from_document(load_yaml_document(old, origin), joint_types=joint_types)
    pattern = re.compile(rf"^(?:{re.escape(name)}|{re.escape(json.dumps(name))}|'{re.escape(name)}')[ \t]*:")
    lines = old.splitlines()
    hits = [i for i, text in enumerate(lines) if pattern.match(text)]
    if not hits:
        new = old + ("" if not old or old.endswith("\n") else "\n") + line + "\n"
    else:
        new_lines = list(lines)
        new_lines[hits[0]] = line
        new = "\n".join(new_lines) + "\n"
    expected = {key: format_position_entry(key, val, joint_types=joint_types) for key, val in existing.items()}
    expected[name] = line
    try:
        check = positions_from_dict(load_yaml_text(new, origin), origin=origin, joint_types=joint_types)
        ok = {key: format_position_entry(key, val, joint_types=joint_types) for key, val in check.items()} == expected
    except InvalidInput:
        ok = False
    if not ok:  # a multi-line entry or unusual layout: rewrite from the parsed content
        new = "\n".join(expected.values()) + "\n"
        positions_from_dict(load_yaml_text(new, origin), origin=origin, joint_types=joint_types)
    atomic_write_text(p, new)
    return line
