"""Job files: what a batch runs, read and checked before anything runs.

A job file is JSON lines (one object per line) or YAML holding a list; each job is::

    {"id": "p1", "command": "ptp", "args": ["--q0", "0,0", "--q1", "1,2", "--vmax", "1"]}

``args`` are exactly what one would type after ``motionstack <command>``. Input files in
``args`` are relative to the job file; relative paths given to the output options
(``--out``, ``--events``, ``--plot``, ``--report``, ``--animate``) are placed in the job's
own output folder ``DIR/<id>/``. Ids are unique and safe as folder names.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..errors import InvalidInput
from ..io import display_path, read_yaml_file

__all__ = ["OUTPUT_OPTIONS", "Job", "read_jobs"]

OUTPUT_OPTIONS = ("--out", "--events", "--plot", "--report", "--animate")
_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,127}$")
_MAX_JOBS = 10_000_000
_MAX_BYTES = 1 << 30
_MAX_LINE = 1 << 20      # characters in one JSON line (a job is a short command line)
_MAX_JSON_DEPTH = 16     # nesting of brackets in one line: a job needs 2


@dataclass(frozen=True, slots=True)
class Job:
    """One command of a batch.

    Attributes
    ----------
    id : str
        Unique, usable as a folder name (letters, digits, ``_.-``; up to 128 characters).
    command : str
        A ``motionstack`` command (``ptp``, ``run``, ``move``, ``plan``, ``retime`` …).
    args : tuple of str
        Its arguments, as on the command line.
    base : Path
        The job file's folder: relative input paths are resolved from it.
    """

    id: str
    command: str
    args: tuple[str, ...]
    base: Path

    def arguments(self, out_dir: Path) -> list[str]:
        """The command line to run: relative output paths moved into ``out_dir / id``, and ``--json``."""
        args = list(self.args)
        for i, a in enumerate(args[:-1]):
            if a in OUTPUT_OPTIONS and not Path(args[i + 1]).is_absolute():
                args[i + 1] = str(out_dir / self.id / args[i + 1])
        for i, a in enumerate(args):
            name, eq, value = a.partition("=")
            if eq and name in OUTPUT_OPTIONS and not Path(value).is_absolute():
                args[i] = f"{name}={out_dir / self.id / value}"
        if "--json" not in args:
            args.append("--json")
        return [self.command, *args]


def _job(raw: object, where: str, base: Path, commands: frozenset[str] | None) -> Job:
    if not isinstance(raw, dict):
        raise InvalidInput(f"{where}: a job must be an object with `id`, `command` and `args`, got {type(raw).__name__}")
    extra = set(raw) - {"id", "command", "args"}
    if extra:
        raise InvalidInput(f"{where}: unknown job field(s) {', '.join(sorted(map(str, extra)))[:80]} — a job has id, command, args")
    jid, command, args = raw.get("id"), raw.get("command"), raw.get("args", [])
    if not isinstance(jid, str) or not _ID.match(jid):
        shown = repr(jid)[:60]
        raise InvalidInput(f"{where}: `id` must be a string of letters, digits, '_', '.', '-' "
                           f"(a folder name), got {shown}")
    if not isinstance(command, str) or (commands is not None and command not in commands):
        choices = "" if commands is None else f"; choose one of: {', '.join(sorted(commands))}"
        raise InvalidInput(f"{where}: job {jid!r} has unknown `command` {str(command)[:40]!r}{choices}")
    if not isinstance(args, list) or not all(isinstance(a, str | int | float) and not isinstance(a, bool) for a in args):
        raise InvalidInput(f"{where}: job {jid!r}: `args` must be a list of strings (as on the command line)")
    return Job(jid, command, tuple(str(a) for a in args), base)


def _lines(p: Path) -> Iterator[tuple[int, str]]:
    """The lines of a JSON-lines job file, read one at a time (a big file is never held whole)."""
    with p.open("rb") as f:
        for n, raw in enumerate(f, start=1):
            if len(raw) > _MAX_LINE:
                raise InvalidInput(f"{p.name} line {n} is longer than {_MAX_LINE:,} bytes — a job is one short command line")
            try:
                yield n, raw.decode("utf-8")
            except UnicodeDecodeError as exc:
                raise InvalidInput(f"job file {display_path(p.name)} is not UTF-8 text "
                                   f"(line {n}, byte {exc.start + 1})") from None


def _no_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise _Duplicate(key)
        out[key] = value
    return out


class _Duplicate(Exception):
    pass


def _depth(line: str) -> int:
    """Deepest bracket nesting of a JSON line (strings included: an over-estimate is safe)."""
    depth = best = 0
    for ch in line:
        if ch in "[{":
            depth += 1
            best = max(best, depth)
        elif ch in "]}":
            depth -= 1
    return best


def _json_object(line: str, where: str) -> object:
    if _depth(line) > _MAX_JSON_DEPTH:
        raise InvalidInput(f"{where}: nesting is deeper than {_MAX_JSON_DEPTH} levels — a job is "
                           '{"id": …, "command": …, "args": [...]}')
    try:
        return json.loads(line, object_pairs_hook=_no_duplicates)
    except json.JSONDecodeError as exc:
        raise InvalidInput(f"{where}, column {exc.colno}: not a JSON object ({exc.msg})") from None
    except _Duplicate as exc:
        raise InvalidInput(f"{where}: duplicate key {str(exc.args[0])[:40]!r}; each key may appear once") from None
    except (ValueError, RecursionError) as exc:  # an integer of more than 4300 digits
        raise InvalidInput(f"{where}: not a JSON object ({str(exc)[:80]})") from None


def read_jobs(path: str | Path, *, commands: frozenset[str] | None = None) -> list[Job]:
    """Read and check a job file (``.jsonl``/``.json`` lines, or ``.yaml``/``.yml`` holding a list).

    Parameters
    ----------
    path : path-like
        The job file.
    commands : frozenset of str, optional
        The commands a job may name (the CLI passes its own list).

    Returns
    -------
    list of Job
        In file order.

    Raises
    ------
    InvalidInput
        The file is missing, a directory, too large or malformed; a job is malformed; or
        two jobs share an id (nothing runs then). Messages give the line (JSON lines) or
        the job's index (YAML).
    """
    p = Path(path)
    if p.is_dir():
        raise InvalidInput(f"job file {display_path(p)} is a directory — give the .jsonl or .yaml file")
    if not p.is_file():
        raise InvalidInput(f"job file {display_path(p)} not found")
    if p.stat().st_size > _MAX_BYTES:
        raise InvalidInput(f"job file {display_path(p)} is larger than 1 GiB — split it")
    base = p.resolve().parent
    name = p.name if len(p.name) <= 40 else p.name[:39] + "…"  # messages stay one short line
    jobs: list[Job] = []
    if p.suffix.lower() in (".yaml", ".yml"):
        # The one safe loader: no aliases, no duplicate keys, bounded nesting and size.
        data = read_yaml_file(p, "job file").data
        if not isinstance(data, list):
            raise InvalidInput(f"job file {display_path(name)}: a YAML job file holds a list of jobs")
        jobs = [_job(raw, f"{name} job {i + 1}", base, commands) for i, raw in enumerate(data)]
    else:
        for n, line in _lines(p):
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            jobs.append(_job(_json_object(line, f"{name} line {n}"), f"{name} line {n}", base, commands))
            if len(jobs) > _MAX_JOBS:
                raise InvalidInput(f"job file {name} holds more than {_MAX_JOBS:,} jobs — split it")
    seen: dict[str, int] = {}
    for i, job in enumerate(jobs):
        if job.id in seen:
            raise InvalidInput(f"job file {name}: id {job.id!r} is used by jobs {seen[job.id] + 1} and {i + 1} — ids must be unique")
        seen[job.id] = i
    if not jobs:
        raise InvalidInput(f"job file {name} holds no jobs")
    return jobs
