"""The registry of robot-program languages: name, file extensions, detection, parse, lower, emit.

Every program language is one :class:`Language`: it tells its text from others
(``detect``), parses it into a :class:`~motionstack.program.ast.Program` (``parse``) and
lowers that into the shared motion instructions of
:mod:`motionstack.program.instructions` (``lower``), which the executor runs whatever the
language; ``emit`` writes a program back as text (``None`` until a language can). PDL2
(``.pdl``, ``.pdl2``) and AL (``.al``) are registered here; a new language is one
:func:`register_language` call. This module reads no file: :func:`motionstack.io.load_program`
reads a program file and picks its language by extension.

>>> [lang.name for lang in LANGUAGES.values()]
['pdl2', 'al']
>>> get_language("al").extensions, language_for_extension(".PDL").name, detect_language("move ARM to C;").name
(('.al',), 'pdl2', 'al')
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, Protocol

from ..errors import InvalidInput
from ..quoting import short_repr

if TYPE_CHECKING:
    from . import ast
    from .instructions import Instruction

__all__ = [
    "LANGUAGES",
    "Language",
    "Lower",
    "Parse",
    "detect_language",
    "get_language",
    "language_for_extension",
    "parse",
    "register_language",
]


class Parse(Protocol):
    """``parse(text, *, filename=None) -> ast.Program``: program text to its syntax tree.

    Raises :class:`~motionstack.ProgramError` (with a location) for a syntax error.
    """

    def __call__(self, text: str, *, filename: str | None = None) -> ast.Program: ...


class Lower(Protocol):
    """``lower(program, *, positions, io, clock, cycles, joint_types, wait_timeout)`` → instructions.

    Checks the whole program first (raising :class:`~motionstack.ProgramError` before any
    instruction), then yields the motion instructions one at a time (SI units, each with
    its :class:`~motionstack.program.SourceRef`). The arguments are those of
    :func:`motionstack.program.interpret`, already validated: ``positions`` a mapping or
    ``None``, ``io`` a :class:`~motionstack.program.SimulatedIO`, ``clock`` a callable,
    ``joint_types`` a tuple or ``None``, ``wait_timeout`` in s.
    """

    def __call__(self, program: ast.Program, *, positions: Mapping[str, Any] | None, io: Any,
                 clock: Callable[[], float], cycles: int, joint_types: tuple[str, ...] | None,
                 wait_timeout: float) -> Iterator[Instruction]: ...


_NAME = re.compile(r"[a-z][a-z0-9_]*")
_EXTENSION = re.compile(r"\.[a-z0-9_]+")


@dataclass(frozen=True, slots=True, eq=False)
class Language:
    """One robot-program language, as the registry knows it.

    Attributes
    ----------
    name : str
        Lower-case identifier (``"pdl2"``): the ``language=`` of :func:`parse`,
        :func:`motionstack.io.load_program` and :func:`motionstack.execute.run_program`.
    extensions : tuple of str
        File extensions, lower case with the dot (``(".pdl", ".pdl2")``).
    detect : callable
        ``detect(text) -> bool``: whether program text is in this language (from its
        first words; cheap, no parsing).
    parse : Parse
        Program text → :class:`~motionstack.program.ast.Program` whose ``language`` is
        ``name``.
    lower : Lower
        The parsed program → an iterator of motion instructions.
    emit : callable or None
        ``emit(program) -> str``: the program as text in this language; ``None`` when
        the language cannot write programs.

    Raises
    ------
    InvalidInput
        A malformed name or extension, or a part that is not callable.
    """

    name: str
    extensions: tuple[str, ...]
    detect: Callable[[str], bool]
    parse: Parse
    lower: Lower
    emit: Callable[[ast.Program], str] | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not _NAME.fullmatch(self.name):
            raise InvalidInput(f"`name` must be a lower-case identifier (e.g. 'pdl2'), got {short_repr(self.name)}")
        ext = self.extensions
        if isinstance(ext, str) or not all(isinstance(e, str) and _EXTENSION.fullmatch(e) for e in ext) or not ext:
            raise InvalidInput(f"`extensions` must be a non-empty tuple of lower-case extensions with the dot "
                               f"(e.g. ('.pdl',)), got {short_repr(ext)}")
        object.__setattr__(self, "extensions", tuple(ext))
        for part in ("detect", "parse", "lower"):
            if not callable(getattr(self, part)):
                raise InvalidInput(f"`{part}` of language {self.name!r} must be callable")
        if self.emit is not None and not callable(self.emit):
            raise InvalidInput(f"`emit` of language {self.name!r} must be callable or None")

    def __repr__(self) -> str:
        return f"Language({self.name!r}, extensions={self.extensions!r})"


_REGISTRY: dict[str, Language] = {}

#: The registered languages by name, in registration order (read-only; add with
#: :func:`register_language`).
LANGUAGES: Mapping[str, Language] = MappingProxyType(_REGISTRY)


def _registered() -> str:
    return ", ".join(f"{lang.name} ({', '.join(lang.extensions)})" for lang in _REGISTRY.values())


def register_language(language: Language) -> Language:
    """Add ``language`` to the registry (:data:`LANGUAGES`) and return it.

    Raises
    ------
    InvalidInput
        ``language`` is not a :class:`Language`, or its name or one of its extensions is
        already registered.
    """
    if not isinstance(language, Language):
        raise InvalidInput(f"`language` must be a Language, got {type(language).__name__}")
    if language.name in _REGISTRY:
        raise InvalidInput(f"a program language named {language.name!r} is already registered; "
                           f"registered: {_registered()}")
    for ext in language.extensions:
        other = next((lang for lang in _REGISTRY.values() if ext in lang.extensions), None)
        if other is not None:
            raise InvalidInput(f"the extension {ext!r} already selects the language {other.name!r}; "
                               f"give {language.name!r} another one")
    _REGISTRY[language.name] = language
    return language


def get_language(name: str) -> Language:
    """The registered language called ``name`` (case-insensitive).

    Raises
    ------
    InvalidInput
        No language has that name (the message lists the registered ones).

    Examples
    --------
    >>> get_language("PDL2").extensions
    ('.pdl', '.pdl2')
    """
    found = _REGISTRY.get(name.lower()) if isinstance(name, str) else None
    if found is None:
        raise InvalidInput(f"unknown program language {short_repr(name)}; registered: {_registered()}")
    return found


def language_for_extension(extension: str) -> Language:
    """The registered language of a file extension (``".pdl"``, case-insensitive).

    Raises
    ------
    InvalidInput
        No language has that extension (the message lists the registered ones).

    Examples
    --------
    >>> language_for_extension(".al").name
    'al'
    """
    ext = extension.lower() if isinstance(extension, str) else extension
    found = next((lang for lang in _REGISTRY.values() if ext in lang.extensions), None)
    if found is None:
        shown = "(none)" if ext == "" else short_repr(ext)
        raise InvalidInput(f"no program language has the extension {shown}; registered: {_registered()} — "
                           "rename the file or give the language (language=… in Python, --language in the CLI)")
    return found


def detect_language(text: str) -> Language:
    """The registered language that recognises ``text`` (each language's ``detect``).

    Raises
    ------
    InvalidInput
        ``text`` is not a string; no language, or more than one, recognises it.

    Examples
    --------
    >>> detect_language("-- pick\\nPROGRAM p\\nBEGIN\\nEND p").name
    'pdl2'
    """
    if not isinstance(text, str):
        raise InvalidInput(f"`text` must be the program text (str), got {type(text).__name__}")
    found = [lang for lang in _REGISTRY.values() if lang.detect(text)]
    if len(found) != 1:
        which = "no registered language" if not found else "more than one language (" + ", ".join(
            lang.name for lang in found) + ")"
        raise InvalidInput(f"cannot tell the language of this program text: {which} recognises it; "
                           f"pass language= one of: {', '.join(_REGISTRY)}")
    return found[0]


def parse(text: str, *, language: str | None = None, filename: str | None = None) -> ast.Program:
    """Parse program text in a registered language.

    Parameters
    ----------
    text : str
        The program text (never a file name: files are read by
        :func:`motionstack.io.load_program`).
    language : str, optional
        A registered language's name (``"pdl2"``, ``"al"``); default: the one whose
        ``detect`` recognises the text (:func:`detect_language`).
    filename : str, optional
        Shown in errors and carried into the instructions' source references.

    Returns
    -------
    ast.Program
        With ``language`` the language's name.

    Raises
    ------
    ProgramError
        Syntax errors, with a ``location`` (line, column, caret context).
    InvalidInput
        ``text`` is not a string; the language is unknown or cannot be told.

    Examples
    --------
    >>> parse("move ARM to C via B where duration = 3*seconds;").body[0].vias[0].name
    'B'
    >>> parse("PROGRAM p\\nBEGIN\\n  DELAY 5\\nEND p\\n", language="pdl2").language
    'pdl2'
    """
    if not isinstance(text, str):
        raise InvalidInput(f"`text` must be the program text (str), got {type(text).__name__}")
    lang = detect_language(text) if language is None else get_language(language)
    return lang.parse(text, filename=filename)


# ---- PDL2 and AL ---------------------------------------------------------------------------


def _first_word(text: str) -> str | None:
    """The first word of ``text`` outside ``--`` comments, lower case (``None``: no word)."""
    if not isinstance(text, str):
        return None
    for line in text.splitlines():
        words = line.split("--")[0].split()
        if words:
            return words[0].lower()
    return None


def _parse_pdl2(text: str, *, filename: str | None = None) -> ast.Program:
    from .parser import parse_pdl2  # lark is imported on first parse

    return parse_pdl2(text, filename=filename)


def _parse_al(text: str, *, filename: str | None = None) -> ast.Program:
    from .parser import parse_al

    return parse_al(text, filename=filename)


def _lower_pdl2(program: ast.Program, *, positions: Mapping[str, Any] | None, io: Any,
                clock: Callable[[], float], cycles: int, joint_types: tuple[str, ...] | None,
                wait_timeout: float) -> Iterator[Instruction]:
    """Check the PDL2 program (names, types, VIA points, positions), then run it statement by statement."""
    from .checker import PDL2Checker
    from .pdl2_runner import PDL2Runner

    symbols = PDL2Checker(program, positions, joint_types).check()
    return PDL2Runner(program, symbols, io, clock, joint_types, wait_timeout).run(cycles)


def _lower_al(program: ast.Program, *, positions: Mapping[str, Any] | None, io: Any,
              clock: Callable[[], float], cycles: int, joint_types: tuple[str, ...] | None,
              wait_timeout: float) -> Iterator[Instruction]:
    """Check and build every AL move up front (AL has no control flow)."""
    from .al_builder import ALBuilder

    return iter(ALBuilder(program, positions, joint_types).build())


#: Comau PDL2 (the subset of docs/guide/programs.md): a program starts with ``PROGRAM``.
PDL2 = register_language(Language("pdl2", (".pdl", ".pdl2"), lambda text: _first_word(text) == "program",
                                  _parse_pdl2, _lower_pdl2))
#: Stanford AL (the subset of docs/guide/programs.md): a program is ``move`` statements.
AL = register_language(Language("al", (".al",), lambda text: _first_word(text) == "move", _parse_al, _lower_al))
