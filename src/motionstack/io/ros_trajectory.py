"""Samples as a ROS ``trajectory_msgs/JointTrajectory`` message in YAML.

The file is the message as ``ros2 topic echo`` prints it and ``ros2 topic pub`` or
``rosbags`` read it, so a trajectory can be published or replayed with ROS tools without
ROS installed here::

    header:
      stamp: {sec: 0, nanosec: 0}
      frame_id: ''
    joint_names: ["joint1", "joint2"]
    points:
    - positions: [0.0, 0.1]
      velocities: [0.0, 0.0]
      accelerations: [0.0, 0.0]
      effort: []
      time_from_start: {sec: 0, nanosec: 0}

Units are SI, as ROS requires (REP 103): rad and m, rad/s and m/s, rad/s² and m/s², N·m
and N; ``time_from_start`` is ``builtin_interfaces/Duration`` (``sec``, ``nanosec``), so
times are stored to the nanosecond. The message has no joint types: the writer records them
in a first comment line (``# motionstack: joint_types [revolute, prismatic]``) that ROS
ignores and :func:`read_samples_ros` reads (all revolute without it, unless given).
"""

from __future__ import annotations

import io
import json
import os
import re
from collections.abc import Sequence
from typing import Any

import numpy as np

from ..budget import DEFAULT_MAX_SAMPLES, check_sample_budget
from ..errors import InvalidInput
from ..quoting import short_repr
from .atomic import atomic_path
from .json_samples import MAX_SAMPLE_TEXT_BYTES
from .sample_table import SampleTable
from .text_file import display_path, read_text_file
from .yaml_loader import load_yaml_events

__all__ = ["read_samples_ros", "write_samples_ros"]

_TYPES_LINE = re.compile(r"^# motionstack: joint_types \[([a-z, ]*)\]")
_FIELDS = ("positions", "velocities", "accelerations", "effort")
_NS = 1_000_000_000


def _flow(values: str, count: int) -> str:
    return "[" + ", ".join([values] * count) + "]" if count else "[]"


def write_samples_ros(path: str | os.PathLike[str], table: SampleTable, *, precision: int = 12,
                      frame_id: str = "") -> None:
    """Write ``table`` as a ROS ``JointTrajectory`` YAML file to ``path`` (atomically, SI units).

    Parameters
    ----------
    path : path-like
        The file.
    table : SampleTable
        The samples; the TCP pose is not part of the message and is left out.
    precision : int
        Significant digits per value (1…17).
    frame_id : str
        ``header.frame_id``.

    Raises
    ------
    InvalidInput
        ``table`` is not a SampleTable, a bad precision, or an unwritable path.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "s.yaml"
    >>> write_samples_ros(f, SampleTable(t=[0.0, 1.5], q=[[0.0], [1.0]], joint_names=("shoulder",)))
    >>> print(f.read_text().split("points:")[1].strip())
    - positions: [0]
      velocities: []
      accelerations: []
      effort: []
      time_from_start: {sec: 0, nanosec: 0}
    - positions: [1]
      velocities: []
      accelerations: []
      effort: []
      time_from_start: {sec: 1, nanosec: 500000000}
    """
    if not isinstance(table, SampleTable):
        raise InvalidInput(f"`table` must be a SampleTable, got {type(table).__name__}")
    if isinstance(precision, bool) or not isinstance(precision, int) or not 1 <= precision <= 17:
        raise InvalidInput(f"`precision` must be an integer from 1 to 17, got {short_repr(precision)}")
    dof, g = table.dof, f"%.{precision}g"
    parts = {"positions": table.q, "velocities": table.qd, "accelerations": table.qdd, "effort": table.torque}
    ns = np.round(table.t * _NS).astype(np.int64)
    cols = [a for a in parts.values() if a is not None] + [(ns // _NS)[:, None], (ns % _NS)[:, None]]
    lines = [f"  {k}: {_flow(g, 0 if v is None else dof)}" for k, v in parts.items()]
    row_format = "- " + "\n".join(lines)[2:] + "\n  time_from_start: {sec: %d, nanosec: %d}"
    head = (f"# motionstack: joint_types [{', '.join(table.joint_types)}] "
            "(trajectory_msgs/JointTrajectory, SI units)\n"
            f"header:\n  stamp: {{sec: 0, nanosec: 0}}\n  frame_id: {json.dumps(str(frame_id))}\n"
            f"joint_names: {json.dumps(list(table.joint_names))}\npoints:\n")
    buf = io.StringIO()
    buf.write(head)
    np.savetxt(buf, np.hstack(cols), fmt=row_format)
    with atomic_path(path) as tmp:
        tmp.write_text(buf.getvalue(), encoding="utf-8")


def _number_rows(origin: str, points: list[Any], key: str, dof: int, required: bool) -> np.ndarray | None:
    rows = [p.get(key, []) for p in points]
    sizes = np.array([len(r) if type(r) is list else -1 for r in rows])
    if not required and np.all(sizes == 0):
        return None
    if np.any(sizes != dof):
        i = int(np.flatnonzero(sizes != dof)[0])
        raise InvalidInput(f"{origin}, point {i + 1}: `{key}` needs {dof} values (one per joint name)"
                           f"{'' if required else ' in every point, or none in any'}, got {short_repr(rows[i])}")
    try:
        if any(type(v) is not str for r in rows for v in r):   # quoted strings, lists, mappings
            raise ValueError
        return np.array(rows).astype(np.float64).reshape(len(points), dof)
    except ValueError:
        i, j = next((i, j) for i, r in enumerate(rows) for j, v in enumerate(r) if not _is_number(v))
        raise InvalidInput(f"{origin}, point {i + 1}: `{key}` value {j + 1} is not a number: "
                           f"{short_repr(rows[i][j], limit=40)}") from None


def _is_number(v: Any) -> bool:
    try:
        return type(v) is str and np.isfinite(float(v))
    except ValueError:
        return False


def _times(origin: str, points: list[Any]) -> np.ndarray:
    stamps = [p.get("time_from_start") for p in points]
    try:
        if any(type(s) is not dict or set(s) != {"sec", "nanosec"} or type(s["sec"]) is not str
               or type(s["nanosec"]) is not str for s in stamps):
            raise ValueError
        sec = np.array([s["sec"] for s in stamps]).astype(np.int64)
        nanosec = np.array([s["nanosec"] for s in stamps]).astype(np.int64)
        bad = (nanosec < 0) | (nanosec >= _NS)
    except (ValueError, OverflowError):
        bad = np.array([not _is_stamp(s) for s in stamps] + [True])  # the sentinel: never fall through
    if np.any(bad):
        i = int(np.flatnonzero(bad)[0])
        raise InvalidInput(f"{origin}, point {i + 1}: `time_from_start` must be {{sec: <int>, nanosec: <0…999999999>}}, "
                           f"got {short_repr(stamps[i])}")
    return sec.astype(np.float64) + nanosec.astype(np.float64) * 1e-9


def _is_stamp(s: Any) -> bool:
    if type(s) is not dict or set(s) != {"sec", "nanosec"} or type(s["sec"]) is not str or type(s["nanosec"]) is not str:
        return False
    try:
        return 0 <= int(s["nanosec"]) < _NS and abs(int(s["sec"])) < 2**31
    except ValueError:
        return False


def read_samples_ros(path: str | os.PathLike[str], *, joint_types: Sequence[str] | None = None,
                     max_samples: int = DEFAULT_MAX_SAMPLES) -> SampleTable:
    """Read a ROS ``JointTrajectory`` YAML file (SI units) into a :class:`SampleTable`.

    Parameters
    ----------
    path : path-like
        The file (as :func:`write_samples_ros` or ``ros2 topic echo`` writes it).
    joint_types : sequence of {'revolute', 'prismatic'}, optional
        Overrides the types in the writer's comment line (all revolute without either).
    max_samples : int
        The sample budget; the file is at most :data:`MAX_SAMPLE_TEXT_BYTES`.

    Raises
    ------
    InvalidInput
        Not the message's schema (with the point number), ragged or non-numeric values,
        times that do not increase, or more points than ``max_samples``.
    """
    origin = f"samples file {display_path(path)}"
    text = read_text_file(path, "samples file", max_bytes=MAX_SAMPLE_TEXT_BYTES)
    data = load_yaml_events(text, origin)
    if type(data) is not dict or type(data.get("points")) is not list:
        raise InvalidInput(f"{origin}: expected a trajectory_msgs/JointTrajectory with `joint_names` and `points`")
    unknown = sorted(set(data) - {"header", "joint_names", "points"}, key=str)
    if unknown:
        raise InvalidInput(f"{origin}: unknown key {short_repr(unknown[0])} (a JointTrajectory has header, "
                           "joint_names, points)")
    names = data.get("joint_names")
    if type(names) is not list or not names or not all(isinstance(s, str) for s in names):
        raise InvalidInput(f"{origin}: `joint_names` must be a non-empty list of names, got {short_repr(names)}")
    points = data["points"]
    check_sample_budget(len(points), dof=len(names), what=f"{origin} ({len(points):,} points)",
                        max_samples=max_samples, hint="split the file or resample it coarser")
    if not points:
        raise InvalidInput(f"{origin}: `points` is empty")
    for i, p in enumerate(points):  # a check per point: the YAML parse costs far more
        if type(p) is not dict or not set(p) <= {*_FIELDS, "time_from_start"}:
            extra = sorted(set(p) - {*_FIELDS, "time_from_start"}, key=str) if type(p) is dict else []
            raise InvalidInput(f"{origin}, point {i + 1}: "
                               + (f"unknown field {short_repr(extra[0])}" if extra else "must be a mapping"))
    dof = len(names)
    q, qd, qdd, tau = (_number_rows(origin, points, k, dof, k == "positions") for k in _FIELDS)
    if joint_types is None:
        m = _TYPES_LINE.match(text)
        joint_types = tuple(s.strip() for s in m.group(1).split(",")) if m else ("revolute",) * dof
    t = _times(origin, points)  # its messages name the file already: outside the try that adds it
    try:
        return SampleTable.from_matrix(
            np.column_stack([t] + [a for a in (q, qd, qdd, tau) if a is not None]),
            _layout(dof, tuple(joint_types), qd is not None, qdd is not None, tau is not None),
            joint_names=names, label=lambda i: f"point {i + 1}")
    except InvalidInput as exc:
        raise InvalidInput(f"{origin}: {exc}") from None


def _layout(dof: int, joint_types: tuple[str, ...], velocity: bool, acceleration: bool, effort: bool):
    """The column layout of ``[t, positions, velocities?, accelerations?, effort?]`` (SI)."""
    from .sample_columns import ColumnLayout

    if len(joint_types) != dof:
        raise InvalidInput(f"wrong argument size: `joint_types` expected {dof} (one per joint name), got {len(joint_types)}")
    index, scale = {}, {}
    start = 1
    for kind, present in (("q", True), ("qd", velocity), ("qdd", acceleration), ("tau", effort)):
        if present:
            index[kind] = np.arange(start, start + dof)
            scale[kind] = np.ones(dof)
            start += dof
    return ColumnLayout(0, joint_types, index, scale)
