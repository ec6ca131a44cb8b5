"""Property: any input text either parses and interprets, or raises ProgramError — nothing else.

Four generators, from blind to structured: arbitrary characters, a soup of the languages'
tokens, well-formed programs built from random statements and expressions (so that the
type checker and the runtime checks are reached), and mutations of the example programs.
The deterministic CI profile (tests/conftest.py) makes every run explore the same cases.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from program_samples import POSITIONS

from motionstack.errors import ProgramError
from motionstack.io import load_positions
from motionstack.program import (
    CycleStart,
    Delay,
    Hand,
    Move,
    SetFrame,
    SetOutput,
    SimulatedIO,
    WaitFor,
    interpret,
    parse,
)

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "programs"
IO = {"inputs": {1: [{"at": 0.5, "value": True}], 2: {"reads": [False, True, False]}}}
INSTRUCTIONS = (CycleStart, Move, Hand, Delay, WaitFor, SetOutput, SetFrame)


def check(text: str, language: str, positions=POSITIONS) -> str:
    """Parse and run ``text``; only ProgramError may escape, and results must be well formed.

    Returns how far it got: ``"syntax"``, ``"checked"`` (rejected by a check or at run
    time) or ``"ran"``.
    """
    try:
        prog = parse(text, language=language, filename="fuzz")
    except ProgramError as err:
        assert err.location.line is not None and err.location.line >= 1 and err.location.column >= 1
        return "syntax"
    io = SimulatedIO.from_dict(IO)
    t = [0.0]

    def clock() -> float:
        t[0] += 0.1
        return t[0]

    lines = max(len(text.splitlines()), 1)
    try:
        for ins in interpret(prog, positions=positions, io=io, clock=clock, cycles=2,
                             joint_types=("revolute",) * 6):
            assert isinstance(ins, INSTRUCTIONS)
            assert 1 <= ins.source.line <= lines
            if isinstance(ins, Move):
                for name in ("speed_override", "acc_override", "dec_override"):
                    assert 0.0 < getattr(ins, name) <= 1.0
                for value in (getattr(ins.target, f, None) for f in ("T", "q", "dq", "offset", "axis")):
                    if value is not None:
                        assert np.all(np.isfinite(value))
            if isinstance(ins, Delay):
                assert ins.seconds >= 0.0
    except ProgramError as err:
        assert err.location.line is not None and 1 <= err.location.line <= lines + 1
        return "checked"
    return "ran"


PDL2_CHARS = st.sampled_from(list("abcdefpqxyzMOVETOPSINVARBEGNDLCFHWY$[]{}(),:=<>+-*/'._ 0123456789\n\t@#\"\\é"))
AL_CHARS = st.sampled_from(list("moveARMtoCBADvialinearlywthdurseconds=*+-/(),;. 0123456789\n@"))


@settings(max_examples=300)
@given(st.text(alphabet=PDL2_CHARS, max_size=160))
def test_arbitrary_text_pdl2(text):
    check(text, "pdl2")
    check("PROGRAM f\nBEGIN\n" + text + "\nEND f\n", "pdl2")


@settings(max_examples=200)
@given(st.text(alphabet=AL_CHARS, max_size=120))
def test_arbitrary_text_al(text):
    check(text, "al")


TOKENS = [
    "MOVE", "MOVEFLY", "TO", "JOINT", "LINEAR", "CIRCULAR", "VIA", "WITH", "NEAR", "AWAY", "RELATIVE", "ABOUT",
    "BY", "FOR", "IN", "TOOL", "BASE", "ADVANCE", "POS", "JNTP", "VEC", "OPEN", "CLOSE", "HAND", "WAIT", "DELAY",
    "IF", "THEN", "ELSE", "ENDIF", "AND", "OR", "NOT", "DIV", "MOD", "ON", "OFF", "TRUE", "FALSE", "ARM", "VAR",
    "BEGIN", "CYCLE", "END", "PROGRAM", "INTEGER", "REAL", "BOOLEAN", "POSITION", "JOINTPOS", "VECTOR",
    "feeder", "table", "home", "n", "r", "v", "p", "j", "b", "$DIN", "$DOUT", "$BASE", "$TOOL", "$LIN_SPD",
    "$PROG_SPD_OVR", "0", "1", "2", "-3", "2.5", "1e3", "99999999999", "'S E W'", "'X'", "(", ")", "[", "]",
    "{", "}", ",", ":", ":=", "=", "<>", "<", "<=", "+", "-", "*", "/", "\n", "\n", "\n", "-- c\n",
]
HEADER = ("PROGRAM f\nVAR\n  home : JOINTPOS\n  feeder, table : POSITION\n  n : INTEGER (1)\n  r : REAL (0.5)\n"
          "  v : VECTOR (VEC(1, 0, 0))\n  b : BOOLEAN (FALSE)\n  p : POSITION (POS(400, 0, 300, 0, 180, 0))\n"
          "  j : JOINTPOS (JNTP(0, 10, -150, 0, -30, 0))\nBEGIN CYCLE\n")


@settings(max_examples=300)
@given(st.lists(st.sampled_from(TOKENS), max_size=40), st.booleans())
def test_token_soup(tokens, wrap):
    body = " ".join(tokens)
    check(HEADER + body + "\nEND f\n" if wrap else body, "pdl2")


# ---- structured programs: random statements over typed variables ----------------------------

NUMERIC = st.sampled_from(["0", "1", "2", "-1", "250", "2.5", "1e3", "n", "r", "n DIV 2", "r / 0", "n MOD 0"])
BOOLEAN = st.sampled_from(["TRUE", "OFF", "b", "$DIN[1]", "$DIN[2]", "$DOUT[1]", "$DIN[n]", "NOT b"])
TARGET = st.sampled_from(["feeder", "table", "home", "p", "j", "POS(450, 0, 300, 0, 180, 0, 'W')",
                          "JNTP(0, 10, 20, 0, 30, 0)", "n", "v"])
ANY = st.one_of(NUMERIC, BOOLEAN, TARGET, st.just("VEC(0, 0, 1)"))


def expression(base: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
    ops = st.sampled_from(["+", "-", "*", "/", "DIV", "MOD", "AND", "OR", "=", "<>", "<", ">="])
    return st.recursive(base, lambda e: st.one_of(
        st.tuples(e, ops, e).map(lambda t: f"({t[0]} {t[1]} {t[2]})"),
        e.map(lambda x: f"NOT {x}"), e.map(lambda x: f"-({x})")), max_leaves=6)


EXPR = expression(ANY)
STATEMENT = st.one_of(
    st.tuples(st.sampled_from(["MOVE", "MOVEFLY"]), st.sampled_from(["", "JOINT ", "LINEAR ", "CIRCULAR "]), TARGET,
              st.sampled_from(["", " VIA table", " VIA home", " WITH $PROG_SPD_OVR = 50", " WITH $LIN_SPD = r",
                               " ADVANCE", " WITH $PROG_ACC_OVR = n"])).map(lambda t: f"{t[0]} {t[1]}TO {t[2]}{t[3]}"),
    st.tuples(st.sampled_from(["NEAR", "FOR"]), NUMERIC, TARGET).map(
        lambda t: f"MOVE NEAR {t[2]} BY {t[1]}" if t[0] == "NEAR" else f"MOVE FOR {t[1]} TO {t[2]}"),
    NUMERIC.map(lambda x: f"MOVE AWAY {x}"),
    st.tuples(st.sampled_from(["v", "VEC(0, 0, 0)", "VEC(10, 0, 5)", "feeder"]), st.sampled_from(["TOOL", "BASE"]),
              NUMERIC).map(lambda t: f"MOVE ABOUT {t[0]} BY {t[2]} IN {t[1]}"),
    st.sampled_from(["v", "VEC(1, 2, 3)", "n"]).map(lambda x: f"MOVE RELATIVE {x} IN TOOL"),
    st.lists(NUMERIC, min_size=1, max_size=7).map(lambda xs: "MOVE BY {" + ", ".join(xs) + "}"),
    st.tuples(st.sampled_from(["OPEN", "CLOSE"]), NUMERIC).map(lambda t: f"{t[0]} HAND {t[1]}"),
    st.tuples(NUMERIC, BOOLEAN).map(lambda t: f"WAIT FOR $DIN[{t[0]}] = {t[1]}"),
    EXPR.map(lambda x: f"DELAY {x}"),
    st.tuples(st.sampled_from(["n", "r", "b", "p", "j", "v", "$DOUT[2]", "$BASE", "$TOOL", "$DIN[1]"]), EXPR).map(
        lambda t: f"{t[0]} := {t[1]}"),
)


def block(depth: int) -> st.SearchStrategy[str]:
    if depth == 0:
        return st.lists(STATEMENT, max_size=4).map("\n".join)
    inner = block(depth - 1)
    item = st.one_of(STATEMENT, STATEMENT, st.tuples(EXPR, inner, st.one_of(st.none(), inner)).map(
        lambda t: f"IF {t[0]} THEN\n{t[1]}\n" + ("" if t[2] is None else f"ELSE\n{t[2]}\n") + "ENDIF"))
    return st.lists(item, max_size=5).map("\n".join)


OUTCOMES: dict[str, set[str]] = {"structured": set(), "mutated": set()}


@settings(max_examples=300)
@given(block(2))
def test_structured_programs(body):
    OUTCOMES["structured"].add(check(HEADER + body + "\nEND f\n", "pdl2"))


@settings(max_examples=200)
@given(st.lists(st.tuples(st.sampled_from(["A", "B", "C", "D", "E"]), st.booleans(),
                          st.lists(st.sampled_from(["A", "B", "D", "Q"]), max_size=3),
                          st.sampled_from(["", " with duration = 3*seconds", " where duration = 1*seconds",
                                           " with duration = 2*sec where duration = 3*sec", " with duration = 3",
                                           " with duration = 0*seconds"])), max_size=5))
def test_structured_al_programs(moves):
    text = "".join(f"move ARM to {t}{' linearly' if lin else ''}{' via ' + ', '.join(v) if v else ''}{c};\n"
                   for t, lin, v, c in moves)
    check(text, "al")


# ---- mutations of the example programs -------------------------------------------------------

SOURCES = {p.name: p.read_text(encoding="utf-8") for p in sorted(EXAMPLES.glob("*.pdl"))}
POSITION_FILES = {name: load_positions(EXAMPLES / f"{Path(name).stem}_positions.yaml") for name in SOURCES}


@settings(max_examples=300)
@given(st.sampled_from(sorted(SOURCES)), st.integers(0, 2000), st.integers(0, 40),
       st.sampled_from(["", " ", "\n", "MOVE", "ENDIF", "(", "'", "$DIN[", "-", "1.", "VIA", "ELSE\n"]))
def test_mutated_examples(name, start, length, insert):
    text = SOURCES[name]
    start %= len(text) + 1
    OUTCOMES["mutated"].add(check(text[:start] + insert + text[start + length:], "pdl2", POSITION_FILES[name]))


def test_structured_programs_reach_every_stage():
    """The generators are worth their time only if they get past the parser."""
    if not OUTCOMES["structured"]:   # run alone: generate the cases here
        test_structured_programs()
    if not OUTCOMES["mutated"]:
        test_mutated_examples()
    assert OUTCOMES["structured"] == {"syntax", "checked", "ran"}
    assert OUTCOMES["mutated"] == {"syntax", "checked", "ran"}
