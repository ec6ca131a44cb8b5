"""Error reporting shared by the PDL2 checker, the PDL2 runner and the AL builder.

Every error found in a program carries the line and column of the offending text, a
caret context and the program's file name (:class:`~motionstack.errors.ProgramError`).
"""

from __future__ import annotations

from ..errors import ProgramError, ProgramLocation
from . import ast
from .instructions import SourceRef
from .parser import caret_context

__all__ = ["Diagnostics", "expression_start", "article"]


def expression_start(e: ast.Expr) -> ast.Location:
    """Where an expression begins (a binary node's own ``loc`` is its operator)."""
    while isinstance(e, ast.Binary):
        e = e.left
    return e.loc


def article(type_name: str) -> str:
    """``"an INTEGER"``, ``"a REAL"``: the type name with its indefinite article."""
    return ("an " if type_name[0] in "AEIOU" else "a ") + type_name


class Diagnostics:
    """Located errors and source references for one parsed program.

    Parameters
    ----------
    program : ast.Program
        The program whose text the errors quote.
    """

    def __init__(self, program: ast.Program) -> None:
        self.program = program
        self.lines = program.source.splitlines()

    def error(self, message: str, loc: ast.Location) -> ProgramError:
        """A :class:`ProgramError` at ``loc`` with a caret context (returned, not raised)."""
        context = caret_context(self.program.source, loc.line, loc.column)
        return ProgramError(message, location=ProgramLocation(loc.line, loc.column, context, self.program.filename))

    def source_ref(self, loc: ast.Location) -> SourceRef:
        """The :class:`SourceRef` (line, column, stripped line text, file) of ``loc``."""
        text = self.lines[loc.line - 1].strip() if 1 <= loc.line <= len(self.lines) else ""
        return SourceRef(loc.line, loc.column, text, self.program.filename)
