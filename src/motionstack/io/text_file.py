"""Reading a user's text file: one place that says *missing*, *a directory*, *too large* or *not UTF-8*."""

from __future__ import annotations

import os
from pathlib import Path

from ..errors import InvalidInput

__all__ = ["MAX_TEXT_BYTES", "display_path", "read_text_file"]

#: Largest program, positions, I/O or limits file read, bytes (4 MiB): these are
#: hand-written tables, and the bound keeps parsing time and memory small.
MAX_TEXT_BYTES = 4 * 1024 * 1024


def display_path(path: str | os.PathLike[str], *, limit: int = 80) -> str:
    """``path`` quoted for a message, at most ``limit`` characters (the end kept: the file name).

    Examples
    --------
    >>> display_path("/a/b/pack.pdl")
    "'/a/b/pack.pdl'"
    >>> len(display_path("/x" * 100 + "/pack.pdl"))
    82
    """
    text = os.fspath(path)
    text = text if isinstance(text, str) else text.decode(errors="replace")
    if len(text) > limit:
        text = "…" + text[-(limit - 1):]
    return repr(text)


def read_text_file(path: str | os.PathLike[str], what: str, *, max_bytes: int = MAX_TEXT_BYTES) -> str:
    """The UTF-8 text of the file ``path``.

    Parameters
    ----------
    path : path-like
        The file.
    what : str
        What the file is, for messages (``"positions file"``).
    max_bytes : int
        Largest accepted size, bytes.

    Returns
    -------
    str
        The file's text.

    Raises
    ------
    InvalidInput
        ``path`` does not exist, is a directory, is larger than ``max_bytes``, cannot be
        read, or is not UTF-8 (the message gives the byte offset).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "a.txt"
    >>> _ = f.write_text("hello", encoding="utf-8")
    >>> read_text_file(f, "text file")
    'hello'
    """
    if not isinstance(path, str | os.PathLike):
        raise InvalidInput(f"the {what} must be a path, got {type(path).__name__}")
    p = Path(path)
    shown = display_path(p)
    if p.is_dir():
        raise InvalidInput(f"{what} {shown} is a directory; give the file itself")
    if not p.exists():
        raise InvalidInput(f"{what} {shown} does not exist")
    try:
        with p.open("rb") as f:
            data = f.read(max_bytes + 1)
    except OSError as exc:
        raise InvalidInput(f"cannot read {what} {shown}: {exc.strerror or type(exc).__name__}") from None
    if len(data) > max_bytes:
        raise InvalidInput(f"{what} {shown} is larger than {max_bytes // (1024 * 1024)} MiB; "
                           "this is not a hand-written motionstack file")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InvalidInput(f"{what} {shown} is not UTF-8 text (byte {exc.start} is 0x{data[exc.start]:02x}); "
                           "save it as UTF-8") from None
