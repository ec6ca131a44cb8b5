"""The PDL2 runner: statements execute in order, each motion or I/O action yielded as an instruction.

The caller executes each instruction before asking for the next, so a ``$DIN[n]`` read
in an ``IF`` sees the I/O at the current program time. Programs use mm, degrees,
milliseconds and percent; instructions carry m, rad, s and fractions.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Iterator, Sequence
from typing import Any

import numpy as np

from ..errors import InvalidInput
from ..spatial import position_from_mm_deg, position_to_pose
from . import ast
from ._diagnostics import Diagnostics, expression_start
from .checker import INT_MAX, TARGET_TYPES, Symbol
from .instructions import (
    AwayTarget,
    CycleStart,
    Delay,
    Hand,
    Instruction,
    JointDelta,
    JointTarget,
    Move,
    NearTarget,
    PartialTarget,
    PoseTarget,
    RelativeTarget,
    RotateTarget,
    SetFrame,
    SetOutput,
    SetPayload,
    SourceRef,
    WaitFor,
)
from .positions import check_config, joint_scale

__all__ = ["PDL2Runner"]


class PDL2Runner(Diagnostics):
    """Executes a checked PDL2 program top-down and yields its instructions (SI units).

    A top-down walker in the manner of lark's ``Interpreter``: it owns branching and
    repetition and never evaluates host-language code.

    Parameters
    ----------
    program : ast.Program
        A program that :class:`~motionstack.program.checker.PDL2Checker` accepted.
    symbols : dict
        The checker's symbol table.
    io : SimulatedIO
        Read for ``$DIN[n]`` at ``clock()``.
    clock : callable
        The current program time, s.
    joint_types : tuple of {"revolute", "prismatic"}, optional
        Reads prismatic joint values in mm.
    wait_timeout : float
        ``WaitFor.timeout``, s.
    """

    def __init__(self, program: ast.Program, symbols: dict[str, Symbol], io: Any,
                 clock: Callable[[], float], joint_types: tuple[str, ...] | None, wait_timeout: float) -> None:
        super().__init__(program)
        self.symbols = symbols
        self.io = io
        self.clock = clock
        self.joint_types = joint_types
        self.wait_timeout = wait_timeout
        self.values: dict[str, Any] = {}
        self.outputs: dict[int, bool] = {}

    def run(self, cycles: int) -> Iterator[Instruction]:
        """Yield the instructions of ``cycles`` runs of the body (one for a program without CYCLE)."""
        prog = self.program
        for key, sym in self.symbols.items():
            self.values[key] = sym.from_file
            if sym.from_file is None and sym.init is not None:
                self.values[key] = self.convert(sym, self.eval(sym.init))
        for k in range(cycles if prog.cycle else 1):
            yield CycleStart(k, self.source_ref(prog.begin))
            if k > 0 or cycles == 1 or not prog.cycle:
                yield from self.block(prog.body)
                continue
            # The first of several passes: a body that neither moves nor lets time pass would
            # be repeated `cycles` times in zero program time (10⁸ cycles spin for minutes).
            t0, moved = self.now(), False
            for ins in self.block(prog.body):
                moved = moved or isinstance(ins, Move) or (isinstance(ins, Delay) and ins.seconds > 0.0)
                yield ins
            if not moved and self.now() <= t0:
                raise self.error(f"the cycle makes no motion and takes no time on its first pass, so running it "
                                 f"{cycles:,} times would repeat nothing — add a motion or a DELAY, or run 1 cycle",
                                 prog.begin)

    def now(self) -> float:
        """The program time from the clock, s; InvalidInput if it is not a finite number."""
        t = self.clock()
        if isinstance(t, bool) or not isinstance(t, int | float) or not math.isfinite(t):
            raise InvalidInput(f"`clock()` must return the program time in s, got {t!r}")
        return float(t)

    # -- values
    def convert(self, sym: Symbol, value: Any) -> Any:
        """A value converted to its variable's type (REAL) or named after it (targets)."""
        if sym.type == "REAL":
            return float(value)
        if sym.type in TARGET_TYPES:
            return dataclasses.replace(value, name=sym.name)
        return value

    def int_result(self, v: int, loc: ast.Location) -> int:
        """``v``, or ProgramError if it overflows a 32-bit PDL2 INTEGER."""
        if not -INT_MAX - 1 <= v <= INT_MAX:
            raise self.error(f"INTEGER overflow: the result {v} is outside [{-INT_MAX - 1}, {INT_MAX}]", loc)
        return v

    def real_result(self, v: float, loc: ast.Location) -> float:
        """``v``, or ProgramError if it is not finite."""
        if not math.isfinite(v):
            raise self.error("REAL overflow: the result is not finite", loc)
        return v

    def index(self, e: ast.Expr, what: str) -> int:
        """An index expression's value; ProgramError unless it is ≥ 1."""
        n = self.eval(e)
        if n < 1:
            raise self.error(f"{what} must be ≥ 1, got {n}", expression_start(e))
        return n

    def eval(self, e: ast.Expr) -> Any:
        """The value of an expression (SI for POS, JNTP and VEC literals)."""
        if isinstance(e, ast.Number | ast.Boolean | ast.String):
            return e.value
        if isinstance(e, ast.Name):
            key = e.name.lower()
            v = self.values.get(key)
            if v is None:
                sym = self.symbols[key]
                raise self.error(
                    f"`{e.name}` is used before it has a value (declared on line {sym.loc.line} without an "
                    "initial value); assign it first or give it an initial value", e.loc)
            return v
        if isinstance(e, ast.SysVar):
            n = self.index(e.index, f"the index of {e.name}")
            if e.name == "$DIN":
                return bool(self.io.read(n, self.now()))
            return self.outputs.get(n, False)
        if isinstance(e, ast.Unary):
            v = self.eval(e.operand)
            if e.op == "NOT":
                return not v
            return (-v if isinstance(v, float) else self.int_result(-v, e.loc)) if e.op == "-" else v
        if isinstance(e, ast.Binary):
            return self.binary(e)
        if isinstance(e, ast.PosLiteral):
            x = np.array([float(self.eval(a)) for a in e.args[:6]])
            cfg = check_config(e.args[6].value) if len(e.args) == 7 else None  # type: ignore[union-attr]
            return PoseTarget(T=position_to_pose(position_from_mm_deg(x)), config=cfg)
        if isinstance(e, ast.JntpLiteral):
            q = np.array([float(self.eval(a)) for a in e.args])
            return JointTarget(q=q * joint_scale(q.size, self.joint_types))
        if isinstance(e, ast.VecLiteral):
            return np.array([float(self.eval(a)) for a in e.args]) * 1e-3
        raise self.error("not an expression", e.loc)  # pragma: no cover - the checker rejects it

    def binary(self, e: ast.Binary) -> Any:
        """The value of a binary expression; ProgramError on division by zero or overflow."""
        a = self.eval(e.left)
        b = self.eval(e.right)  # both sides are evaluated, left first (no short circuit)
        op = e.op
        if op == "AND":
            return a and b
        if op == "OR":
            return a or b
        if op == "=":
            return a == b
        if op == "<>":
            return a != b
        if op == "<":
            return a < b
        if op == "<=":
            return a <= b
        if op == ">":
            return a > b
        if op == ">=":
            return a >= b
        if op in ("/", "DIV", "MOD") and b == 0:
            raise self.error(f"division by zero in `{op}`", e.loc)
        if op == "DIV":
            return self.int_result(abs(a) // abs(b) * (1 if (a >= 0) == (b > 0) else -1), e.loc)
        if op == "MOD":
            q = abs(a) // abs(b) * (1 if (a >= 0) == (b > 0) else -1)
            return a - q * b
        both_int = isinstance(a, int) and isinstance(b, int)
        if op == "/":
            return self.real_result(float(a) / float(b), e.loc)
        try:
            r = a + b if op == "+" else a - b if op == "-" else a * b
        except OverflowError:
            raise self.error("REAL overflow: the result is not finite", e.loc) from None
        return self.int_result(r, e.loc) if both_int else self.real_result(float(r), e.loc)

    def number(self, e: ast.Expr, what: str, *, positive: bool = False, nonneg: bool = False) -> float:
        """A numeric expression's value as float, checked > 0 or ≥ 0 when asked."""
        v = float(self.eval(e))
        if positive and not v > 0:
            raise self.error(f"{what} must be > 0, got {v:g}", expression_start(e))
        if nonneg and v < 0:
            raise self.error(f"{what} must be ≥ 0, got {v:g}", expression_start(e))
        return v

    # -- statements
    def block(self, body: Sequence[ast.Statement]) -> Iterator[Instruction]:
        """Yield the instructions of each statement of ``body`` in order."""
        for s in body:
            yield from self.statement(s)

    def statement(self, s: ast.Statement) -> Iterator[Instruction]:
        """Yield the instructions of one statement (IF branches execute here)."""
        src = self.source_ref(s.loc)
        if isinstance(s, ast.Move):
            yield self.move(s, src)
        elif isinstance(s, ast.HandAction):
            yield Hand(self.index(s.hand, "the hand number"), s.action, src)
        elif isinstance(s, ast.Wait):
            yield self.wait(s, src)
        elif isinstance(s, ast.Delay):
            ms = self.number(s.milliseconds, "the DELAY time (ms)", nonneg=True)
            yield Delay(ms * 1e-3, src)
        elif isinstance(s, ast.If):
            if self.eval(s.condition):
                yield from self.block(s.then)
            elif s.otherwise is not None:
                yield from self.block(s.otherwise)
        elif isinstance(s, ast.Assign):
            yield from self.assign(s, src)

    def wait(self, s: ast.Wait, src: SourceRef) -> WaitFor:
        """The :class:`WaitFor` instruction of a WAIT FOR statement."""
        c = s.condition
        din, value = (c, None) if isinstance(c, ast.SysVar) else (c.left, c.right)  # type: ignore[union-attr]
        n = self.index(din.index, "the index of $DIN")
        want = True if value is None else bool(self.eval(value))
        return WaitFor(n, want, src, timeout=self.wait_timeout)

    def assign(self, s: ast.Assign, src: SourceRef) -> Iterator[Instruction]:
        """Store a variable, or yield a SetOutput/SetFrame/SetPayload for ``$DOUT``, ``$BASE``/``$TOOL``
        and ``$TOOL_MASS``/``$TOOL_CNTR``."""
        t = s.target
        if isinstance(t, ast.Name):
            key = t.name.lower()
            self.values[key] = self.convert(self.symbols[key], self.eval(s.value))
            return
        value = self.eval(s.value)
        if t.name == "$DOUT":
            n = self.index(t.index, "the index of $DOUT")
            self.outputs[n] = bool(value)
            yield SetOutput(n, bool(value), src)
        elif t.name == "$TOOL_MASS":
            yield SetPayload(self.number(s.value, "the tool mass $TOOL_MASS (kg)", nonneg=True), None, src)
        elif t.name == "$TOOL_CNTR":
            com = value.T[:3, 3].copy() if isinstance(value, PoseTarget) else np.asarray(value, dtype=float)
            yield SetPayload(None, com, src)
        else:
            yield SetFrame("base" if t.name == "$BASE" else "tool", value.T, src)

    def target(self, e: ast.Expr) -> PoseTarget | JointTarget:
        """The PoseTarget or JointTarget a destination expression evaluates to."""
        return self.eval(e)

    def move(self, s: ast.Move, src: SourceRef) -> Move:
        """The :class:`Move` instruction of a MOVE statement (SI units, overrides as fractions)."""
        if s.arm is not None:
            arm = self.eval(s.arm)
            if arm != 1:
                raise self.error(f"ARM[{arm}] does not exist: this controller has one arm, ARM[1]", expression_start(s.arm))
        d = s.destination
        vias: tuple = ()
        if isinstance(d, ast.To):
            target: Any = self.target(d.target)
            if d.via is not None:
                vias = (self.target(d.via),)
        elif isinstance(d, ast.Near):
            target = NearTarget(self.target(d.target), self.number(d.distance, "the NEAR distance") * 1e-3)
        elif isinstance(d, ast.Away):
            target = AwayTarget(self.number(d.distance, "the AWAY distance") * 1e-3)
        elif isinstance(d, ast.Relative):
            target = RelativeTarget(self.eval(d.offset), d.frame)
        elif isinstance(d, ast.About):
            axis = self.eval(d.axis)
            if not np.linalg.norm(axis) > 0:
                raise self.error("the ABOUT axis is the zero vector; give a direction such as VEC(0, 0, 1)", d.axis.loc)
            target = RotateTarget(axis, math.radians(self.number(d.angle, "the ABOUT angle")), d.frame)
        elif isinstance(d, ast.By):
            dq = np.array([float(self.eval(x)) for x in d.deltas])
            target = JointDelta(dq * joint_scale(dq.size, self.joint_types))
        else:
            target = PartialTarget(self.number(d.distance, "the FOR distance") * 1e-3, self.target(d.target))
        options: dict[str, Any] = {}
        for item in s.with_items:
            if item.name == "$LIN_SPD":
                options["cartesian"] = {"linear_velocity": self.number(item.value, "`$LIN_SPD` (m/s)", positive=True)}
                continue
            pct = self.number(item.value, f"`{item.name}` (percent)", positive=True)
            if pct > 100:
                raise self.error(f"`{item.name}` is a percentage in (0, 100], got {pct:g}", expression_start(item.value))
            field = {"$PROG_SPD_OVR": "speed_override", "$PROG_ACC_OVR": "acc_override",
                     "$PROG_DEC_OVR": "dec_override"}[item.name]
            options[field] = pct / 100.0
        return Move(kind=s.trajectory or "joint", target=target, source=src, vias=vias, fly=s.fly,
                    advance=s.advance, **options)

