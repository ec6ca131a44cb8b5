"""Readers and writers: program, positions, I/O, limits and scene files in; samples out and back in.

Every file motionstack writes is written atomically. Every input file is read by
:func:`read_text_file` (missing, directory, size and encoding errors in one line) and,
for YAML, parsed by one safe loader. Samples (:class:`SampleTable`) are written by
:func:`write_samples` as CSV, JSON, NPZ, Parquet or ROS ``JointTrajectory`` YAML (by
extension) and read back by :func:`read_samples` / :func:`load_trajectory`.
"""

from .array_samples import (
    read_samples_npz,
    read_samples_parquet,
    write_samples_npz,
    write_samples_parquet,
)
from .atomic import atomic_path, atomic_write_bytes, atomic_write_text, remove_stale_staging
from .companion_files import CompanionFiles, companion_files
from .csv_samples import read_samples_csv, write_samples_csv
from .io_script_file import load_io_script
from .json_samples import read_samples_json, write_samples_json
from .limits_file import LimitsFile, load_limits
from .output_set import OutputSet
from .positions_file import load_positions, save_position
from .program_file import load_program, read_program_file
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

__all__ = [
    "load_scene",
    "scene_from_data",
    "MAX_TEXT_BYTES",
    "CompanionFiles",
    "LimitsFile",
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
    "load_trajectory",
    "load_program",
    "read_program_file",
    "read_samples",
    "read_samples_csv",
    "read_samples_json",
    "read_samples_npz",
    "read_samples_parquet",
    "read_samples_ros",
    "read_text_file",
    "remove_stale_staging",
    "save_position",
    "write_samples",
    "write_samples_csv",
    "write_samples_json",
    "write_samples_npz",
    "write_samples_parquet",
    "write_samples_ros",
]
