"""The ``motionstack`` command line.

This is the only package that parses arguments or prints. Commands live in one module
each, listed with their one-line help in :mod:`.registry`; :data:`app` imports a command's
module only when that command is used, so ``--help`` and ``--version`` answer at once.
User errors (:class:`~motionstack.MotionError`) become one line on stderr and exit code 2.
"""

from __future__ import annotations

import contextlib
import os
import sys
import warnings
from collections.abc import Sequence
from typing import Any, NoReturn, TextIO

import typer

from ..errors import AssumedLimitsWarning, MotionError
from .app import app
from .messages import one_line

__all__ = ["INTERNAL_ERROR", "app", "main"]

#: Exit code of an unexpected exception (a defect to report), apart from user errors' 2.
INTERNAL_ERROR = 3


def _fail(message: str, code: int = 2) -> NoReturn:
    _pending_warnings.clear()
    print(f"motionstack: error: {one_line(message)}", file=sys.stderr)
    sys.exit(code)


_pending_warnings: list[str] = []


def _show_warning(message: Warning | str, category: type[Warning], filename: str, lineno: int,
                  file: TextIO | None = None, line: str | None = None) -> None:
    """Collect library warnings (e.g. :class:`~motionstack.LimitWarning`), one line each.

    A robot model's own warning about assumed limits is dropped: the command says it in
    one short line, once per robot, for the robot it runs with (after ``--limits``).
    """
    if issubclass(category, AssumedLimitsWarning):
        return
    text = f"motionstack: warning: {one_line(str(message))}"
    if text not in _pending_warnings:
        _pending_warnings.append(text)


def _flush_warnings() -> None:
    for text in _pending_warnings:
        print(text, file=sys.stderr)
    _pending_warnings.clear()


def _numpy_quiet(args: Sequence[str]) -> contextlib.AbstractContextManager[Any]:
    """numpy's floating-point errors off for a command; ``--help`` and ``--version`` need no numpy."""
    if not args or "--help" in args or "--version" in args:
        return contextlib.nullcontext()
    import numpy as np  # lazy: start-up cost (the help and the version answer without it)

    return np.errstate(all="ignore")


def main(argv: list[str] | None = None) -> None:
    """Entry point of the ``motionstack`` console script.

    Every failure is one line on stderr: user errors (:class:`~motionstack.MotionError`,
    usage errors, unreadable or unwritable files, memory exhausted) exit with code 2,
    Ctrl-C with 130, and an unexpected exception — a defect — with :data:`INTERNAL_ERROR`
    (3); set ``MOTIONSTACK_DEBUG=1`` to see its traceback instead.
    Numerical ``RuntimeWarning`` s never reach the terminal (outputs are checked for
    finiteness instead); library warnings print as one line each after a command that
    succeeded (a failed command prints only its error line).
    """
    warnings.showwarning = _show_warning
    warnings.simplefilter("ignore", RuntimeWarning)
    try:
        with _numpy_quiet(sys.argv[1:] if argv is None else argv):
            code = app(args=argv, prog_name="motionstack", standalone_mode=False)
    except (KeyboardInterrupt, typer.Abort):  # Ctrl-C, in the command or in a prompt
        print("motionstack: interrupted", file=sys.stderr)
        sys.exit(130)
    except typer.Exit as exc:
        _flush_warnings()
        sys.exit(getattr(exc, "exit_code", 0))
    except MotionError as exc:
        _fail(str(exc))
    except typer.TyperException as exc:  # usage errors: unknown option, missing value, bad number
        ctx = getattr(exc, "ctx", None)
        if type(exc).__name__ == "NoArgsIsHelpError":  # no arguments at all: the help is the answer
            if text := exc.format_message():  # (the rich help printed itself already)
                print(text)
            sys.exit(2)
        where = f" (see {ctx.command_path} --help)" if ctx is not None else " (see motionstack --help)"
        message = exc.format_message() if hasattr(exc, "format_message") else str(exc)
        _fail(message + where, getattr(exc, "exit_code", 2) or 2)
    except OSError as exc:  # a path that is a directory, a full disk, no permission
        what = f"{exc.filename}: " if exc.filename else ""
        _fail(f"{what}{exc.strerror or exc}")
    except UnicodeDecodeError as exc:
        _fail(f"a file is not UTF-8 text ({exc.reason} at byte {exc.start}) — save it as UTF-8")
    except MemoryError:  # a size no check foresaw: still one line, never a traceback
        _fail("not enough memory for this request — use a coarser rate, a shorter motion or smaller inputs")
    except RecursionError:
        _fail("an input is nested too deeply to read")
    except Exception as exc:  # a defect of motionstack, not of the input: one line, its own exit code
        if os.environ.get("MOTIONSTACK_DEBUG"):
            raise
        _fail(f"internal error {type(exc).__name__}: {exc} — please report it with the command line "
              "(MOTIONSTACK_DEBUG=1 shows the traceback)", INTERNAL_ERROR)
    if code == 130:  # typer returns a Ctrl-C inside a command as exit code 130, without a word
        print("motionstack: interrupted", file=sys.stderr)
        sys.exit(130)
    _flush_warnings()
    sys.exit(code if isinstance(code, int) else 0)
