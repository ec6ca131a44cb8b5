"""Samples as one JSON object: units, joint names and types, and the columns as lists.

::

    {"format": "motionstack.samples", "version": 1,
     "joint_names": ["joint1", …], "joint_types": ["revolute", …],
     "units": {"t_s": "s", "q1_deg": "deg", "qd1_deg_per_s": "deg/s", …},
     "columns": {"t_s": [0.0, 0.001, …], "q1_deg": […], …}}

Column names are those of :mod:`motionstack.io.sample_columns` (the same as the CSV
header); ``units`` repeats each column's unit in words. The file is strict JSON: no NaN or
Infinity is ever written, and a reader refuses them.
"""

from __future__ import annotations

import json
import os
from typing import Any

import numpy as np

from ..budget import DEFAULT_MAX_SAMPLES, check_sample_budget
from ..errors import InvalidInput
from ..quoting import short_repr
from .atomic import atomic_path
from .sample_columns import column_units, parse_columns
from .sample_table import SampleTable
from .text_file import display_path, read_text_file

__all__ = ["FORMAT_NAME", "MAX_SAMPLE_TEXT_BYTES", "check_metadata", "read_samples_json", "write_samples_json"]

FORMAT_NAME = "motionstack.samples"
#: Largest JSON or ROS-YAML sample file read, bytes (256 MiB); CSV, NPZ and Parquet are
#: bounded by the sample budget alone.
MAX_SAMPLE_TEXT_BYTES = 256 * 1024 * 1024


def write_samples_json(path: str | os.PathLike[str], table: SampleTable, *, angle_unit: str = "rad",
                       length_unit: str = "m") -> None:
    """Write ``table`` as a JSON object to ``path`` (atomically; full float precision).

    Raises
    ------
    InvalidInput
        ``table`` is not a SampleTable, a bad unit, or an unwritable path.

    Examples
    --------
    >>> import json, tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "s.json"
    >>> write_samples_json(f, SampleTable(t=[0.0, 1.0], q=[[0.0], [3.14159]]), angle_unit="deg")
    >>> json.loads(f.read_text())["units"]
    {'t_s': 's', 'q1_deg': 'deg'}
    """
    if not isinstance(table, SampleTable):
        raise InvalidInput(f"`table` must be a SampleTable, got {type(table).__name__}")
    names, data = table.columns(angle_unit=angle_unit, length_unit=length_unit)
    payload = {"format": FORMAT_NAME, "version": 1, "joint_names": list(table.joint_names),
               "joint_types": list(table.joint_types), "units": column_units(names),
               "columns": dict(zip(names, data.T.tolist(), strict=True))}
    text = json.dumps(payload, allow_nan=False, separators=(",", ":"))
    with atomic_path(path) as tmp:
        tmp.write_text(text + "\n", encoding="utf-8")


def _reject_constant(word: str) -> float:
    raise InvalidInput(f"{word} is not a number in strict JSON")


def check_metadata(origin: str, names: Any, types: Any, layout_types: tuple[str, ...]) -> tuple[str, ...] | None:
    """Validate stored ``joint_names``/``joint_types`` against the columns; the names (or None)."""
    dof = len(layout_types)
    if types is not None:
        if not isinstance(types, list) or [str(k) for k in types] != list(layout_types):
            raise InvalidInput(f"{origin}: `joint_types` {short_repr(types)} disagree with the column units "
                               f"({', '.join(layout_types)})")
    if names is None:
        return None
    if not isinstance(names, list) or len(names) != dof or not all(isinstance(s, str) for s in names):
        raise InvalidInput(f"{origin}: `joint_names` must be {dof} strings (one per joint), got {short_repr(names)}")
    return tuple(names)


def read_samples_json(path: str | os.PathLike[str], *, max_samples: int = DEFAULT_MAX_SAMPLES) -> SampleTable:
    """Read a sample JSON file (as :func:`write_samples_json` writes) back into SI.

    Raises
    ------
    InvalidInput
        Missing file, not UTF-8, not strict JSON (NaN, Infinity), not the schema, columns
        of unequal length, a value that is not a finite number, or more samples than
        ``max_samples`` — one line naming the key and the sample.
    """
    origin = f"samples file {display_path(path)}"
    text = read_text_file(path, "samples file", max_bytes=MAX_SAMPLE_TEXT_BYTES)
    try:
        doc = json.loads(text, parse_constant=_reject_constant)
    except InvalidInput as exc:
        raise InvalidInput(f"{origin}: {exc}") from None
    except json.JSONDecodeError as exc:
        raise InvalidInput(f"{origin} is not valid JSON at line {exc.lineno}, column {exc.colno}: {exc.msg}") from None
    if not isinstance(doc, dict) or not isinstance(doc.get("columns"), dict):
        raise InvalidInput(f"{origin}: expected an object with `columns` (name → list of numbers), "
                           f"`units`, `joint_names`, `joint_types`")
    unknown = sorted(set(doc) - {"format", "version", "joint_names", "joint_types", "units", "columns"})
    if unknown:
        raise InvalidInput(f"{origin}: unknown key {short_repr(unknown[0])}")
    columns: dict[str, Any] = doc["columns"]
    names = list(columns)
    layout = parse_columns(names, origin, where="key")
    lengths = {len(v) if isinstance(v, list) else -1 for v in columns.values()}
    for name, values in columns.items():
        if not isinstance(values, list):
            raise InvalidInput(f"{origin}, key {short_repr(name)}: must be a list of numbers")
    n = len(columns["t_s"])
    check_sample_budget(n, dof=len(layout.joint_types), what=f"{origin} ({n:,} samples)", max_samples=max_samples,
                        hint="split the file or resample it coarser")
    if len(lengths) != 1:
        short = next(k for k, v in columns.items() if len(v) != n)
        raise InvalidInput(f"{origin}, key {short_repr(short)}: {len(columns[short])} values, but `t_s` has {n}")
    units = doc.get("units")
    if units is not None:
        expected = column_units(names)
        if not isinstance(units, dict) or any(units.get(k) != v for k, v in expected.items()):
            wrong = next((k for k, v in expected.items() if not isinstance(units, dict) or units.get(k) != v), names[0])
            raise InvalidInput(f"{origin}: `units` says {short_repr(units.get(wrong) if isinstance(units, dict) else units)} "
                               f"for {short_repr(wrong)}, its name says {expected[wrong]!r}")
    maybe_bool = "true" in text or "false" in text   # cheap guard: JSON booleans are not numbers
    data = np.empty((n, len(names)))
    for c, (name, values) in enumerate(columns.items()):
        try:
            if maybe_bool and any(isinstance(v, bool) for v in values):
                raise TypeError
            data[:, c] = np.array(values, dtype=np.float64)
        except (TypeError, ValueError):
            i = next(i for i, v in enumerate(values) if isinstance(v, bool) or not isinstance(v, int | float))
            raise InvalidInput(f"{origin}, key {short_repr(name)}, sample {i + 1}: {short_repr(values[i], limit=40)} "
                               "is not a number") from None
    joint_names = check_metadata(origin, doc.get("joint_names"), doc.get("joint_types"), layout.joint_types)
    try:
        return SampleTable.from_matrix(data, layout, joint_names=joint_names)
    except InvalidInput as exc:
        raise InvalidInput(f"{origin}: {exc}") from None
