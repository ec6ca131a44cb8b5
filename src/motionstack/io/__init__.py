"""Readers and writers: program, positions, I/O, limits and scene files in; samples out and back in.

Every file motionstack writes is written atomically. Every input file is read by
:func:`read_text_file` (missing, directory, size and encoding errors in one line) and,
for YAML, parsed by one safe loader. Samples (:class:`SampleTable`) are written by
:func:`write_samples` as CSV, JSON, NPZ, Parquet or ROS ``JointTrajectory`` YAML (by
extension) and read back by :func:`read_samples` / :func:`load_trajectory`.

The names below load on first use (PEP 562), so that a command that writes one CSV file
does not import every reader (the scene reader brings the planner, the positions reader
the program language front ends). This is a start-up-cost measure, not a way around an
import cycle.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

_EXPORTS = {
    "CompanionFiles": "companions",
    "LimitsFile": "limits_file",
    "MAX_TEXT_BYTES": "text_file",
    "OutputSet": "output_set",
    "SAMPLE_FORMATS": "sample_files",
    "SampleTable": "sample_table",
    "atomic_path": "atomic",
    "atomic_write_bytes": "atomic",
    "atomic_write_text": "atomic",
    "check_samples_path": "sample_files",
    "column_names": "sample_columns",
    "column_units": "sample_columns",
    "companion_files": "companions",
    "display_path": "text_file",
    "load_io_script": "io_script_file",
    "load_limits": "limits_file",
    "load_positions": "positions_file",
    "load_program": "program_file",
    "load_scene": "scene_file",
    "load_trajectory": "sample_files",
    "program_language": "program_file",
    "read_samples": "sample_files",
    "read_samples_csv": "csv_samples",
    "read_samples_json": "json_samples",
    "read_samples_npz": "array_samples",
    "read_samples_parquet": "array_samples",
    "read_samples_ros": "ros_trajectory",
    "read_text_file": "text_file",
    "read_yaml_file": "yaml_loader",
    "remove_stale_staging": "atomic",
    "save_position": "positions_file",
    "scene_from_data": "scene_file",
    "write_samples": "sample_files",
    "write_samples_csv": "csv_samples",
    "write_samples_json": "json_samples",
    "write_samples_npz": "array_samples",
    "write_samples_parquet": "array_samples",
    "write_samples_ros": "ros_trajectory",
}

__all__ = [
    "CompanionFiles",
    "LimitsFile",
    "MAX_TEXT_BYTES",
    "OutputSet",
    "SAMPLE_FORMATS",
    "SampleTable",
    "atomic_path",
    "atomic_write_bytes",
    "atomic_write_text",
    "check_samples_path",
    "column_names",
    "column_units",
    "companion_files",
    "display_path",
    "load_io_script",
    "load_limits",
    "load_positions",
    "load_program",
    "load_scene",
    "load_trajectory",
    "program_language",
    "read_samples",
    "read_samples_csv",
    "read_samples_json",
    "read_samples_npz",
    "read_samples_parquet",
    "read_samples_ros",
    "read_text_file",
    "read_yaml_file",
    "remove_stale_staging",
    "save_position",
    "scene_from_data",
    "write_samples",
    "write_samples_csv",
    "write_samples_json",
    "write_samples_npz",
    "write_samples_parquet",
    "write_samples_ros",
]

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

if TYPE_CHECKING:  # the names as static analysers and the API docs see them
    from .array_samples import (
        read_samples_npz,
        read_samples_parquet,
        write_samples_npz,
        write_samples_parquet,
    )
    from .atomic import atomic_path, atomic_write_bytes, atomic_write_text, remove_stale_staging
    from .companions import CompanionFiles, companion_files
    from .csv_samples import read_samples_csv, write_samples_csv
    from .io_script_file import load_io_script
    from .json_samples import read_samples_json, write_samples_json
    from .limits_file import LimitsFile, load_limits
    from .output_set import OutputSet
    from .positions_file import load_positions, save_position
    from .program_file import load_program, program_language
    from .ros_trajectory import read_samples_ros, write_samples_ros
    from .sample_columns import column_names, column_units
    from .sample_files import (
        SAMPLE_FORMATS,
        check_samples_path,
        load_trajectory,
        read_samples,
        write_samples,
    )
    from .sample_table import SampleTable
    from .scene_file import load_scene, scene_from_data
    from .text_file import MAX_TEXT_BYTES, display_path, read_text_file
    from .yaml_loader import read_yaml_file
