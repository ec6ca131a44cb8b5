"""The lark front ends of PDL2 and AL: program text → :class:`~motionstack.program.ast.Program`.

The grammars ``pdl2.lark`` and ``al.lark`` ship as package data and are compiled once, on
first use (LALR(1) with lark's contextual lexer). The languages are registered (and
chosen) in :mod:`motionstack.program.languages`. Every syntax error becomes a
:class:`~motionstack.errors.ProgramError` with the line, the column, the offending token,
the tokens that would have been accepted and a caret context::

    syntax error: unexpected 'OPEN', expected a position, a name, POS, JNTP, …
      MOVE TO
             ^
"""

from __future__ import annotations

import functools
from importlib import resources
from pathlib import Path

import lark
from lark import Token, Transformer, v_args
from lark.exceptions import (
    UnexpectedCharacters,
    UnexpectedEOF,
    UnexpectedInput,
    UnexpectedToken,
    VisitError,
)

from ..errors import InvalidInput, ProgramError, ProgramLocation
from . import ast

__all__ = ["MAX_PROGRAM_LINES", "MAX_TOKEN_CHARS", "caret_context", "parse_al", "parse_pdl2"]

_MAX_EXPECTED = 14

# What a terminal means, for "expected …" lists (keywords and punctuation print as written).
_DESCRIPTIONS = {
    "NAME": "a name",
    "NUMBER": "a number",
    "STRING": "a 'string'",
    "SYSVAR": "a $variable",
    "_NL": "end of line",
    "$END": "end of program",
}


@functools.cache
def _parser(grammar_name: str) -> lark.Lark:
    grammar = resources.files("motionstack.program").joinpath(f"{grammar_name}.lark").read_text(encoding="utf-8")
    return lark.Lark(grammar, parser="lalr", propagate_positions=True, maybe_placeholders=True)


def caret_context(source: str, line: int, column: int) -> str:
    """The source line ``line`` with a caret under ``column`` (both 1-based)."""
    lines = source.splitlines()
    text = lines[line - 1] if 1 <= line <= len(lines) else ""
    text = text.expandtabs(1)
    col = max(column - 1, 0)
    if len(text) > _CONTEXT_CHARS:  # a window of the line around the column, never the whole line
        start = max(0, min(col - _CONTEXT_CHARS // 2, len(text) - _CONTEXT_CHARS))
        window = text[start:start + _CONTEXT_CHARS]
        head = "…" if start > 0 else ""
        tail = "…" if start + _CONTEXT_CHARS < len(text) else ""
        text, col = head + window + tail, col - start + len(head)
    return f"{text}\n{' ' * col}^"


_CONTEXT_CHARS = 80  # characters of a source line quoted in an error


def parse_pdl2(text: str, *, filename: str | None = None) -> ast.Program:
    """Parse PDL2 program text (the ``pdl2`` language's ``parse``).

    Parameters
    ----------
    text : str
        The program text.
    filename : str, optional
        Shown in errors and carried into the instructions' source references.

    Returns
    -------
    ast.Program

    Raises
    ------
    ProgramError
        A syntax error: message with the offending token and the expected ones, and a
        ``location`` (line, column, caret context); more than :data:`MAX_PROGRAM_LINES`
        lines; a name or number longer than :data:`MAX_TOKEN_CHARS` characters.
    InvalidInput
        ``text`` is not a string.

    Examples
    --------
    >>> parse_pdl2("PROGRAM p\\nBEGIN\\n  DELAY 5\\nEND p\\n").name
    'p'
    """
    return _parse(text, "pdl2", filename)


def parse_al(text: str, *, filename: str | None = None) -> ast.Program:
    """Parse AL program text (the ``al`` language's ``parse``).

    Parameters and errors as for :func:`parse_pdl2`.

    Examples
    --------
    >>> parse_al("move ARM to C via B where duration = 3*seconds;").body[0].vias[0].name
    'B'
    """
    return _parse(text, "al", filename)


def _location(line: int, column: int, filename: str | None, source: str | None = None) -> ProgramLocation:
    return ProgramLocation(line, column, caret_context(source, line, column) if source is not None else None, filename)


def _parse(source: str, grammar: str, filename: str | None) -> ast.Program:
    if not isinstance(source, str):
        raise InvalidInput(f"`text` must be the program text (str), got {type(source).__name__}")
    n_lines = source.count("\n") + 1
    if n_lines > MAX_PROGRAM_LINES:
        raise ProgramError(f"the program has {n_lines:,} lines; at most {MAX_PROGRAM_LINES:,} are accepted "
                           "(parsing takes about 0.1 ms per line) — split it",
                           location=_location(MAX_PROGRAM_LINES + 1, 1, filename))
    parser = _parser(grammar)
    too_deep = "program nests too deeply to parse"
    try:
        tree = parser.parse(source)
    except UnexpectedInput as exc:
        raise _syntax_error(exc, source, filename, parser) from None
    except RecursionError:
        raise ProgramError(too_deep, location=_location(1, 1, filename)) from None
    builder = _PDL2Builder(source, filename) if grammar == "pdl2" else _ALBuilder(source, filename)
    try:
        _check_token_lengths(tree, source, filename)
        return builder.transform(tree)
    except VisitError as exc:
        if isinstance(exc.orig_exc, ProgramError):
            raise exc.orig_exc from None
        if isinstance(exc.orig_exc, RecursionError):
            raise ProgramError(too_deep, location=_location(1, 1, filename)) from None
        raise
    except RecursionError:
        raise ProgramError(too_deep, location=_location(1, 1, filename)) from None


#: Most lines of one program: parsing is linear (about 0.1 ms a line), so this bounds it to
#: a few seconds.
MAX_PROGRAM_LINES = 20_000

#: Longest accepted name or number, characters: beyond it a message quoting the name would
#: not fit on a line, and a number's digits would pass Python's int conversion limit (4300).
MAX_TOKEN_CHARS = 256


def _check_token_lengths(tree: lark.Tree, source: str, filename: str | None) -> None:
    """ProgramError at the first name or number longer than :data:`MAX_TOKEN_CHARS`."""
    for token in tree.scan_values(lambda v: isinstance(v, Token) and len(v) > MAX_TOKEN_CHARS):
        line, column = int(token.line or 1), int(token.column or 1)
        kind = "number" if token.type == "NUMBER" else "name" if token.type == "NAME" else "word"
        raise ProgramError(f"a {kind} of {len(token):,} characters ({str(token)[:20]}…): at most "
                           f"{MAX_TOKEN_CHARS} are accepted", location=_location(line, column, filename, source))


# ---- syntax errors ------------------------------------------------------------------------


def _describe_terminal(parser: lark.Lark, name: str) -> str:
    if name in _DESCRIPTIONS:
        return _DESCRIPTIONS[name]
    try:
        pattern = parser.get_terminal(name).pattern
    except KeyError:
        return name
    if isinstance(pattern, lark.lexer.PatternStr):
        return pattern.value.upper() if "i" in pattern.flags else repr(pattern.value)
    return name.lower()


def _show_token(token: Token) -> str:
    if token.type == "$END":
        return "end of program"
    if token.type == "_NL":
        return "end of line"
    text = str(token)
    return repr(text if len(text) <= 30 else text[:27] + "...")


# Terminals that may start an expression, and the binary operators: long lists of these are
# summarised as "an expression" / "an operator".
_EXPRESSION_START = frozenset({"NAME", "NUMBER", "STRING", "SYSVAR", "TRUE", "FALSE", "ON", "OFF", "POS",
                               "JNTP", "VEC", "NOT", "PLUS", "MINUS", "LPAR"})
_OPERATORS = frozenset({"AND", "OR", "DIV", "MOD", "STAR", "SLASH", "PLUS", "MINUS", "EQ", "NE", "LT",
                        "LE", "GT", "GE"})


def _expected(parser: lark.Lark, names: set[str] | frozenset[str]) -> str:
    names = set(names)
    summary = []
    if {"NAME", "NUMBER", "LPAR"} <= names:
        names -= _EXPRESSION_START
        summary.append("an expression")
    if len(names & _OPERATORS) >= 4:
        names -= _OPERATORS
        summary.append("an operator")
    # Describe, de-duplicate and sort: descriptions ("a name") first, then keywords, punctuation.
    words = sorted({_describe_terminal(parser, n) for n in names}, key=lambda w: (not w[0].islower(), w.startswith("'"), w))
    words = summary + words
    if len(words) > _MAX_EXPECTED:
        words = words[:_MAX_EXPECTED] + ["…"]
    return ", ".join(words)


def _syntax_error(exc: UnexpectedInput, source: str, filename: str | None, parser: lark.Lark) -> ProgramError:
    line = getattr(exc, "line", None)
    column = getattr(exc, "column", None)
    if not isinstance(line, int) or line < 1:  # end of input: point after the last character
        lines = source.splitlines() or [""]
        line, column = len(lines), len(lines[-1]) + 1
    if not isinstance(column, int) or column < 1:
        column = 1
    if isinstance(exc, UnexpectedToken):
        found = _show_token(exc.token)
        expected = exc.accepts or exc.expected
        message = f"syntax error: unexpected {found}, expected {_expected(parser, expected)}"
    elif isinstance(exc, UnexpectedCharacters):
        allowed = exc.allowed or set()
        message = f"syntax error: unexpected character {exc.char!r}" + (
            f", expected {_expected(parser, allowed)}" if allowed else ""
        )
    elif isinstance(exc, UnexpectedEOF):
        message = f"syntax error: unexpected end of program, expected {_expected(parser, set(exc.expected))}"
    else:  # pragma: no cover - lark has no other UnexpectedInput kinds
        message = f"syntax error: {exc}"
    return ProgramError(message, location=_location(line, column, filename, source))


# ---- tree → AST ---------------------------------------------------------------------------


def _loc(item: Token | lark.tree.Meta) -> ast.Location:
    return ast.Location(int(getattr(item, "line", 1) or 1), int(getattr(item, "column", 1) or 1))


def _number(token: Token) -> ast.Number:
    text = str(token)
    value: int | float = int(text) if text.isdigit() else float(text)
    return ast.Number(value=value, text=text, loc=_loc(token))


@v_args(meta=True)
class _Expressions(Transformer):
    """The expression rules shared by both languages."""

    def __init__(self, source: str, filename: str | None) -> None:
        super().__init__()
        self.source = source
        self.filename = filename

    def number(self, meta, children):
        return _number(children[0])

    def binary(self, meta, children):
        left, op, right = children
        return ast.Binary(op=str(op).upper(), left=left, right=right, loc=_loc(op))

    def unary(self, meta, children):
        op, operand = children
        return ast.Unary(op=str(op).upper(), operand=operand, loc=_loc(op))


@v_args(meta=True)
class _PDL2Builder(_Expressions):
    def start(self, meta, children):
        return children[0]

    def program(self, meta, children):
        name, *middle, end = children
        decls: tuple[ast.Declaration, ...] = ()
        if len(middle) == 2:
            decls, (cycle, begin, body) = middle
        else:
            (cycle, begin, body), = middle
        return ast.Program(
            language="pdl2", name=str(name), end_name=ast.Name(name=str(end), loc=_loc(end)),
            declarations=decls, body=body, cycle=cycle, source=self.source, filename=self.filename,
            loc=_loc(meta), begin=begin,
        )

    def var_section(self, meta, children):
        return tuple(children)

    def decl(self, meta, children):
        *names, type_name, init = children
        return ast.Declaration(
            names=tuple(ast.Name(name=str(n), loc=_loc(n)) for n in names),
            type=type_name, init=init, loc=_loc(meta),
        )

    def type_name(self, meta, children):
        return str(children[0]).upper()

    def body(self, meta, children):
        cycle, stmts = children
        return cycle is not None, _loc(meta), stmts

    def stmt_list(self, meta, children):
        return tuple(children)

    def move(self, meta, children):
        verb, arm, trajectory, dest, with_items, advance = children
        return ast.Move(
            fly=str(verb).upper() == "MOVEFLY", arm=arm, trajectory=trajectory, destination=dest,
            with_items=with_items or (), advance=advance is not None, loc=_loc(verb),
        )

    def arm(self, meta, children):
        return children[0]

    def trajectory(self, meta, children):
        return str(children[0]).lower()

    def frame(self, meta, children):
        return str(children[0]).lower()

    def dest_to(self, meta, children):
        target, via = children
        return ast.To(target=target, via=via, loc=_loc(meta))

    def via(self, meta, children):
        return children[0]

    def dest_near(self, meta, children):
        return ast.Near(target=children[0], distance=children[1], loc=_loc(meta))

    def dest_away(self, meta, children):
        return ast.Away(distance=children[0], loc=_loc(meta))

    def dest_relative(self, meta, children):
        return ast.Relative(offset=children[0], frame=children[1], loc=_loc(meta))

    def dest_about(self, meta, children):
        return ast.About(axis=children[0], angle=children[1], frame=children[2], loc=_loc(meta))

    def dest_by(self, meta, children):
        return ast.By(deltas=tuple(children), loc=_loc(meta))

    def dest_for(self, meta, children):
        return ast.For(distance=children[0], target=children[1], loc=_loc(meta))

    def with_clause(self, meta, children):
        return tuple(children)

    def with_item(self, meta, children):
        name, value = children
        return ast.WithItem(name=str(name).upper(), value=value, loc=_loc(name))

    def hand(self, meta, children):
        verb, hand = children
        return ast.HandAction(action=str(verb).lower(), hand=hand, loc=_loc(verb))

    def wait(self, meta, children):
        return ast.Wait(condition=children[0], loc=_loc(meta))

    def delay(self, meta, children):
        return ast.Delay(milliseconds=children[0], loc=_loc(meta))

    def if_stmt(self, meta, children):
        cond, then, otherwise = children
        return ast.If(condition=cond, then=then, otherwise=otherwise, loc=_loc(meta))

    def else_clause(self, meta, children):
        return children[0]

    def assign(self, meta, children):
        target, value = children
        return ast.Assign(target=target, value=value, loc=_loc(meta))

    def lvalue(self, meta, children):
        token = children[0]
        if token.type == "NAME":
            return ast.Name(name=str(token), loc=_loc(token))
        return ast.SysVar(name=str(token).upper(), index=children[1], loc=_loc(token))

    def boolean(self, meta, children):
        token = children[0]
        return ast.Boolean(value=token.type in ("TRUE", "ON"), text=str(token).upper(), loc=_loc(token))

    def string(self, meta, children):
        token = children[0]
        return ast.String(value=str(token)[1:-1], loc=_loc(token))

    def name(self, meta, children):
        return ast.Name(name=str(children[0]), loc=_loc(children[0]))

    def sysvar(self, meta, children):
        token, index = children
        return ast.SysVar(name=str(token).upper(), index=index, loc=_loc(token))

    def pos_literal(self, meta, children):
        return ast.PosLiteral(args=tuple(children), loc=_loc(meta))

    def jntp_literal(self, meta, children):
        return ast.JntpLiteral(args=tuple(children), loc=_loc(meta))

    def vec_literal(self, meta, children):
        return ast.VecLiteral(args=tuple(children), loc=_loc(meta))


@v_args(meta=True)
class _ALBuilder(_Expressions):
    def start(self, meta, children):
        stem = Path(self.filename).stem if self.filename else "al"
        first = children[0].loc if children else ast.Location(1, 1)
        return ast.Program(
            language="al", name=stem, end_name=None, declarations=(), body=tuple(children),
            cycle=False, source=self.source, filename=self.filename, loc=first, begin=first,
        )

    def move(self, meta, children):
        arm, target, linearly, vias, *clauses = children
        duration = first = None
        for kind, expr in clauses:
            if kind == "with":
                if duration is not None:
                    raise ProgramError("`with duration` is given twice; give the total duration once",
                                       location=_location(expr.loc.line, expr.loc.column, self.filename, self.source))
                duration = expr
            else:
                if first is not None:
                    raise ProgramError("`where duration` is given twice; it sets the first segment's duration once",
                                       location=_location(expr.loc.line, expr.loc.column, self.filename, self.source))
                first = expr
        return ast.AlMove(
            arm=ast.Name(name=str(arm), loc=_loc(arm)), target=ast.Name(name=str(target), loc=_loc(target)),
            linearly=linearly is not None, vias=vias or (), duration=duration, first_duration=first,
            loc=_loc(meta),
        )

    def via(self, meta, children):
        return tuple(ast.Name(name=str(t), loc=_loc(t)) for t in children)

    def with_duration(self, meta, children):
        return "with", children[0]

    def where_duration(self, meta, children):
        return "where", children[0]

    def unit(self, meta, children):
        return ast.Unit(name=str(children[0]), loc=_loc(children[0]))
