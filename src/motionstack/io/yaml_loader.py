"""The one safe YAML loader for motionstack's input files (positions, I/O scripts, limits,
scenes, batch jobs, ROS trajectories).

Two ways in, with the same refusals and the same messages:

- :func:`read_yaml_file` / :func:`load_yaml_document` (and :func:`load_yaml_text`): plain
  data with the line and column of every value, scalars resolved (numbers, booleans, …).
  For hand-written files.
- :func:`load_yaml_events`: plain data built straight from libyaml's event stream, about
  20× faster, scalars **not** resolved (a plain scalar is a ``str``, a quoted one a
  :class:`Quoted`, so the caller converts a whole column of numbers in one vectorised
  step and can tell ``'0.5'`` from ``0.5``). For large machine-written files (a
  10 000-point ROS trajectory is 450 000 YAML events, ~35 s to compose).

What both refuse, and why (hand-written tables never need these, and each is a way a
hostile or careless file costs unbounded time or memory, or silently changes meaning):

- **aliases** (``*name``): refused altogether, so a kilobyte "billion laughs" file cannot
  expand to gigabytes; the error points at the first alias. (Anchors alone are harmless.)
- **duplicate keys** in one mapping (YAML lets the last silently win): refused with the
  line and column of the repeated key and the line of the first.
- **nesting deeper than** :data:`MAX_DEPTH` levels: a one-line error, never a
  ``RecursionError``.
- **oversized input**: files larger than :data:`~motionstack.io.text_file.MAX_TEXT_BYTES`
  (the sample files read with :func:`load_yaml_events` are bounded by their own byte
  limit and the sample budget instead); and in :func:`load_yaml_document`, more than
  :data:`MAX_NODES` values (a long line of numbers takes PyYAML about 12 µs per value to
  compose).
- non-scalar mapping keys, more than one document, and every tag the safe loader does not
  know (no host object is ever built).

What :func:`load_yaml_document` adds: YAML 1.2 floats without a dot or with an unsigned
exponent (``1e308``, ``1.5e3``) are numbers, not the strings YAML 1.1 makes of them.
Everything else follows PyYAML's safe schema (``ON``/``OFF``/``yes``/``no`` are booleans).

Errors are :class:`~motionstack.errors.InvalidInput`, one line, naming the file, line and
column and what to do; quoted input is cut to 80 characters.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, TypeVar

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from ..errors import InvalidInput
from ..quoting import short_repr
from .text_file import display_path, read_text_file

__all__ = ["MAX_DEPTH", "MAX_NODES", "Quoted", "YamlDocument", "load_yaml_document", "load_yaml_events",
           "load_yaml_text", "read_yaml_file"]

#: Deepest accepted nesting of collections (a positions file needs 3).
MAX_DEPTH = 16
#: Most values (scalars and collections) in one file: hand-written tables hold hundreds;
#: the bound keeps a long line of numbers from costing more than about a second to load.
MAX_NODES = 50_000

Path_ = tuple[Any, ...]
T = TypeVar("T")

# YAML 1.2 core-schema floats that YAML 1.1 (PyYAML) reads as strings: 1e308, 1.5e3, 1E-3.
_FLOAT_12 = re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$")


_MAP = "tag:yaml.org,2002:map"
_SEQ = "tag:yaml.org,2002:seq"


# ---- the refusals' messages, one wording for both readers ------------------------------------

def _alias_message(anchor: str) -> str:
    return f"YAML aliases are not allowed (*{short_repr(anchor, limit=40)[1:-1]}); write the value out"


def _depth_message() -> str:
    return f"nesting is deeper than {MAX_DEPTH} levels; flatten the data (no motionstack file needs more)"


def _duplicate_message(key: Any, first_line: int | None) -> str:
    first = f" (first on line {first_line})" if first_line is not None else ""
    return f"duplicate key {short_repr(key)}{first}; each key may appear once"


def _tag_message(tag: str) -> str:
    return f"the tag {short_repr(tag, limit=60)} is not supported here; remove it"


_KEY_MESSAGE = "mapping keys must be plain values (names or numbers)"


def _at(mark: yaml.Mark | None) -> str:
    return f", line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""


class _Refused(Exception):
    def __init__(self, message: str, mark: yaml.Mark | None) -> None:
        super().__init__(message)
        self.message = message
        self.mark = mark


try:  # libyaml's event parser: ~10× faster than the pure-Python scanner on a long line of numbers
    from yaml.cyaml import CParser as _EventParser
except ImportError:  # pragma: no cover - PyYAML built without libyaml
    _EventParser = None


class _Checks(yaml.composer.Composer):
    """The composer with aliases refused and nesting depth and node count bounded."""

    _depth = 0
    _nodes = 0

    def compose_node(self, parent: Node | None, index: Any) -> Node | None:
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise _Refused(_alias_message(event.anchor), event.start_mark)
        self._nodes += 1
        if self._nodes > MAX_NODES:
            raise _Refused(f"more than {MAX_NODES:,} values; this is not a hand-written motionstack file",
                           self.peek_event().start_mark)
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                raise _Refused(_depth_message(), self.peek_event().start_mark)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


class _PyLoader(_Checks, yaml.reader.Reader, yaml.scanner.Scanner, yaml.parser.Parser,
                yaml.constructor.SafeConstructor, yaml.resolver.Resolver):
    """PyYAML's pure-Python safe loader with the checked composer."""

    def __init__(self, stream: str) -> None:
        yaml.reader.Reader.__init__(self, stream)
        yaml.scanner.Scanner.__init__(self)
        yaml.parser.Parser.__init__(self)
        yaml.composer.Composer.__init__(self)
        yaml.constructor.SafeConstructor.__init__(self)
        yaml.resolver.Resolver.__init__(self)


if _EventParser is not None:
    class _Loader(_Checks, _EventParser, yaml.constructor.SafeConstructor, yaml.resolver.Resolver):
        """libyaml events, the checked Python composer, PyYAML's safe constructor."""

        def __init__(self, stream: str) -> None:
            _EventParser.__init__(self, stream)
            yaml.composer.Composer.__init__(self)
            yaml.constructor.SafeConstructor.__init__(self)
            yaml.resolver.Resolver.__init__(self)
else:  # pragma: no cover - PyYAML built without libyaml
    _Loader = _PyLoader  # type: ignore[misc]

#: A syntax error in a text up to this size is re-read by the pure-Python parser, whose
#: messages point where the problem was seen (libyaml's point at the end of the input).
_RETRY_CHARS = 65_536

for _cls in {_Loader, _PyLoader}:
    _cls.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_12, list("-+0123456789."))


@dataclass(frozen=True, slots=True)
class YamlDocument:
    """A parsed YAML file: plain data plus where each part was written.

    Attributes
    ----------
    data : object
        Mappings as ``dict`` (keys in file order), sequences as ``list``, scalars as
        ``str``/``int``/``float``/``bool``/``None`` (and the safe schema's dates).
    origin : str
        What and where the document is, for messages (``"positions file 'p.yaml'"``).
    marks : dict
        Path (tuple of keys and indices) → (line, column) of the value, both 1-based.
    key_marks : dict
        Path → (line, column) of the mapping key that holds the value.
    """

    data: Any
    origin: str
    marks: dict[Path_, tuple[int, int]] = field(default_factory=dict)
    key_marks: dict[Path_, tuple[int, int]] = field(default_factory=dict)

    def where(self, path: Path_ = (), *, key: bool = False) -> str:
        """``"line L, column C"`` of the value at ``path`` (its key with ``key=True``), or of
        its nearest located ancestor; ``""`` when nothing is located (an empty file)."""
        table = self.key_marks if key else self.marks
        p = tuple(path)
        while True:
            if p in table:
                line, col = table[p]
                return f"line {line}, column {col}"
            if key and p in self.marks:
                line, col = self.marks[p]
                return f"line {line}, column {col}"
            if not p:
                return ""
            p = p[:-1]

    def error(self, message: str, path: Path_ = (), *, key: bool = False) -> InvalidInput:
        """An :class:`InvalidInput` ``"<origin>, line L, column C: <message>"`` (returned, not raised)."""
        where = self.where(path, key=key)
        return InvalidInput(f"{self.origin}{', ' + where if where else ''}: {message}")

    def located(self, path: Path_, check: Callable[[], T], *, key: bool = False) -> T:
        """Run ``check()``; an :class:`InvalidInput` it raises gains this document's line and
        column of ``path`` (the message is kept; a leading ``origin:`` is not repeated)."""
        try:
            return check()
        except InvalidInput as exc:
            text = str(exc)
            if text.startswith(self.origin + ": "):
                text = text[len(self.origin) + 2:]
            raise self.error(text, path, key=key) from None


def _mark(node: Node) -> tuple[int, int]:
    return node.start_mark.line + 1, node.start_mark.column + 1


def _build(loader: _Loader, node: Node, path: Path_, doc: YamlDocument) -> Any:
    doc.marks[path] = _mark(node)
    if isinstance(node, MappingNode | SequenceNode) and node.tag not in (_MAP, _SEQ):
        raise _Refused(_tag_message(node.tag), node.start_mark)
    if isinstance(node, MappingNode):
        loader.flatten_mapping(node)  # merge keys (<<) with inline mappings
        out: dict[Any, Any] = {}
        first: dict[Any, tuple[int, int]] = {}
        for key_node, value_node in node.value:
            if not isinstance(key_node, ScalarNode):
                raise _Refused(_KEY_MESSAGE, key_node.start_mark)
            key = _scalar(loader, key_node)
            if key in out:
                raise _Refused(_duplicate_message(key, first[key][0]), key_node.start_mark)
            first[key] = _mark(key_node)
            doc.key_marks[path + (key,)] = _mark(key_node)
            out[key] = _build(loader, value_node, path + (key,), doc)
        return out
    if isinstance(node, SequenceNode):
        return [_build(loader, item, path + (i,), doc) for i, item in enumerate(node.value)]
    return _scalar(loader, node)


def _scalar(loader: _Loader, node: Node) -> Any:
    """A scalar's value; a number Python cannot hold (an integer of more than 4300 digits)
    is refused with its location instead of escaping as ``ValueError``."""
    try:
        return loader.construct_object(node, deep=True)
    except ValueError as exc:
        raise _Refused(f"the value {short_repr(getattr(node, 'value', ''), limit=40)} cannot be read "
                       f"({_message(exc, 60)})", node.start_mark) from None


def _message(text: str, limit: int = 120) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[: limit - 1] + "…"


def load_yaml_document(text: str, origin: str) -> YamlDocument:
    """Parse one YAML document safely (see the module docstring for what is refused).

    Parameters
    ----------
    text : str
        The YAML text.
    origin : str
        What the text is, for messages (e.g. ``"positions file 'p.yaml'"``).

    Returns
    -------
    YamlDocument
        Data and the line and column of every value; ``data`` is None for an empty text.

    Raises
    ------
    InvalidInput
        Not YAML, more than one document, an alias, a duplicate key, nesting deeper than
        :data:`MAX_DEPTH`, a non-scalar key or an unknown tag — with line and column.

    Examples
    --------
    >>> load_yaml_document("v: [1e308, 1.5e-3]", "example").data
    {'v': [1e+308, 0.0015]}
    >>> load_yaml_document("a: 1\\na: 2", "example").data
    Traceback (most recent call last):
    ...
    motionstack.errors.InvalidInput: example, line 2, column 1: duplicate key 'a' (first on line 1); each key may appear once
    """
    if not isinstance(text, str):
        raise InvalidInput(f"{origin}: YAML text must be a str, got {type(text).__name__}")
    try:
        return _parse(_Loader, text, origin)
    except yaml.YAMLError as first:
        exc: yaml.YAMLError = first
        if _Loader is not _PyLoader and len(text) <= _RETRY_CHARS:
            try:
                _parse(_PyLoader, text, origin)
            except yaml.YAMLError as again:
                exc = again
        raise _syntax_error(origin, exc) from None


def _syntax_error(origin: str, exc: yaml.YAMLError) -> InvalidInput:
    """``"<origin> is not valid YAML at line L, column C: <problem>"``."""
    mark = getattr(exc, "problem_mark", None)
    where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
    problem = getattr(exc, "problem", None) or str(exc)
    return InvalidInput(f"{origin} is not valid YAML{where}: {_message(problem)}")


def _parse(cls: type, text: str, origin: str) -> YamlDocument:
    doc = YamlDocument(None, origin)
    loader = None
    try:
        loader = cls(text)  # the reader checks the characters here (NUL, control bytes)
        node = loader.get_single_node()
        data = None if node is None else _build(loader, node, (), doc)
    except _Refused as exc:
        raise InvalidInput(f"{origin}{_at(exc.mark)}: {exc.message}") from None
    except RecursionError:  # pragma: no cover - MAX_DEPTH keeps the composer far from the limit
        raise InvalidInput(f"{origin}: nesting is too deep") from None
    finally:
        if loader is not None:
            loader.dispose()
    return YamlDocument(data, origin, doc.marks, doc.key_marks)


def load_yaml_text(text: str, origin: str) -> Any:
    """The data of :func:`load_yaml_document` (without the locations).

    Raises
    ------
    InvalidInput
        As :func:`load_yaml_document`.
    """
    return load_yaml_document(text, origin).data


def read_yaml_file(path: str | os.PathLike[str], what: str) -> YamlDocument:
    """Read and safely parse a YAML file.

    Parameters
    ----------
    path : path-like
        The file.
    what : str
        What it is, for messages (``"positions file"``).

    Returns
    -------
    YamlDocument
        With ``origin`` = ``"<what> '<path>'"``.

    Raises
    ------
    InvalidInput
        As :func:`~motionstack.io.text_file.read_text_file` and :func:`load_yaml_document`.
    """
    return load_yaml_document(read_text_file(path, what), f"{what} {display_path(path)}")


# ---- large machine-written files: plain data from the event stream ---------------------------

_EventLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class Quoted(str):
    """A quoted YAML scalar from :func:`load_yaml_events` (always a string, never a number)."""

    __slots__ = ()


def load_yaml_events(text: str, origin: str) -> Any:
    """Plain data (dicts, lists, unresolved scalars) of one YAML document, or None if empty.

    The fast reader for large machine-written files (see the module docstring): a plain
    scalar is a ``str`` (``None`` never: an empty plain scalar is ``""``), a quoted one a
    :class:`Quoted`; the caller resolves numbers. The same refusals and messages as
    :func:`load_yaml_document`; the size of ``text`` is the caller's to bound.

    Raises
    ------
    InvalidInput
        Not YAML, an alias, a duplicate key, too deep, a tag, a non-scalar key or several
        documents — one line with the line and column.

    Examples
    --------
    >>> load_yaml_events("a: [1, '2']", "example")
    {'a': ['1', '2']}
    >>> load_yaml_events("a: 1\\na: 2", "example")
    Traceback (most recent call last):
    ...
    motionstack.errors.InvalidInput: example, line 2, column 1: duplicate key 'a' (first on line 1); each key may appear once
    """
    if not isinstance(text, str):
        raise InvalidInput(f"{origin}: YAML text must be a str, got {type(text).__name__}")
    stack: list[Any] = []     # open containers; a dict's pending key sits beside it
    keys: list[Any] = []
    lines: list[dict[str, int] | None] = []   # a mapping's key -> line of the key (for messages)
    root: Any = None
    documents = 0
    try:
        for event in yaml.parse(text, Loader=_EventLoader):
            kind = type(event)
            if kind is yaml.ScalarEvent:
                if event.tag is not None and not (event.implicit[0] or event.implicit[1]):
                    raise _Refused(_tag_message(event.tag), event.start_mark)
                value: Any = event.value if not event.style else Quoted(event.value)  # plain: None or ""
            elif kind is yaml.MappingStartEvent or kind is yaml.SequenceStartEvent:
                if event.tag is not None and not event.implicit:
                    raise _Refused(_tag_message(event.tag), event.start_mark)
                if len(stack) >= MAX_DEPTH:
                    raise _Refused(_depth_message(), event.start_mark)
                value = {} if kind is yaml.MappingStartEvent else []
            elif kind is yaml.MappingEndEvent or kind is yaml.SequenceEndEvent:
                stack.pop()
                keys.pop()
                lines.pop()
                continue
            elif kind is yaml.AliasEvent:
                raise _Refused(_alias_message(event.anchor), event.start_mark)
            elif kind is yaml.DocumentStartEvent:
                documents += 1
                if documents > 1:
                    raise _Refused("more than one YAML document; keep one (remove the `---` line)",
                                   event.start_mark)
                continue
            else:
                continue
            if not stack:
                root = value
            else:
                top = stack[-1]
                if type(top) is list:
                    top.append(value)
                elif keys[-1] is None:       # this value is a key
                    if type(value) is not str and type(value) is not Quoted:
                        raise _Refused(_KEY_MESSAGE, event.start_mark)
                    key = str(value)
                    seen = lines[-1]
                    if key in top:
                        raise _Refused(_duplicate_message(key, seen.get(key) if seen else None), event.start_mark)
                    if seen is not None:
                        seen[key] = event.start_mark.line + 1
                    keys[-1] = key
                else:
                    top[keys[-1]] = value
                    keys[-1] = None
            if type(value) is dict or type(value) is list:
                stack.append(value)
                keys.append(None)
                lines.append({} if type(value) is dict else None)
    except _Refused as exc:
        raise InvalidInput(f"{origin}{_at(exc.mark)}: {exc.message}") from None
    except yaml.YAMLError as first:
        exc_: yaml.YAMLError = first
        if _EventLoader is not yaml.SafeLoader and len(text) <= _RETRY_CHARS:
            try:  # the pure-Python parser's marks point where the problem was seen
                for _ in yaml.parse(text, Loader=yaml.SafeLoader):
                    pass
            except yaml.YAMLError as again:
                exc_ = again
        raise _syntax_error(origin, exc_) from None
    return root
