"""Samples as CSV: one header row of unit-carrying names, then one row per sample.

The header is the schema of :mod:`motionstack.io.sample_columns` (``t_s, q1_deg, …``);
cells are plain decimal numbers separated by commas. Joint names are not stored (a CSV
numbers joints from 1); write JSON, NPZ, Parquet or ROS YAML to keep them.
"""

from __future__ import annotations

import io
import os
from pathlib import Path

import numpy as np

from ..budget import DEFAULT_MAX_SAMPLES, check_sample_budget
from ..errors import InvalidInput
from ..quoting import short_repr
from .atomic import atomic_path
from .sample_columns import parse_columns
from .sample_table import SampleTable
from .text_file import display_path

__all__ = ["read_samples_csv", "write_samples_csv"]

_CHUNK = 1 << 22


def write_samples_csv(path: str | os.PathLike[str], table: SampleTable, *, angle_unit: str = "rad",
                      length_unit: str = "m", precision: int = 12) -> None:
    """Write ``table`` as CSV to ``path`` (atomically).

    Parameters
    ----------
    path : path-like
        The file.
    table : SampleTable
        The samples (SI).
    angle_unit : {'rad', 'deg'}
        Unit of revolute joints and of A, B, C.
    length_unit : {'m', 'mm'}
        Unit of prismatic joints and of x, y, z.
    precision : int
        Significant digits per cell (1…17).

    Raises
    ------
    InvalidInput
        ``table`` is not a SampleTable, a bad unit or precision, or an unwritable path.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "s.csv"
    >>> write_samples_csv(f, SampleTable(t=[0.0, 0.5], q=[[0.0], [0.1]], joint_types=("prismatic",)),
    ...                   length_unit="mm")
    >>> print(f.read_text(), end="")
    t_s,q1_mm
    0,0
    0.5,100
    """
    if not isinstance(table, SampleTable):
        raise InvalidInput(f"`table` must be a SampleTable, got {type(table).__name__}")
    if isinstance(precision, bool) or not isinstance(precision, int) or not 1 <= precision <= 17:
        raise InvalidInput(f"`precision` must be an integer from 1 to 17, got {short_repr(precision)}")
    names, data = table.columns(angle_unit=angle_unit, length_unit=length_unit)
    buf = io.StringIO()
    np.savetxt(buf, data, delimiter=",", header=",".join(names), comments="", fmt=f"%.{precision}g")
    with atomic_path(path) as tmp:
        tmp.write_text(buf.getvalue(), encoding="utf-8")


def _count_rows(p: Path) -> int:
    rows = 0
    last = b"\n"
    with p.open("rb") as f:
        while chunk := f.read(_CHUNK):
            rows += chunk.count(b"\n")
            last = chunk[-1:]
    return rows + (last != b"\n")


def _locate_bad_cell(lines: list[str], width: int, origin: str) -> InvalidInput:
    """The first row with the wrong number of cells or a cell that is not a number (error path only)."""
    for r, line in enumerate(lines, 2):
        cells = line.split(",")
        if len(cells) != width:
            return InvalidInput(f"{origin}, row {r}: {len(cells)} cells, but the header has {width} columns")
        for c, cell in enumerate(cells, 1):
            try:
                float(cell)
            except ValueError:
                return InvalidInput(f"{origin}, row {r}, column {c}: {short_repr(cell.strip(), limit=40)} is not a number")
    return InvalidInput(f"{origin}: cannot read the numbers")  # pragma: no cover - loadtxt and float agree


def read_samples_csv(path: str | os.PathLike[str], *, max_samples: int = DEFAULT_MAX_SAMPLES) -> SampleTable:
    """Read a sample CSV (any column order, any of the schema's units) back into SI.

    Parameters
    ----------
    path : path-like
        The file.
    max_samples : int
        The sample budget (:func:`motionstack.budget.check_sample_budget`): more data rows
        are refused before the file is parsed.

    Returns
    -------
    SampleTable

    Raises
    ------
    InvalidInput
        One line, with row and column where they apply: the file is missing, a directory or
        not UTF-8; the header is not the schema; a row has the wrong number of cells; a cell
        is not a finite number; times do not increase; more rows than ``max_samples``.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "s.csv"
    >>> _ = f.write_text("t_s,q1_deg\\n0,0\\n1,180\\n")
    >>> read_samples_csv(f).q[:, 0].round(6).tolist()
    [0.0, 3.141593]
    """
    p = Path(os.fspath(path))
    origin = f"samples file {display_path(p)}"
    if p.is_dir():
        raise InvalidInput(f"{origin} is a directory; give the file itself")
    if not p.is_file():
        raise InvalidInput(f"{origin} does not exist")
    rows = _count_rows(p) - 1
    check_sample_budget(rows, what=f"{origin} ({rows:,} rows)", max_samples=max_samples,
                        hint="split the file or resample it coarser")
    data = p.read_bytes()
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line_start = data.rfind(b"\n", 0, exc.start) + 1
        row = data.count(b"\n", 0, exc.start) + 1
        col = data.count(b",", line_start, exc.start) + 1
        raise InvalidInput(f"{origin}, row {row}, column {col}: not UTF-8 text (byte {exc.start} is "
                           f"0x{data[exc.start]:02x}) — save it as UTF-8") from None
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    lines = [s[:-1] if s.endswith("\r") else s for s in lines]
    if not lines or not lines[0].strip():
        raise InvalidInput(f"{origin} is empty — expected a header row such as t_s,q1_rad,…")
    header = [c.strip() for c in lines[0].split(",")]
    layout = parse_columns(header, origin)
    body = lines[1:]
    if not body:
        raise InvalidInput(f"{origin} has a header but no samples")
    try:
        table = np.loadtxt(body, delimiter=",", ndmin=2, comments=None, dtype=np.float64)
    except ValueError:
        raise _locate_bad_cell(body, len(header), origin) from None
    if table.shape[0] != len(body):  # loadtxt skips blank lines: name the first
        empty = next(i for i, s in enumerate(body) if not s.strip())
        raise InvalidInput(f"{origin}, row {empty + 2} is empty — remove blank lines")
    if table.shape[1] != len(header):
        raise _locate_bad_cell(body, len(header), origin)
    bad = ~np.isfinite(table)
    if bad.any():
        r, c = (int(v) for v in np.argwhere(bad)[0])
        raise InvalidInput(f"{origin}, row {r + 2}, column {c + 1}: {short_repr(body[r].split(',')[c].strip(), limit=40)} "
                           "is not a finite number")
    try:
        return SampleTable.from_matrix(table, layout, label=lambda i: f"row {i + 2}")
    except InvalidInput as exc:
        raise InvalidInput(f"{origin}: {exc}") from None
