"""The PDL2 static checker: every name declared, every expression of the type its place needs.

Runs eagerly, over all branches, before any instruction is produced: undefined names,
type mismatches, CIRCULAR moves without VIA, malformed configuration strings, missing
positions and bad WITH clauses are found here, with line and column.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from ..errors import InvalidInput
from . import ast
from ._diagnostics import Diagnostics, article, expression_start
from .instructions import JointTarget, PoseTarget
from .positions import check_config, lookup_position

__all__ = ["INT_MAX", "WITH_VARIABLES", "NUMERIC_TYPES", "TARGET_TYPES", "Symbol", "PDL2Checker"]

#: Largest PDL2 INTEGER (32-bit).
INT_MAX = 2**31 - 1
#: The predefined variables a WITH clause may set.
WITH_VARIABLES = ("$PROG_SPD_OVR", "$PROG_ACC_OVR", "$PROG_DEC_OVR", "$LIN_SPD")
#: PDL2 number types.
NUMERIC_TYPES = ("INTEGER", "REAL")
#: PDL2 types a motion can go to.
TARGET_TYPES = ("POSITION", "JOINTPOS")
_ASSIGNABLE_SYSVARS = "$BASE, $TOOL, $TOOL_MASS, $TOOL_CNTR, $DOUT[n]"
_COMPARISONS = ("=", "<>", "<", "<=", ">", ">=")


@dataclass(slots=True)
class Symbol:
    """A declared PDL2 variable: its name as declared, type, declaration, initial value,
    the positions-file value that replaces it (SI), and whether the program assigns it."""

    name: str
    type: str
    loc: ast.Location
    init: ast.Expr | None
    from_file: PoseTarget | JointTarget | None = None
    assigned: bool = False


class PDL2Checker(Diagnostics):
    """Static checks of a PDL2 program: names, types, shapes — everything known before running.

    Every branch is checked, so an error in an ``ELSE`` that a run would never reach is
    still found. :meth:`check` returns the symbol table the runner starts from.

    Parameters
    ----------
    program : ast.Program
        A parsed PDL2 program.
    positions : mapping of str to PoseTarget or JointTarget, optional
        The taught positions (SI); None when no positions were given.
    joint_types : tuple of {"revolute", "prismatic"}, optional
        The robot's joints; checks joint counts when given.
    """

    def __init__(self, program: ast.Program, positions: Mapping[str, PoseTarget | JointTarget] | None,
                 joint_types: tuple[str, ...] | None) -> None:
        super().__init__(program)
        self.positions = positions
        self.joint_types = joint_types
        self.symbols: dict[str, Symbol] = {}

    # -- names and types
    def symbol(self, name: ast.Name) -> Symbol:
        """The declared symbol of ``name``; ProgramError (with a close match) if undeclared."""
        sym = self.symbols.get(name.name.lower())
        if sym is None:
            known = [s.name for s in self.symbols.values()]
            close = difflib.get_close_matches(name.name, known, n=1)
            hint = f" — did you mean `{close[0]}`?" if close else " — declare it in the VAR section"
            raise self.error(f"undefined name `{name.name}`{hint}", name.loc)
        return sym

    def describe(self, expr: ast.Expr, type_name: str) -> str:
        """How an expression is named in a type-mismatch message."""
        if isinstance(expr, ast.Name):
            return f"`{expr.name}` ({type_name})"
        return article(type_name)

    def expect(self, expr: ast.Expr, allowed: Sequence[str], what: str) -> str:
        """The type of ``expr``; ProgramError unless it is one of ``allowed``."""
        t = self.type_of(expr)
        if t not in allowed:
            want = " or ".join(allowed)
            raise self.error(f"type mismatch: {what} must be {want}, got {self.describe(expr, t)}", expression_start(expr))
        return t

    def type_of(self, e: ast.Expr) -> str:
        """The PDL2 type of an expression (checked recursively), e.g. ``"REAL"``."""
        if isinstance(e, ast.Number):
            if isinstance(e.value, int):
                if e.value > INT_MAX:
                    raise self.error(f"INTEGER literal {e.text} is out of range (largest {INT_MAX})", e.loc)
                return "INTEGER"
            if not math.isfinite(e.value):
                raise self.error(f"REAL literal {e.text} is out of range", e.loc)
            return "REAL"
        if isinstance(e, ast.Boolean):
            return "BOOLEAN"
        if isinstance(e, ast.String):
            return "STRING"
        if isinstance(e, ast.Name):
            return self.symbol(e).type
        if isinstance(e, ast.SysVar):
            if e.name in ("$DIN", "$DOUT"):
                if e.index is None:
                    raise self.error(f"`{e.name}` needs an index: write {e.name}[n]", e.loc)
                self.expect(e.index, ("INTEGER",), f"the index of {e.name}")
                return "BOOLEAN"
            raise self.error(
                f"`{e.name}` cannot be read in an expression; readable predefined variables: $DIN[n], $DOUT[n]", e.loc
            )
        if isinstance(e, ast.Unary):
            if e.op == "NOT":
                return self.expect(e.operand, ("BOOLEAN",), "the operand of NOT")
            return self.expect(e.operand, NUMERIC_TYPES, f"the operand of unary `{e.op}`")
        if isinstance(e, ast.Binary):
            return self.binary_type(e)
        if isinstance(e, ast.PosLiteral):
            if len(e.args) not in (6, 7):
                raise self.error(
                    f"POS needs 6 numbers x, y, z (mm), A, B, C (ZYZ degrees) and an optional configuration "
                    f"string, got {len(e.args)} arguments", e.loc)
            for i, a in enumerate(e.args[:6]):
                self.expect(a, NUMERIC_TYPES, f"POS argument {i + 1} ({'xyzABC'[i]})")
            if len(e.args) == 7:
                cfg = e.args[6]
                if not isinstance(cfg, ast.String):
                    raise self.error(
                        f"type mismatch: POS argument 7 must be a configuration string such as 'S E W', got "
                        f"{self.describe(cfg, self.type_of(cfg))}", cfg.loc)
                try:
                    check_config(cfg.value, what="configuration string")
                except InvalidInput as exc:
                    raise self.error(str(exc), cfg.loc) from None
            return "POSITION"
        if isinstance(e, ast.JntpLiteral):
            for i, a in enumerate(e.args):
                self.expect(a, NUMERIC_TYPES, f"JNTP argument {i + 1}")
            if self.joint_types is not None and len(e.args) != len(self.joint_types):
                raise self.error(
                    f"JNTP gives {len(e.args)} joint values; the robot has {len(self.joint_types)} joints", e.loc)
            return "JOINTPOS"
        if isinstance(e, ast.VecLiteral):
            if len(e.args) != 3:
                raise self.error(f"VEC needs 3 numbers x, y, z (mm), got {len(e.args)}", e.loc)
            for i, a in enumerate(e.args):
                self.expect(a, NUMERIC_TYPES, f"VEC argument {i + 1} ({'xyz'[i]})")
            return "VECTOR"
        raise self.error(f"`{getattr(e, 'name', e)}` is not a PDL2 expression", e.loc)

    def binary_type(self, e: ast.Binary) -> str:
        """The type of a binary expression; ProgramError for operands it cannot take."""
        op = e.op
        if op in ("AND", "OR"):
            self.expect(e.left, ("BOOLEAN",), f"the left operand of {op}")
            self.expect(e.right, ("BOOLEAN",), f"the right operand of {op}")
            return "BOOLEAN"
        if op in ("=", "<>"):
            lt, rt = self.type_of(e.left), self.type_of(e.right)
            if lt in NUMERIC_TYPES and rt in NUMERIC_TYPES or lt == rt == "BOOLEAN":
                return "BOOLEAN"
            raise self.error(
                f"type mismatch: `{op}` compares two numbers or two BOOLEANs, got "
                f"{self.describe(e.left, lt)} and {self.describe(e.right, rt)}", e.loc)
        what = "compares" if op in _COMPARISONS else "needs"
        if op in ("DIV", "MOD"):
            self.expect(e.left, ("INTEGER",), f"the left operand of {op}")
            self.expect(e.right, ("INTEGER",), f"the right operand of {op}")
            return "INTEGER"
        lt = self.type_of(e.left)
        rt = self.type_of(e.right)
        for side, t, x in (("left", lt, e.left), ("right", rt, e.right)):
            if t not in NUMERIC_TYPES:
                raise self.error(
                    f"type mismatch: `{op}` {what} INTEGER or REAL operands, got {self.describe(x, t)} on the {side}",
                    expression_start(x))
        if op in _COMPARISONS:
            return "BOOLEAN"
        if op == "/":
            return "REAL"
        return "INTEGER" if lt == rt == "INTEGER" else "REAL"

    def assignable(self, target: str, value: str) -> bool:
        """Whether a value of type ``value`` may be stored in a ``target`` variable."""
        return target == value or (target == "REAL" and value == "INTEGER")

    # -- declarations and statements
    def check(self) -> dict[str, Symbol]:
        """Check declarations and every statement (all branches); return the symbol table."""
        prog = self.program
        if prog.end_name is not None and prog.end_name.name.lower() != prog.name.lower():
            raise self.error(f"`END {prog.end_name.name}` does not match `PROGRAM {prog.name}`", prog.end_name.loc)
        for decl in prog.declarations:
            for n in decl.names:
                key = n.name.lower()
                if key in self.symbols:
                    first = self.symbols[key]
                    raise self.error(f"`{n.name}` is declared twice (first on line {first.loc.line})", n.loc)
                if decl.init is not None:
                    t = self.type_of(decl.init)
                    if not self.assignable(decl.type, t):
                        raise self.error(
                            f"type mismatch: the initial value of `{n.name}` ({decl.type}) must be "
                            f"{article(decl.type)}, got {self.describe(decl.init, t)}", expression_start(decl.init))
                self.symbols[key] = Symbol(n.name, decl.type, n.loc, decl.init)
        self.mark_assigned(prog.body)
        for decl in prog.declarations:
            for n in decl.names:
                self.check_position_value(self.symbols[n.name.lower()])
        self.statements(prog.body)
        return self.symbols

    def mark_assigned(self, body: Sequence[ast.Statement]) -> None:
        """Mark the variables that some statement of ``body`` assigns (any branch)."""
        for s in body:
            if isinstance(s, ast.Assign) and isinstance(s.target, ast.Name):
                sym = self.symbols.get(s.target.name.lower())
                if sym is not None:
                    sym.assigned = True
            elif isinstance(s, ast.If):
                self.mark_assigned(s.then)
                self.mark_assigned(s.otherwise or ())

    def check_position_value(self, sym: Symbol) -> None:
        """Give a POSITION/JOINTPOS variable its positions-file value, or fail if it can have none."""
        if sym.type not in TARGET_TYPES:
            return
        found = None if self.positions is None else lookup_position(self.positions, sym.name)
        if found is not None:
            key, value = found
            want = PoseTarget if sym.type == "POSITION" else JointTarget
            if not isinstance(value, want):
                got = "a POSITION (pos:)" if isinstance(value, PoseTarget) else "a JOINTPOS (joints:)"
                raise self.error(
                    f"type mismatch: `{sym.name}` is declared {sym.type} but the positions file gives {got} for "
                    f"`{key}` — change the declaration or the entry", sym.loc)
            if isinstance(value, JointTarget) and self.joint_types is not None and value.q.size != len(self.joint_types):
                raise self.error(
                    f"positions entry `{key}` has {value.q.size} joint values; the robot has "
                    f"{len(self.joint_types)} joints", sym.loc)
            sym.from_file = dataclasses.replace(value, name=sym.name)
            return
        if sym.init is None and not sym.assigned:
            where = "no positions file was given" if self.positions is None else f"the positions file has no entry `{sym.name}`"
            raise self.error(
                f"missing position: {sym.type} `{sym.name}` has no value — {where} and the program never assigns it; "
                f"teach it (`motionstack teach --name {sym.name} …`) or give it an initial value", sym.loc)

    def statements(self, body: Sequence[ast.Statement]) -> None:
        """Check each statement of ``body``."""
        for s in body:
            self.statement(s)

    def statement(self, s: ast.Statement) -> None:
        """Check one statement."""
        if isinstance(s, ast.Move):
            self.move(s)
        elif isinstance(s, ast.HandAction):
            self.expect(s.hand, ("INTEGER",), "the hand number")
        elif isinstance(s, ast.Wait):
            self.wait_condition(s)
        elif isinstance(s, ast.Delay):
            self.expect(s.milliseconds, NUMERIC_TYPES, "the DELAY time (ms)")
        elif isinstance(s, ast.If):
            self.expect(s.condition, ("BOOLEAN",), "the IF condition")
            self.statements(s.then)
            self.statements(s.otherwise or ())
        elif isinstance(s, ast.Assign):
            self.assign(s)
        else:  # an AL statement cannot reach a PDL2 program through parse()
            raise self.error(f"{type(s).__name__} is not a PDL2 statement", s.loc)

    def wait_condition(self, s: ast.Wait) -> tuple[ast.Expr, ast.Expr | None]:
        """The ``$DIN[n]`` and value a WAIT FOR waits on; ProgramError for other conditions."""
        c = s.condition
        if isinstance(c, ast.SysVar) and c.name == "$DIN":
            self.type_of(c)
            return c, None
        if isinstance(c, ast.Binary) and c.op == "=" and isinstance(c.left, ast.SysVar) and c.left.name == "$DIN":
            self.type_of(c.left)
            self.expect(c.right, ("BOOLEAN",), "the value waited for")
            return c.left, c.right
        raise self.error("WAIT FOR supports `WAIT FOR $DIN[n] = ON` (or OFF) only", expression_start(c))

    def assign(self, s: ast.Assign) -> None:
        """Check an assignment to a variable, ``$BASE``/``$TOOL``, ``$TOOL_MASS``/``$TOOL_CNTR`` or ``$DOUT[n]``."""
        t = s.target
        vt = self.type_of(s.value)
        if isinstance(t, ast.Name):
            sym = self.symbol(t)
            if not self.assignable(sym.type, vt):
                raise self.error(
                    f"type mismatch: cannot assign {self.describe(s.value, vt)} to `{sym.name}` ({sym.type}, "
                    f"declared on line {sym.loc.line})", expression_start(s.value))
            return
        if t.name in ("$BASE", "$TOOL"):
            if t.index is not None:
                raise self.error(f"`{t.name}` takes no index", t.loc)
            if vt != "POSITION":
                raise self.error(
                    f"type mismatch: `{t.name}` is a frame and needs a POSITION, got {self.describe(s.value, vt)}",
                    expression_start(s.value))
            return
        if t.name in ("$TOOL_MASS", "$TOOL_CNTR"):
            if t.index is not None:
                raise self.error(f"`{t.name}` takes no index", t.loc)
            if t.name == "$TOOL_MASS":
                self.expect(s.value, NUMERIC_TYPES, "the tool mass $TOOL_MASS (kg)")
            elif vt not in ("POSITION", "VECTOR"):
                raise self.error(
                    "type mismatch: `$TOOL_CNTR` is the tool's centre of mass in the tool frame and needs a "
                    f"POSITION or VECTOR (mm), got {self.describe(s.value, vt)}", expression_start(s.value))
            return
        if t.name == "$DOUT":
            if t.index is None:
                raise self.error("`$DOUT` needs an index: write $DOUT[n] := ON", t.loc)
            self.expect(t.index, ("INTEGER",), "the index of $DOUT")
            if vt != "BOOLEAN":
                raise self.error(
                    f"type mismatch: `$DOUT[n]` needs ON/OFF (BOOLEAN), got {self.describe(s.value, vt)}", expression_start(s.value))
            return
        if t.name == "$DIN":
            raise self.error("`$DIN[n]` is a digital input and cannot be assigned; outputs are $DOUT[n]", t.loc)
        if t.name in WITH_VARIABLES:
            raise self.error(f"`{t.name}` is set per motion here: write MOVE … WITH {t.name}=…", t.loc)
        raise self.error(f"cannot assign `{t.name}`; assignable predefined variables: {_ASSIGNABLE_SYSVARS}", t.loc)

    def move(self, s: ast.Move) -> None:
        """Check a MOVE: destination, VIA rules, joint counts and the WITH clause."""
        d = s.destination
        traj = s.trajectory
        if s.arm is not None:
            self.expect(s.arm, ("INTEGER",), "the arm number")
        if traj == "circular" and not (isinstance(d, ast.To) and d.via is not None):
            what = "MOVE CIRCULAR TO destination VIA point"
            raise self.error(f"CIRCULAR without VIA: a circular move needs a point on the arc — write {what}", s.loc)
        if isinstance(d, ast.To):
            self.expect(d.target, TARGET_TYPES, "the destination")
            if d.via is not None:
                if traj == "linear":
                    raise self.error(
                        "VIA with LINEAR is not supported: use two MOVE LINEAR statements, or MOVE CIRCULAR … VIA",
                        d.via.loc)
                self.expect(d.via, TARGET_TYPES, "the VIA point")
        elif isinstance(d, ast.Near):
            self.expect(d.target, TARGET_TYPES, "the NEAR destination")
            self.expect(d.distance, NUMERIC_TYPES, "the NEAR distance (mm)")
        elif isinstance(d, ast.Away):
            self.expect(d.distance, NUMERIC_TYPES, "the AWAY distance (mm)")
        elif isinstance(d, ast.Relative):
            self.expect(d.offset, ("VECTOR",), "the RELATIVE offset")
        elif isinstance(d, ast.About):
            self.expect(d.axis, ("VECTOR",), "the ABOUT axis")
            self.expect(d.angle, NUMERIC_TYPES, "the ABOUT angle (degrees)")
        elif isinstance(d, ast.By):
            for i, x in enumerate(d.deltas):
                self.expect(x, NUMERIC_TYPES, f"MOVE BY increment {i + 1}")
            if self.joint_types is not None and len(d.deltas) != len(self.joint_types):
                raise self.error(
                    f"MOVE BY gives {len(d.deltas)} increments; the robot has {len(self.joint_types)} joints", d.loc)
        elif isinstance(d, ast.For):
            self.expect(d.distance, NUMERIC_TYPES, "the FOR distance (mm)")
            self.expect(d.target, TARGET_TYPES, "the FOR destination")
        seen: set[str] = set()
        for item in s.with_items:
            if item.name not in WITH_VARIABLES:
                raise self.error(
                    f"`{item.name}` cannot be set in a WITH clause; choose one of: {', '.join(WITH_VARIABLES)}", item.loc)
            if item.name in seen:
                raise self.error(f"`{item.name}` is set twice in one WITH clause", item.loc)
            seen.add(item.name)
            unit = "m/s" if item.name == "$LIN_SPD" else "percent"
            self.expect(item.value, NUMERIC_TYPES, f"`{item.name}` ({unit})")

