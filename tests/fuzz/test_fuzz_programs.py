"""Hostile PDL2 and AL texts: a ProgramError with line and column and a short message.

Mutations of the example programs (random bytes spliced in, lines deleted or repeated),
deep nesting, huge numbers, unknown names, unicode and very long lines, through
``parse`` (text) and the interpreter. Also files: a directory, non-UTF-8 bytes, NUL.
"""

from __future__ import annotations

import pytest
from fuzz_harness import api, bounded, check_message
from fuzz_inputs import PROGRAMS
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from motionstack.errors import MotionError, ProgramError
from motionstack.io import load_positions, load_program
from motionstack.program import SimulatedIO, interpret, parse

PDL = (PROGRAMS / "pack.pdl").read_text()
AL = (PROGRAMS / "al_demo.al").read_text()
POS = {"pdl2": load_positions(PROGRAMS / "pack_positions.yaml", joint_types=("revolute",) * 6),
       "al": load_positions(PROGRAMS / "al_demo_positions.yaml", joint_types=("revolute",) * 6)}
IO = {"inputs": {1: [{"at": 0.1, "value": True}], 2: {"reads": [False, True]}}}


def _check(text: str, dialect: str) -> str:
    """Parse and interpret ``text``; only a well-formed ProgramError/MotionError may escape."""
    t = [0.0]

    def clock() -> float:
        t[0] += 0.25
        return t[0]

    with bounded(what=f"{dialect} program of {len(text)} characters"):
        try:
            prog = parse(text, language=dialect, filename="fuzz")
            for _ in interpret(prog, positions=POS[dialect], io=SimulatedIO.from_dict(IO), clock=clock, cycles=2,
                               joint_types=("revolute",) * 6):
                pass
        except ProgramError as err:
            check_message(str(err).splitlines()[0])
            where = err.location
            assert where is not None and where.line >= 1 and where.column is not None and where.column >= 1, str(err)
            return "program error"
        except MotionError as err:
            check_message(str(err))
            return "motion error"
    return "ran"


KINDS = {
    "deep-if": "PROGRAM p\nBEGIN\n" + "IF TRUE THEN\n" * 400 + "DELAY 1\n" + "ENDIF\n" * 400 + "END p\n",
    "deep-parens": "PROGRAM p\nVAR x : REAL\nBEGIN\n  x := " + "(" * 2000 + "1" + ")" * 2000 + "\nEND p\n",
    "deep-unary": "PROGRAM p\nVAR x : REAL\nBEGIN\n  x := " + "-" * 5000 + "1\nEND p\n",
    "long-sum": "PROGRAM p\nVAR x : REAL\nBEGIN\n  x := " + "+".join(["1"] * 20000) + "\nEND p\n",
    "huge-integer": "PROGRAM p\nVAR x : INTEGER\nBEGIN\n  x := " + "9" * 5000 + "\nEND p\n",
    "huge-real": "PROGRAM p\nVAR x : REAL\nBEGIN\n  x := 1e308 * 1e308\nEND p\n",
    "huge-delay": "PROGRAM p\nBEGIN\n  DELAY 1e300\nEND p\n",
    "overflow-pos": "PROGRAM p\nVAR h : POSITION\nBEGIN\n  h := POS(1e308, 0, 0, 0, 0, 0, '')\n  MOVE TO h\nEND p\n",
    "unknown-name": "PROGRAM p\nBEGIN\n  MOVE TO nowhere\nEND p\n",
    "unknown-statement": "PROGRAM p\nBEGIN\n  LAUNCH ROCKET\nEND p\n",
    "unicode": "PROGRAM p\nVAR h\u00f6me : POSITION\nBEGIN\n  MOVE TO h\u00f6me \u2603\nEND p\n",
    "rtl-and-combining": "PROGRAM p\n\u202eBEGIN\n  DELAY 1\u0301\nEND p\n",
    "long-line": "PROGRAM p\nBEGIN\n  DELAY " + "1" * 200_000 + "\nEND p\n",
    "long-identifier": "PROGRAM p\nBEGIN\n  MOVE TO " + "x" * 200_000 + "\nEND p\n",
    "long-comment": "PROGRAM p\n-- " + "c" * 500_000 + "\nBEGIN\n  DELAY 1\nEND p\n",
    "many-lines": "PROGRAM p\nBEGIN\n" + "  DELAY 0\n" * 50_000 + "END p\n",
    "nul": "PROGRAM p\nBEGIN\n  DELAY\x00 1\nEND p\n",
    "crlf": PDL.replace("\n", "\r\n"),
    "bom": "\ufeff" + PDL,
    "empty": "",
    "only-whitespace": " \n\t\n",
    "din-huge-index": "PROGRAM p\nBEGIN\n  WAIT FOR $DIN[99999999999999999999] = ON\nEND p\n",
    "al-huge-duration": "move ARM to A with duration = 1e308*seconds;\n",
    "al-deep": "move ARM to A with duration = " + "(" * 2000 + "1" + ")" * 2000 + "*seconds;\n",
    "al-unknown": "move ARM to NOWHERE;\n",
    "al-long": "move ARM to A;\n" * 20_000,
}


@pytest.mark.parametrize("kind", sorted(KINDS))
def test_hostile_program_kinds(kind):
    dialect = "al" if kind.startswith("al-") else "pdl2"
    _check(KINDS[kind], dialect)


_BYTES = st.binary(min_size=1, max_size=40).map(lambda b: b.decode("utf-8", errors="replace"))
_TOKENS = st.sampled_from(["MOVE", "TO", "IF", "THEN", "ELSE", "ENDIF", "WHILE", "DO", "ENDWHILE", "(", ")", ":=",
                           "1e308", "-1e308", "9" * 30, "$DIN[", "]", "home", "\u00e9", "\x00", "\n", ";", "--",
                           "with", "duration", "=", "*seconds", "via", "linearly", "'", '"', "\t", "FOR", "END"])


def _mutate(text: str, data) -> str:
    for _ in range(data.draw(st.integers(1, 4), label="edits")):
        i = data.draw(st.integers(0, len(text)), label="at")
        how = data.draw(st.sampled_from(["bytes", "token", "delete", "repeat"]), label="how")
        if how == "bytes":
            text = text[:i] + data.draw(_BYTES) + text[i:]
        elif how == "token":
            text = text[:i] + " " + data.draw(_TOKENS) + " " + text[i:]
        elif how == "delete":
            text = text[:i] + text[i + data.draw(st.integers(1, 30)):]
        else:
            text = text[:i] + text[i:i + 40] * data.draw(st.integers(2, 50)) + text[i:]
    return text


@settings(database=None, max_examples=60, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data(), dialect=st.sampled_from(["pdl2", "al"]))
def test_mutated_examples(data, dialect):
    _check(_mutate(PDL if dialect == "pdl2" else AL, data), dialect)


@pytest.mark.slow
@settings(database=None, max_examples=1500, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data(), dialect=st.sampled_from(["pdl2", "al"]))
def test_mutated_examples_long(data, dialect):
    _check(_mutate(PDL if dialect == "pdl2" else AL, data), dialect)


@pytest.mark.parametrize("content", [b"\xff\xfe PROGRAM p", b"PROGRAM p\nBEGIN\n  DELAY 1\x00\nEND p\n", None])
def test_program_files(tmp_path, content):
    """A directory, non-UTF-8 bytes and NUL bytes as a program file: one-line errors."""
    path = tmp_path / "p.pdl"
    if content is None:
        path.mkdir()
    else:
        path.write_bytes(content)
    api(load_program, path, check_result=False)  # a result or a one-line MotionError, nothing else
    if content is None:
        with pytest.raises(MotionError, match="directory"):
            load_program(path)
