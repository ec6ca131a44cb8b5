"""Program files: text in a registered language (``.pdl``/``.pdl2`` PDL2, ``.al`` AL) → a parsed program."""

from __future__ import annotations

import os
from pathlib import Path

from ..errors import InvalidInput
from ..program import Language, ast, get_language, language_for_extension
from .text_file import read_text_file

__all__ = ["load_program", "program_language"]


def program_language(path: str | os.PathLike[str], *, language: str | None = None) -> Language:
    """The language of the program file ``path``: ``language`` if given, else by its extension.

    Raises
    ------
    InvalidInput
        ``language`` is not a registered name, or no registered language has the
        file's extension (the message lists the registered ones).

    Examples
    --------
    >>> program_language("pick.PDL").name, program_language("pick.txt", language="al").name
    ('pdl2', 'al')
    """
    if language is not None:
        return get_language(language)
    try:
        return language_for_extension(Path(path).suffix)
    except InvalidInput as exc:
        raise InvalidInput(f"cannot tell the language of {str(path)!r} from its extension: {exc}") from None


def load_program(
    path: str | os.PathLike[str], *, language: str | None = None, filename: str | None = None
) -> ast.Program:
    """Read and parse a program file.

    Parameters
    ----------
    path : path-like
        The program file (program text goes to :func:`motionstack.program.parse`).
    language : str, optional
        A registered language's name (``"pdl2"``, ``"al"``); default: by the file's
        extension (``.pdl``, ``.pdl2`` → pdl2; ``.al`` → al; :data:`motionstack.program.LANGUAGES`).
    filename : str, optional
        Name used in errors (default: ``path``).

    Returns
    -------
    ast.Program
        With ``filename`` set (default ``path``) and ``language`` the language's name.

    Raises
    ------
    InvalidInput
        ``path`` is not a path; the file is missing, a directory, unreadable or not
        UTF-8; the language is unknown or cannot be told from the extension.
    ProgramError
        Syntax errors, with a ``location`` (line, column, caret context, file).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "p.al"
    >>> _ = f.write_text("move ARM to C;\\n", encoding="utf-8")
    >>> load_program(f).body[0].target.name
    'C'
    """
    if not isinstance(path, str | os.PathLike):
        raise InvalidInput(f"`path` must be a program file path, got {type(path).__name__}")
    lang = program_language(path, language=language)
    text = read_text_file(path, "program file")
    return lang.parse(text, filename=filename or str(path))
