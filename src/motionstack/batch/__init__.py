"""Batch work: many command lines on a local process pool or a Ray cluster, resumable.

``read_jobs`` checks a job file before anything runs; ``run_batch`` runs its jobs and
appends each finished one to ``DIR/results.jsonl``, so a killed batch resumes with only
the unfinished jobs. The command line (``motionstack batch``) supplies the executor that
runs one ``motionstack`` command in-process.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

_EXPORTS = {
    "Backend": "engine",
    "BatchSummary": "engine",
    "Executor": "engine",
    "Job": "jobs",
    "JobRecord": "results",
    "OUTPUT_OPTIONS": "jobs",
    "ResultsFile": "results",
    "read_jobs": "jobs",
    "run_batch": "engine",
}

__all__ = [
    "Backend",
    "BatchSummary",
    "Executor",
    "Job",
    "JobRecord",
    "OUTPUT_OPTIONS",
    "ResultsFile",
    "read_jobs",
    "run_batch",
]

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

if TYPE_CHECKING:  # the names as static analysers and the API docs see them
    from .engine import Backend, BatchSummary, Executor, run_batch
    from .jobs import OUTPUT_OPTIONS, Job, read_jobs
    from .results import JobRecord, ResultsFile
