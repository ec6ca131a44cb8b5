"""Sample files by extension: one writer, one reader, for every format motionstack exports.

============  ==============================================================  ==========
extension     contents                                                        module
============  ==============================================================  ==========
``.csv``      header of unit-carrying names, one row per sample               :mod:`~motionstack.io.csv_samples`
``.json``     ``units``, ``joint_names``, ``joint_types``, columns as lists   :mod:`~motionstack.io.json_samples`
``.npz``      one array per column, joint names and types                     :mod:`~motionstack.io.array_samples`
``.parquet``  one column per name, metadata (optional extra: pyarrow)         :mod:`~motionstack.io.array_samples`
``.yaml``     ROS ``trajectory_msgs/JointTrajectory`` (SI, always)            :mod:`~motionstack.io.ros_trajectory`
============  ==============================================================  ==========

Column names and units: :mod:`motionstack.io.sample_columns`. Every writer is atomic (a
temporary file renamed onto the target). Every reader returns a :class:`SampleTable` in
SI, and :func:`load_trajectory` the joint :class:`~motionstack.Trajectory` through it.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from ..budget import DEFAULT_MAX_SAMPLES
from ..errors import InvalidInput
from ..quoting import short_repr
from ..timing import PiecewisePolynomial
from .array_samples import (
    read_samples_npz,
    read_samples_parquet,
    write_samples_npz,
    write_samples_parquet,
)
from .csv_samples import read_samples_csv, write_samples_csv
from .json_samples import read_samples_json, write_samples_json
from .ros_trajectory import read_samples_ros, write_samples_ros
from .sample_table import SampleTable

__all__ = ["SAMPLE_FORMATS", "check_samples_path", "load_trajectory", "read_samples", "write_samples"]

#: Extension → format name.
SAMPLE_FORMATS = {".csv": "csv", ".json": "json", ".npz": "npz", ".parquet": "parquet",
                  ".yaml": "ros", ".yml": "ros"}
_FORMAT_NAMES = ("csv", "json", "npz", "parquet", "ros")


def _format(path: str | os.PathLike[str], fmt: str | None, option: str) -> str:
    if fmt is not None:
        if fmt not in _FORMAT_NAMES:
            raise InvalidInput(f"`format` must be one of {', '.join(_FORMAT_NAMES)}, got {short_repr(fmt)}")
        return fmt
    suffix = Path(os.fspath(path)).suffix.lower()
    if suffix not in SAMPLE_FORMATS:
        raise InvalidInput(f"`{option}` {short_repr(os.fspath(path))}: cannot tell the sample format from "
                           f"{short_repr(suffix or 'no extension')} — use .csv, .json, .npz, .parquet or .yaml (ROS)")
    return SAMPLE_FORMATS[suffix]


def check_samples_path(path: str | os.PathLike[str], *, option: str = "--out") -> str:
    """The sample format of ``path`` (by extension), checked before any work is done.

    Parameters
    ----------
    path : path-like
        The output file.
    option : str
        The option that gave it, for messages.

    Returns
    -------
    str
        ``'csv'``, ``'json'``, ``'npz'``, ``'parquet'`` or ``'ros'``.

    Raises
    ------
    InvalidInput
        Empty, a directory, a missing folder, an unknown extension, or ``.parquet``
        without pyarrow installed.

    Examples
    --------
    >>> check_samples_path("motion.yaml")
    'ros'
    """
    text = os.fspath(path)
    if not text:
        raise InvalidInput(f"`{option}` is empty — give a file name such as motion.csv")
    p = Path(text)
    if p.is_dir():
        raise InvalidInput(f"`{option}` {short_repr(text)} is a directory — give a file name inside it")
    folder = p.parent if str(p.parent) else Path(".")
    if not folder.is_dir():
        raise InvalidInput(f"`{option}` {short_repr(text)}: folder {short_repr(str(folder))} does not exist")
    fmt = _format(p, None, option)
    if fmt == "parquet":
        from .array_samples import _pyarrow

        _pyarrow()
    return fmt


def write_samples(path: str | os.PathLike[str], table: SampleTable, *, format: str | None = None,
                  angle_unit: str = "rad", length_unit: str = "m", precision: int = 12) -> None:
    """Write ``table`` to ``path`` in the format its extension names (atomically).

    Parameters
    ----------
    path : path-like
        ``.csv``, ``.json``, ``.npz``, ``.parquet`` or ``.yaml``/``.yml`` (ROS).
    table : SampleTable
        The samples, SI (:meth:`SampleTable.from_samples`).
    format : {'csv', 'json', 'npz', 'parquet', 'ros'}, optional
        Overrides the extension (e.g. to write into a staging file of another name).
    angle_unit : {'rad', 'deg'}
        Unit of revolute joints and TCP angles in CSV, JSON, NPZ and Parquet (ROS is SI).
    length_unit : {'m', 'mm'}
        Unit of prismatic joints and TCP positions (ROS is SI).
    precision : int
        Significant digits in the text formats CSV and ROS YAML (JSON, NPZ and Parquet
        keep full precision).

    Raises
    ------
    InvalidInput
        Unknown extension or format, bad units, pyarrow missing for Parquet, or an
        unwritable path.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> table = SampleTable(t=[0.0, 0.1], q=[[0.0, 0.0], [0.1, 0.01]], joint_types=("revolute", "prismatic"))
    >>> write_samples(d / "m.csv", table, angle_unit="deg", length_unit="mm")
    >>> (d / "m.csv").read_text().splitlines()[0]
    't_s,q1_deg,q2_mm'
    >>> float(read_samples(d / "m.csv").q[1, 1])
    0.01
    """
    fmt = _format(path, format, "path")
    if fmt == "csv":
        write_samples_csv(path, table, angle_unit=angle_unit, length_unit=length_unit, precision=precision)
    elif fmt == "json":
        write_samples_json(path, table, angle_unit=angle_unit, length_unit=length_unit)
    elif fmt == "npz":
        write_samples_npz(path, table, angle_unit=angle_unit, length_unit=length_unit)
    elif fmt == "parquet":
        write_samples_parquet(path, table, angle_unit=angle_unit, length_unit=length_unit)
    else:
        write_samples_ros(path, table, precision=precision)


def read_samples(path: str | os.PathLike[str], *, format: str | None = None,
                 joint_types: Sequence[str] | None = None, max_samples: int = DEFAULT_MAX_SAMPLES) -> SampleTable:
    """Read a sample file of any exported format back into SI.

    Parameters
    ----------
    path : path-like
        The file; the format from its extension unless ``format`` is given.
    format : {'csv', 'json', 'npz', 'parquet', 'ros'}, optional
        Overrides the extension.
    joint_types : sequence of str, optional
        ROS YAML only (the message has no joint types); other formats store them.
    max_samples : int
        The sample budget (:mod:`motionstack.budget`).

    Returns
    -------
    SampleTable

    Raises
    ------
    InvalidInput
        As the format's reader: one line with the row/column, key or point.
    """
    fmt = _format(path, format, "path")
    if joint_types is not None and fmt != "ros":
        raise InvalidInput(f"`joint_types` applies to ROS YAML files only ({fmt} files store them)")
    if fmt == "csv":
        return read_samples_csv(path, max_samples=max_samples)
    if fmt == "json":
        return read_samples_json(path, max_samples=max_samples)
    if fmt == "npz":
        return read_samples_npz(path, max_samples=max_samples)
    if fmt == "parquet":
        return read_samples_parquet(path, max_samples=max_samples)
    return read_samples_ros(path, joint_types=joint_types, max_samples=max_samples)


def load_trajectory(path: str | os.PathLike[str], *, format: str | None = None,
                    joint_types: Sequence[str] | None = None,
                    max_samples: int = DEFAULT_MAX_SAMPLES) -> PiecewisePolynomial:
    """The joint trajectory stored in a sample file (:meth:`SampleTable.trajectory`), times from 0.

    Raises
    ------
    InvalidInput
        As :func:`read_samples`.
    """
    return read_samples(path, format=format, joint_types=joint_types, max_samples=max_samples).trajectory()
