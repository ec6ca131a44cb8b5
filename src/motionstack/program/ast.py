"""The abstract syntax tree of PDL2 and AL programs: frozen dataclasses, no behaviour.

:func:`motionstack.program.parse` builds these from program text; the interpreter walks
them top-down. Every node carries the 1-based ``line`` and ``column`` of the text it came
from (``loc``), so that interpretation errors and motion instructions can name it.
Values are kept as written — millimetres, degrees, percent — and converted to SI by the
interpreter, at the boundary.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

__all__ = [
    "Location",
    "Number",
    "Boolean",
    "String",
    "Name",
    "SysVar",
    "Unary",
    "Binary",
    "PosLiteral",
    "JntpLiteral",
    "VecLiteral",
    "Unit",
    "Expr",
    "Declaration",
    "To",
    "Near",
    "Away",
    "Relative",
    "About",
    "By",
    "For",
    "Destination",
    "WithItem",
    "Move",
    "HandAction",
    "Wait",
    "Delay",
    "If",
    "Assign",
    "AlMove",
    "Statement",
    "Program",
    "TYPE_NAMES",
]

#: The PDL2 data types of the subset.
TYPE_NAMES = ("POSITION", "JOINTPOS", "VECTOR", "INTEGER", "REAL", "BOOLEAN")

TypeName = Literal["POSITION", "JOINTPOS", "VECTOR", "INTEGER", "REAL", "BOOLEAN"]


@dataclass(frozen=True, slots=True)
class Location:
    """1-based line and column of a node's first character (or of its operator)."""

    line: int
    column: int


# ---- expressions ------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, kw_only=True)
class Number:
    """A numeric literal; ``value`` is an ``int`` for INTEGER literals, ``float`` for REAL."""

    value: int | float
    text: str
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class Boolean:
    """``TRUE``/``FALSE``/``ON``/``OFF``."""

    value: bool
    text: str
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class String:
    """A ``'quoted'`` string (only meaningful as a POS configuration string)."""

    value: str
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class Name:
    """A variable (PDL2) or frame (AL) name, as written."""

    name: str
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class SysVar:
    """A predefined ``$`` variable, upper-cased (``$DIN``), with its ``[index]`` if any."""

    name: str
    index: Expr | None
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class Unary:
    """``-x``, ``+x`` or ``NOT x``; ``loc`` is the operator's."""

    op: Literal["-", "+", "NOT"]
    operand: Expr
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class Binary:
    """``left op right``; ``op`` upper-cased (``'+'``, ``'DIV'``, ``'AND'``, ``'<>'``, …);
    ``loc`` is the operator's."""

    op: str
    left: Expr
    right: Expr
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class PosLiteral:
    """``POS(x, y, z, e1, e2, e3[, 'config'])``: mm, ZYZ degrees."""

    args: tuple[Expr, ...]
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class JntpLiteral:
    """``JNTP(j1, …, jn)``: joint values in degrees (mm for prismatic joints)."""

    args: tuple[Expr, ...]
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class VecLiteral:
    """``VEC(x, y, z)``: a vector in mm."""

    args: tuple[Expr, ...]
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class Unit:
    """An AL unit name in a dimensioned expression (``seconds`` in ``3*seconds``)."""

    name: str
    loc: Location


Expr = Number | Boolean | String | Name | SysVar | Unary | Binary | PosLiteral | JntpLiteral | VecLiteral | Unit


# ---- declarations -----------------------------------------------------------------------


@dataclass(frozen=True, slots=True, kw_only=True)
class Declaration:
    """``name, … : TYPE [(initial value)]`` in the VAR section."""

    names: tuple[Name, ...]
    type: TypeName
    init: Expr | None
    loc: Location


# ---- MOVE destinations ------------------------------------------------------------------


@dataclass(frozen=True, slots=True, kw_only=True)
class To:
    """``TO target [VIA via]``."""

    target: Expr
    via: Expr | None
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class Near:
    """``NEAR target BY distance`` (mm)."""

    target: Expr
    distance: Expr
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class Away:
    """``AWAY distance`` (mm)."""

    distance: Expr
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class Relative:
    """``RELATIVE offset IN TOOL|BASE`` (offset a VECTOR in mm)."""

    offset: Expr
    frame: Literal["tool", "base"]
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class About:
    """``ABOUT axis BY angle IN TOOL|BASE`` (angle in degrees)."""

    axis: Expr
    angle: Expr
    frame: Literal["tool", "base"]
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class By:
    """``BY {d1, …, dn}``: joint increments in degrees (mm for prismatic joints)."""

    deltas: tuple[Expr, ...]
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class For:
    """``FOR distance TO target`` (mm)."""

    distance: Expr
    target: Expr
    loc: Location


Destination = To | Near | Away | Relative | About | By | For


# ---- statements -------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, kw_only=True)
class WithItem:
    """``$NAME = value`` in a WITH clause; ``name`` upper-cased."""

    name: str
    value: Expr
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class Move:
    """``MOVE|MOVEFLY [ARM[n]] [JOINT|LINEAR|CIRCULAR] destination [WITH …] [ADVANCE]``.

    ``trajectory`` is None when not written (joint motion, the PDL2 default).
    """

    fly: bool
    arm: Expr | None
    trajectory: Literal["joint", "linear", "circular"] | None
    destination: Destination
    with_items: tuple[WithItem, ...]
    advance: bool
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class HandAction:
    """``OPEN HAND n`` / ``CLOSE HAND n``."""

    action: Literal["open", "close"]
    hand: Expr
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class Wait:
    """``WAIT FOR condition`` (the subset accepts ``$DIN[n] = ON|OFF``)."""

    condition: Expr
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class Delay:
    """``DELAY ms``."""

    milliseconds: Expr
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class If:
    """``IF condition THEN … [ELSE …] ENDIF``; ``otherwise`` is None without ELSE."""

    condition: Expr
    then: tuple[Statement, ...]
    otherwise: tuple[Statement, ...] | None
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class Assign:
    """``target := value``; the target is a variable or ``$BASE``/``$TOOL``/``$DOUT[n]``."""

    target: Name | SysVar
    value: Expr
    loc: Location


@dataclass(frozen=True, slots=True, kw_only=True)
class AlMove:
    """AL ``move ARM to C [linearly] [via B, …] [with duration = …] [where duration = …];``."""

    arm: Name
    target: Name
    linearly: bool
    vias: tuple[Name, ...]
    duration: Expr | None
    first_duration: Expr | None
    loc: Location


Statement = Move | HandAction | Wait | Delay | If | Assign | AlMove


@dataclass(frozen=True, slots=True, kw_only=True)
class Program:
    """A parsed program.

    Attributes
    ----------
    language : str
        The name of the registered :class:`~motionstack.program.Language` that parsed it
        (``"pdl2"``, ``"al"``): it lowers the program into motion instructions.
    name : str
        ``PROGRAM name`` (PDL2), or the file stem / ``"al"`` for AL.
    end_name : Name or None
        The name after ``END`` (PDL2), checked against ``name`` by the interpreter.
    declarations : tuple of Declaration
    body : tuple of Statement
    cycle : bool
        ``BEGIN CYCLE``: the body repeats.
    source : str
        The program text (for error contexts and :class:`SourceRef` texts).
    filename : str or None
    loc : Location
        Where the program starts (``PROGRAM``; ``BEGIN`` for the cycle start).
    begin : Location
    """

    language: str
    name: str
    end_name: Name | None
    declarations: tuple[Declaration, ...]
    body: tuple[Statement, ...]
    cycle: bool
    source: str
    filename: str | None
    loc: Location
    begin: Location
