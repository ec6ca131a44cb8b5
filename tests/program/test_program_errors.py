"""Bad programs: a ProgramError with the line, the column and a message that says what to fix."""

from __future__ import annotations

import pytest
from program_samples import DECLS, POSITIONS, program_text

from motionstack.errors import ProgramError
from motionstack.program import SimulatedIO, interpret, parse, positions_from_dict


def fail(body: str, decls: str = DECLS, *, positions=POSITIONS, language: str = "pdl2", **kw) -> ProgramError:
    text = program_text(body, decls) if language == "pdl2" else body
    with pytest.raises(ProgramError) as info:
        list(interpret(parse(text, language=language, filename="bad.prog"), positions=positions, io=SimulatedIO(), **kw))
    err = info.value
    assert err.location.filename == "bad.prog"
    assert err.location.context is not None and err.location.context.splitlines()[-1].endswith("^")
    return err


def where(text: str, fragment: str, nth: int = 0) -> tuple[int, int]:
    """(line, column) of the ``nth`` occurrence of ``fragment`` in the body (after BEGIN)."""
    lines = text.splitlines()
    begin = next(i for i, line in enumerate(lines) if line.startswith("BEGIN"))
    for i, line in enumerate(lines[begin + 1:], begin + 2):
        col = -1
        while (col := line.find(fragment, col + 1)) >= 0:
            if nth == 0:
                return i, col + 1
            nth -= 1
    raise LookupError(fragment)


CHECKED = [  # (body, decls, fragment located, message fragments) — found before anything runs
    ("  MOVE TO fedeer", DECLS, "fedeer", ["undefined name `fedeer`", "did you mean `feeder`"]),
    ("  x := 1", DECLS, "x", ["undefined name `x`", "declare it in the VAR section"]),
    ("  OPEN HAND feeder", DECLS, "feeder", ["type mismatch", "hand number must be INTEGER", "`feeder` (POSITION)"]),
    ("  p := 1.5", "  p : POSITION\n", "1.5", ["type mismatch", "cannot assign a REAL to `p` (POSITION"]),
    ("  n := 2.5", "  n : INTEGER\n", "2.5", ["cannot assign a REAL to `n` (INTEGER"]),
    ("  n := feeder + 1", DECLS + "  n : INTEGER\n", "feeder",
     ["`+` needs INTEGER or REAL operands", "`feeder` (POSITION) on the left"]),
    ("  IF 1 THEN\n  ENDIF", DECLS, "1", ["the IF condition must be BOOLEAN", "an INTEGER"]),
    ("  IF feeder = table THEN\n  ENDIF", DECLS, "=", ["`=` compares two numbers or two BOOLEANs"]),
    ("  MOVE TO 5", DECLS, "5", ["the destination must be POSITION or JOINTPOS", "an INTEGER"]),
    ("  MOVE RELATIVE feeder IN TOOL", DECLS, "feeder", ["the RELATIVE offset must be VECTOR"]),
    ("  MOVE NEAR feeder BY table", DECLS, "table", ["the NEAR distance (mm) must be INTEGER or REAL"]),
    ("  $BASE := home", DECLS, "home", ["`$BASE` is a frame and needs a POSITION", "`home` (JOINTPOS)"]),
    ("  $DOUT[1] := 1", DECLS, ("1", 1), ["`$DOUT[n]` needs ON/OFF"]),
    ("  $DOUT := ON", DECLS, "$DOUT", ["needs an index"]),
    ("  $DIN[1] := ON", DECLS, "$DIN", ["digital input and cannot be assigned"]),
    ("  $PROG_SPD_OVR := 50", DECLS, "$PROG_SPD_OVR", ["WITH $PROG_SPD_OVR"]),
    ("  $SPEED := 50", DECLS, "$SPEED", ["cannot assign `$SPEED`", "$BASE, $TOOL, $TOOL_MASS, $TOOL_CNTR, $DOUT[n]"]),
    ("  IF $TIMER THEN\n  ENDIF", DECLS, "$TIMER", ["cannot be read", "$DIN[n], $DOUT[n]"]),
    ("  MOVE CIRCULAR TO table", DECLS, "MOVE", ["CIRCULAR without VIA", "MOVE CIRCULAR TO destination VIA point"]),
    ("  MOVE CIRCULAR NEAR table BY 10", DECLS, "MOVE", ["CIRCULAR without VIA"]),
    ("  MOVE LINEAR TO table VIA feeder", DECLS, "feeder", ["VIA with LINEAR is not supported"]),
    ("  MOVE TO POS(1, 2, 3, 0, 0, 0, 'S X')", DECLS, "'S X'", ["unknown configuration token 'X'", "valid tokens"]),
    ("  MOVE TO POS(1, 2, 3, 0, 0, 0, 'up down')", DECLS, "'up down'", ["sets the elbow flag twice"]),
    ("  MOVE TO POS(1, 2, 3, 0, 0, 0, 5)", DECLS, "5)", ["POS argument 7 must be a configuration string"]),
    ("  MOVE TO POS(1, 2, 3)", DECLS, "POS", ["POS needs 6 numbers", "got 3 arguments"]),
    ("  MOVE RELATIVE VEC(1, 2) IN TOOL", DECLS, "VEC", ["VEC needs 3 numbers"]),
    ("  MOVE TO feeder WITH $SPEED = 5", DECLS, "$SPEED", ["cannot be set in a WITH clause", "$LIN_SPD"]),
    ("  MOVE TO feeder WITH $LIN_SPD = 0.2, $LIN_SPD = 0.3", DECLS, ("$LIN_SPD", 1), ["set twice"]),
    ("  MOVE TO feeder WITH $LIN_SPD = ON", DECLS, "ON", ["`$LIN_SPD` (m/s) must be INTEGER or REAL"]),
    ("  WAIT FOR $DIN[1] = $DIN[2] AND TRUE", DECLS, "$DIN[1]", ["WAIT FOR supports `WAIT FOR $DIN[n] = ON`"]),
    ("  WAIT FOR $DIN[feeder] = ON", DECLS, "feeder", ["the index of $DIN must be INTEGER"]),
    ("  DELAY 99999999999", DECLS, "99999999999", ["INTEGER literal 99999999999 is out of range"]),
    ("  DELAY 1e999", DECLS, "1e999", ["REAL literal 1e999 is out of range"]),
]


@pytest.mark.parametrize(("body", "decls", "fragment", "messages"), CHECKED, ids=[c[0].strip()[:40] for c in CHECKED])
def test_checked_errors_are_located(body, decls, fragment, messages):
    text = program_text(body, decls)
    # The check is eager: interpret() raises before the first instruction is requested.
    with pytest.raises(ProgramError):
        interpret(parse(text, language="pdl2"), positions=POSITIONS)
    err = fail(body, decls)
    for m in messages:
        assert m in str(err), str(err)
    line, column = where(text, *fragment) if isinstance(fragment, tuple) else where(text, fragment)
    assert (err.location.line, err.location.column) == (line, column), str(err)


def test_errors_in_branches_not_taken_are_still_found():
    err = fail("  IF FALSE THEN\n    MOVE CIRCULAR TO table\n  ENDIF")
    assert "CIRCULAR without VIA" in str(err) and err.location.line == 7


def test_missing_position_names_the_declaration_and_how_to_fix_it():
    positions = {k: v for k, v in POSITIONS.items() if k != "table"}
    err = fail("  MOVE TO feeder", positions=positions)
    assert "missing position: POSITION `table` has no value" in str(err)
    assert "the positions file has no entry `table`" in str(err) and "motionstack teach --name table" in str(err)
    assert (err.location.line, err.location.column) == (4, 11)  # `  feeder, table, discard : POSITION`
    err = fail("  MOVE TO feeder", "  feeder : POSITION\n", positions=None)
    assert "no positions file was given" in str(err)


def test_a_position_assigned_by_the_program_needs_no_entry():
    text = program_text("  spot := POS(1, 2, 3, 0, 0, 0)\n  MOVE TO spot", "  spot : POSITION\n")
    assert len(list(interpret(parse(text, language="pdl2"), positions={}))) == 2


def test_positions_file_entry_of_the_wrong_type():
    err = fail("  MOVE TO home", "  home : POSITION\n")
    assert "`home` is declared POSITION but the positions file gives a JOINTPOS (joints:)" in str(err)
    err = fail("  MOVE TO feeder", "  feeder : JOINTPOS\n")
    assert "gives a POSITION (pos:)" in str(err)


def test_joint_counts_are_checked_against_the_robot():
    types = ("revolute",) * 5
    assert "JNTP gives 6 joint values; the robot has 5 joints" in str(fail("  MOVE TO JNTP(1, 2, 3, 4, 5, 6)", "", joint_types=types))
    assert "MOVE BY gives 2 increments" in str(fail("  MOVE BY {1, 2}", "", joint_types=types))
    err = fail("  MOVE TO home", "  home : JOINTPOS\n", joint_types=types)
    assert "positions entry `home` has 6 joint values; the robot has 5 joints" in str(err)


def test_declarations_and_program_names():
    err = fail("  DELAY 1", "  n : INTEGER\n  N : REAL\n")
    assert "`N` is declared twice (first on line 3)" in str(err) and (err.location.line, err.location.column) == (4, 3)
    err = fail("  DELAY 1", "  n : INTEGER (TRUE)\n")
    assert "the initial value of `n` (INTEGER) must be an INTEGER, got a BOOLEAN" in str(err)
    with pytest.raises(ProgramError, match="`END other` does not match `PROGRAM pack`") as info:
        interpret(parse("PROGRAM pack\nBEGIN\nEND other\n", language="pdl2"))
    assert (info.value.location.line, info.value.location.column) == (3, 5)


RUNTIME = [  # errors that depend on values: raised while iterating, at the offending place
    ("  DELAY 1 / 0", "/", ["division by zero in `/`"]),
    ("  n := 5 MOD (n - n)", "MOD", ["division by zero in `MOD`"]),
    ("  n := 2147483647\n  n := n + 1", "+", ["INTEGER overflow"]),
    ("  r := 1e300 * 1e300", "*", ["REAL overflow"]),
    ("  DELAY -5", "-5", ["the DELAY time (ms) must be ≥ 0, got -5"]),
    ("  OPEN HAND 0", "0", ["the hand number must be ≥ 1, got 0"]),
    ("  WAIT FOR $DIN[n - 1] = ON", "n - 1", ["the index of $DIN must be ≥ 1, got 0"]),
    ("  MOVE TO feeder WITH $PROG_SPD_OVR = 150", "150", ["is a percentage in (0, 100], got 150"]),
    ("  MOVE TO feeder WITH $PROG_ACC_OVR = 0", "0", ["`$PROG_ACC_OVR` (percent) must be > 0"]),
    ("  MOVE LINEAR TO feeder WITH $LIN_SPD = -0.1", "-0.1", ["`$LIN_SPD` (m/s) must be > 0"]),
    ("  MOVE ABOUT VEC(0, 0, 0) BY 10 IN TOOL", "VEC", ["the ABOUT axis is the zero vector"]),
    ("  MOVE ARM[2] TO feeder", "2]", ["ARM[2] does not exist"]),
    ("  DELAY r", "r", ["`r` is used before it has a value (declared on line 4"]),
]


@pytest.mark.parametrize(("body", "fragment", "messages"), RUNTIME, ids=[r[0].strip()[:40] for r in RUNTIME])
def test_runtime_errors_are_located(body, fragment, messages):
    decls = "  n : INTEGER (1)\n  r : REAL\n" + DECLS
    text = program_text(body, decls)
    err = fail(body, decls)
    for m in messages:
        assert m in str(err), str(err)
    lines = text.splitlines()
    line = max(i for i, t in enumerate(lines, 1) if fragment in t and i > lines.index("BEGIN") + 1)
    assert (err.location.line, err.location.column) == (line, lines[line - 1].rfind(fragment) + 1), str(err)


# ---- AL --------------------------------------------------------------------------------------


AL_ERRORS = [  # (text, fragment that starts at the error's column, message fragments)
    ("move ARM to E;", "E;", ["missing position: frame `E` has no value", "motionstack teach --name E"]),
    ("move ARM to C via B, Q;", "Q;", ["frame `Q`"]),
    ("move HAND to C;", "HAND", ["unknown arm `HAND`"]),
    ("move ARM to C with duration = 3;", "3;", ["the duration must be a time", "3*seconds"]),
    ("move ARM to C with duration = 3*minutes;", "minutes", ["unknown unit `minutes`"]),
    ("move ARM to C with duration = 3*seconds + 2;", "+", ["adds a time to a plain number"]),
    ("move ARM to C with duration = 0*seconds;", "0*", ["the duration must be > 0 s"]),
    ("move ARM to C with duration = 3*seconds*seconds;", "3*", ["must be a time"]),
    ("move ARM to C with duration = 3/(1-1)*seconds;", "/", ["division by zero"]),
    ("move ARM to C where duration = 3*seconds;", "3*", ["needs a via point"]),
    ("move ARM to C via B with duration = 2*seconds where duration = 3*seconds;", "3*",
     ["must be shorter than the total (2 s)"]),
    ("move ARM to C linearly via B;", "B;", ["`linearly` with via points is not supported"]),
]


@pytest.mark.parametrize(("text", "fragment", "messages"), AL_ERRORS, ids=[a[0][:40] for a in AL_ERRORS])
def test_al_errors_are_located(text, fragment, messages):
    with pytest.raises(ProgramError) as info:
        interpret(parse(text, language="al", filename="bad.al"), positions=POSITIONS)
    err = info.value
    for m in messages:
        assert m in str(err), str(err)
    assert (err.location.line, err.location.column, err.location.filename) == (1, text.find(fragment) + 1, "bad.al")


def test_al_without_positions_file():
    with pytest.raises(ProgramError, match="no positions file was given"):
        interpret(parse("move ARM to C;", language="al"))


def test_al_checks_joint_counts():
    positions = positions_from_dict({"C": {"joints": [1, 2, 3]}})
    with pytest.raises(ProgramError, match="has 3 joint values; the robot has 6 joints"):
        interpret(parse("move ARM to C;", language="al"), positions=positions, joint_types=("revolute",) * 6)
