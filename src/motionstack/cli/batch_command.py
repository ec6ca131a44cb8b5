"""`motionstack batch`: many command lines from a job file, on a process pool or Ray."""

from __future__ import annotations

import functools
import io
import json
import os
import sys
import time
import warnings
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich.console import Console
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)

from ..errors import InvalidInput, MotionError
from .app import app
from .app import commands as new_commands
from .messages import one_line
from .registry import COMMANDS

if TYPE_CHECKING:
    from ..batch import BatchSummary, JobRecord

# numpy and `motionstack.batch` (ray, the pool) are imported inside the functions that use them:
# start-up cost (`motionstack CMD --help` does not wait for them).

__all__ = ["batch", "execute_job"]

commands = new_commands()

_NOT_IN_BATCH = frozenset({"batch", "teach"})  # no batches of batches; teach edits shared files


def _commands() -> frozenset[str]:
    return frozenset(e.name for e in COMMANDS) - _NOT_IN_BATCH


@functools.cache
def _command() -> typer.core.TyperGroup:
    """The command tree, built once per process (each command is built when first used, then kept)."""
    return typer.main.get_command(app)


def _reject_constant(name: str) -> float:
    raise ValueError(f"the command printed {name}, which is not JSON")


def execute_job(argv: list[str], cwd: str) -> JobRecord:
    """Run one ``motionstack`` command line in this process, in folder ``cwd``.

    Returns ``{"status", "result", "error", "seconds"}``: ``result`` is the command's
    ``--json`` object, ``error`` its one-line message when it failed.
    """
    import numpy as np

    out, err = io.StringIO(), io.StringIO()
    here = os.getcwd()
    t0 = time.perf_counter()
    status, result, error = "failed", None, None
    try:
        os.chdir(cwd)
        with redirect_stdout(out), redirect_stderr(err), warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            code = _command().main(args=argv, prog_name="motionstack", standalone_mode=False)
        text = out.getvalue().strip().splitlines()
        if code not in (None, 0):
            error = f"exit code {code}"
        elif not text:
            error = "the command printed no JSON result"
        else:
            result = json.loads(text[-1], parse_constant=_reject_constant)
            status = "ok"
    except MotionError as exc:
        error = one_line(str(exc))
    except typer.TyperException as exc:
        message = exc.format_message() if hasattr(exc, "format_message") else str(exc)
        error = one_line(f"{message} (see motionstack {argv[0]} --help)")
    except (OSError, ValueError) as exc:
        error = one_line(f"{type(exc).__name__}: {exc}")
    finally:
        os.chdir(here)
    return {"status": status, "result": result, "error": error, "seconds": time.perf_counter() - t0}


@commands.command("batch")
def batch(
    jobs: Annotated[Path, typer.Argument(help="job file: JSON lines or a YAML list of {id, command, args}")],
    out: Annotated[Path, typer.Option("--out", help="results folder: results.jsonl and DIR/<id>/ outputs")],
    workers: Annotated[int, typer.Option("--workers", help="processes (local) or CPUs (ray); 1 runs in this process")] = 1,
    backend: Annotated[str, typer.Option("--backend", help="local | ray")] = "local",
    address: Annotated[str | None, typer.Option("--address", help="Ray cluster address (default: a local Ray)")] = None,
    resume: Annotated[bool, typer.Option("--resume", help="continue a killed batch: run only unfinished jobs")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON summary object")] = False,
) -> None:
    """Run every job of JOBS (each a motionstack command line) and record each result as it finishes.

    Exit code 0 when every job succeeded, 1 when some failed (each failure is recorded in
    results.jsonl with its message), 2 when the batch itself could not run.
    """
    from ..batch import read_jobs, run_batch

    job_list = read_jobs(jobs, commands=_commands())
    console = Console(stderr=True)
    progress = Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                        TextColumn("{task.fields[failed]} failed"), TextColumn("{task.fields[rate]}"),
                        TimeElapsedColumn(), TimeRemainingColumn(), console=console,
                        disable=as_json or not console.is_terminal)
    state = {"failed": 0, "done": 0, "t0": time.perf_counter()}
    with progress:
        task = progress.add_task("jobs", total=len(job_list), failed=0, rate="")

        def on_record(rec: JobRecord) -> None:
            state["done"] += 1
            state["failed"] += rec["status"] != "ok"
            rate = state["done"] / max(time.perf_counter() - state["t0"], 1e-9)
            progress.update(task, advance=1, failed=state["failed"], rate=f"{rate:.1f} jobs/s")

        if backend not in ("local", "ray"):
            raise InvalidInput(f"`--backend` must be local or ray, got {backend!r}")
        summary: BatchSummary = run_batch(job_list, out, execute_job, workers=workers, backend=backend,  # type: ignore[arg-type]
                                          address=address, resume=resume, on_record=on_record)
        progress.update(task, completed=len(job_list))
    if as_json:
        typer.echo(json.dumps(summary.as_dict()))
    else:
        _print_summary(summary, out)
    if summary.failed:
        raise typer.Exit(1)  # the batch ran; some jobs failed (each is recorded with its message)


def _print_summary(summary: BatchSummary, out: Path) -> None:
    rate = "—" if summary.jobs_per_second is None else f"{summary.jobs_per_second:.1f}"
    typer.echo(f"{summary.jobs} jobs: {summary.ok} ok, {summary.failed} failed, {summary.skipped} already done; "
               f"{summary.seconds:.2f} s, {rate} jobs/s — results in {out / 'results.jsonl'}")
    if summary.failed:
        for rec in _failures(out / "results.jsonl", limit=5):
            print(f"motionstack: failed job {rec['id']}: {rec['error']}", file=sys.stderr)


def _failures(path: Path, *, limit: int) -> list[JobRecord]:
    from ..batch import ResultsFile

    found = []
    for rec in ResultsFile(path).records():
        if rec["status"] != "ok":
            found.append(rec)
            if len(found) == limit:
                break
    return found
