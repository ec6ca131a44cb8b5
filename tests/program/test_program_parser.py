"""Parsing: every statement form of the PDL2 and AL subsets, and located syntax errors."""

from __future__ import annotations

import pytest
from program_samples import program_text

from motionstack.errors import InvalidInput, ProgramError
from motionstack.io import load_program
from motionstack.program import (
    LANGUAGES,
    Language,
    ast,
    detect_language,
    get_language,
    language_for_extension,
    parse,
    register_language,
)

PACK = """PROGRAM pack
VAR
  home, feeder, table, discard : POSITION
BEGIN CYCLE
  MOVE TO home
  OPEN HAND 1
  WAIT FOR $DIN[1] = ON
  -- signals feeder ready
  MOVE TO feeder
  CLOSE HAND 1
  IF $DIN[2] = OFF THEN
    -- determines if good part
    MOVE TO table
  ELSE
    MOVE TO discard
  ENDIF
  OPEN HAND 1
  -- drop part on table or in bin
END pack
"""


def body_of(text: str) -> tuple[ast.Statement, ...]:
    return parse(text, language="pdl2").body


def test_lecture_pack_program_parses_to_its_statements():
    """The program of seed 000 ("Program example"), line for line."""
    prog = parse(PACK, language="pdl2", filename="pack.pdl")
    assert (prog.name, prog.cycle, prog.language, prog.filename) == ("pack", True, "pdl2", "pack.pdl")
    assert [d.type for d in prog.declarations] == ["POSITION"]
    assert [n.name for n in prog.declarations[0].names] == ["home", "feeder", "table", "discard"]
    kinds = [type(s).__name__ for s in prog.body]
    assert kinds == ["Move", "HandAction", "Wait", "Move", "HandAction", "If", "HandAction"]
    assert [s.loc.line for s in prog.body] == [5, 6, 7, 9, 10, 11, 17]
    branch = prog.body[5]
    assert isinstance(branch, ast.If)
    assert branch.then[0].destination.target.name == "table" and branch.then[0].loc.line == 13
    assert branch.otherwise[0].destination.target.name == "discard"
    assert prog.begin.line == 4 and prog.end_name.name == "pack"


@pytest.mark.parametrize(
    ("statement", "check"),
    [
        ("MOVE TO feeder", lambda s: isinstance(s.destination, ast.To) and s.trajectory is None and not s.fly),
        ("MOVE JOINT TO feeder", lambda s: s.trajectory == "joint"),
        ("MOVE LINEAR TO POS(1, 2, 3, 4, 5, 6, 'S E W')",
         lambda s: s.trajectory == "linear" and len(s.destination.target.args) == 7),
        ("MOVE CIRCULAR TO table VIA feeder", lambda s: s.trajectory == "circular" and s.destination.via.name == "feeder"),
        ("MOVE TO JNTP(0, 10, 20, 30, 40, 50)", lambda s: isinstance(s.destination.target, ast.JntpLiteral)),
        ("MOVE NEAR feeder BY 250.0", lambda s: isinstance(s.destination, ast.Near) and s.destination.distance.value == 250.0),
        ("MOVE AWAY 250.0", lambda s: isinstance(s.destination, ast.Away)),
        ("MOVE RELATIVE VEC(100, 0, 100) IN TOOL", lambda s: s.destination.frame == "tool"),
        ("MOVE ABOUT VEC(0, 100, 0) BY 90 IN BASE", lambda s: s.destination.frame == "base" and s.destination.angle.value == 90),
        ("MOVE BY {1, 2, 3, 4, 5, 6}", lambda s: len(s.destination.deltas) == 6),
        ("MOVE FOR 100 TO feeder", lambda s: isinstance(s.destination, ast.For)),
        ("MOVEFLY TO feeder ADVANCE", lambda s: s.fly and s.advance),
        ("MOVEFLY LINEAR TO feeder", lambda s: s.fly and not s.advance),
        ("MOVE ARM[1] TO feeder", lambda s: s.arm.value == 1),
        ("MOVE TO feeder WITH $PROG_SPD_OVR=50, $LIN_SPD=0.6, $PROG_ACC_OVR = 80, $PROG_DEC_OVR=70",
         lambda s: [w.name for w in s.with_items] == ["$PROG_SPD_OVR", "$LIN_SPD", "$PROG_ACC_OVR", "$PROG_DEC_OVR"]),
        ("OPEN HAND 1", lambda s: isinstance(s, ast.HandAction) and s.action == "open"),
        ("CLOSE HAND 2", lambda s: s.action == "close" and s.hand.value == 2),
        ("WAIT FOR $DIN[3] = OFF", lambda s: isinstance(s, ast.Wait) and s.condition.op == "="),
        ("DELAY 500", lambda s: isinstance(s, ast.Delay)),
        ("n := (n + 1) * 2 - 3 DIV 2 MOD 5", lambda s: isinstance(s, ast.Assign) and s.value.op == "-"),
        ("$BASE := POS(0, 0, 100, 0, 0, 0)", lambda s: s.target.name == "$BASE"),
        ("$TOOL := POS(0, 0, 100, 0, 0, 0)", lambda s: s.target.name == "$TOOL"),
        ("$DOUT[4] := ON", lambda s: s.target.name == "$DOUT" and s.target.index.value == 4),
    ],
)
def test_every_statement_form_parses(statement, check):
    text = program_text(f"  {statement}")
    (stmt,) = body_of(text)
    assert check(stmt), stmt
    assert stmt.loc.line == 6 and stmt.loc.column == 3


def test_if_else_nests_and_else_is_optional():
    text = program_text("IF n > 1 THEN\n  IF TRUE THEN\n    DELAY 1\n  ENDIF\nELSE\n  DELAY 2\nENDIF\nIF FALSE THEN\nENDIF",
                        "  n : INTEGER\n")
    outer, empty = body_of(text)
    assert isinstance(outer.then[0], ast.If) and outer.then[0].otherwise is None
    assert isinstance(outer.otherwise[0], ast.Delay)
    assert empty.then == () and empty.otherwise is None


def test_keywords_are_case_insensitive_and_comments_are_skipped():
    text = ("-- leading comment\nprogram Mixed -- trailing\nvar\n  p : position\n\n   -- blank and comment lines\n"
            "begin\n  Move Linear To p   -- go\n  open hand 1\nend MIXED\n")
    prog = parse(text, language="pdl2")
    assert prog.name == "Mixed" and prog.declarations[0].type == "POSITION"
    assert prog.body[0].trajectory == "linear" and prog.body[0].loc.line == 8
    assert prog.body[1].loc.line == 9


def test_names_that_start_with_a_keyword_are_names():
    (stmt,) = body_of(program_text("  movement := 1", "  movement : INTEGER\n"))
    assert isinstance(stmt, ast.Assign) and stmt.target.name == "movement"


def test_operator_precedence_is_or_and_not_comparison_sum_product():
    (stmt,) = body_of(program_text("  b := NOT 1 + 2 * 3 < 4 AND TRUE OR FALSE", "  b : BOOLEAN\n"))
    e = stmt.value
    assert e.op == "OR"
    assert e.left.op == "AND" and e.left.left.op == "NOT"
    cmp = e.left.left.operand
    assert cmp.op == "<" and cmp.left.op == "+" and cmp.left.right.op == "*"


def test_numbers_keep_integer_and_real_apart():
    (stmt,) = body_of(program_text("  x := 3 + 2.5 + 1e3 + .5", "  x : REAL\n"))
    values = []
    e = stmt.value
    while isinstance(e, ast.Binary):
        values.append(e.right.value)
        e = e.left
    values.append(e.value)
    assert values[::-1] == [3, 2.5, 1000.0, 0.5]
    assert isinstance(values[-1], int) and isinstance(values[0], float)


# ---- AL --------------------------------------------------------------------------------------


def test_al_forms_of_craig_5_7_parse():
    """Craig §5.7 (seed 004): the five forms of the AL move statement."""
    text = (
        "move ARM to C;\n"
        "move ARM to C linearly with duration = 3*seconds;\n"
        "move ARM to C via B, A, D;\n"
        "move ARM to C via B with duration = 6*seconds;\n"
        "move ARM to C via B where duration = 3*seconds;\n"
    )
    prog = parse(text, language="al", filename="demo.al")
    assert prog.language == "al" and prog.name == "demo" and not prog.cycle
    m1, m2, m3, m4, m5 = prog.body
    assert (m1.target.name, m1.linearly, m1.vias, m1.duration) == ("C", False, (), None)
    assert m2.linearly and m2.duration.op == "*" and m2.duration.right.name == "seconds"
    assert [v.name for v in m3.vias] == ["B", "A", "D"]
    assert m4.duration is not None and m4.first_duration is None
    assert m5.first_duration is not None and m5.duration is None
    assert [m.loc.line for m in prog.body] == [1, 2, 3, 4, 5]


def test_al_is_free_form_and_case_insensitive():
    prog = parse("MOVE arm TO c\n  VIA b -- comment\n  WITH DURATION = (1 + 0.5) * seconds ;", language="al")
    (m,) = prog.body
    assert m.vias[0].name == "b" and m.duration.op == "*"


# ---- syntax errors ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "line", "column", "fragments"),
    [
        (program_text("  MOVE TO"), 6, 10, ["unexpected end of line", "expected an expression"]),
        (program_text("  MOVE TO feeder table"), 6, 18, ["unexpected 'table'", "ADVANCE", "VIA", "WITH"]),
        (program_text("  MOVE TO @"), 6, 11, ["unexpected character '@'", "expected an expression"]),
        (program_text("  MOVE SIDEWAYS TO feeder"), 6, 8, ["unexpected 'SIDEWAYS'", "TO", "NEAR", "LINEAR"]),
        (program_text("  IF TRUE THEN\n  DELAY 1\n"), 9, 1, ["unexpected 'END'", "ENDIF"]),
        (program_text("  x := (1 + 2", "  x : INTEGER\n"), 5, 14, ["expected ')'"]),
        ("PROGRAM p\nBEGIN\n", 2, 6, ["unexpected end of program", "END", "MOVE"]),
        ("PROGRAM p\nBEGIN\nEND p\nMOVE TO x\n", 4, 1, ["unexpected 'MOVE'", "expected end of program"]),
        ("", 1, 1, ["unexpected end of program", "PROGRAM"]),
        ("PROGRAM p\nVAR\n  x : COMPLEX\nBEGIN\nEND p\n", 3, 7, ["unexpected 'COMPLEX'", "INTEGER", "POSITION"]),
    ],
)
def test_pdl2_syntax_errors_name_token_expected_and_place(text, line, column, fragments):
    with pytest.raises(ProgramError) as info:
        parse(text, language="pdl2", filename="bad.pdl")
    err = info.value
    assert (err.location.line, err.location.column, err.location.filename) == (line, column, "bad.pdl")
    assert str(err).startswith("syntax error:")
    for f in fragments:
        assert f in str(err), str(err)
    caret = err.location.context.splitlines()[-1]
    assert caret == " " * (column - 1) + "^"
    assert isinstance(err, SyntaxError)  # the standard type callers expect


@pytest.mark.parametrize(
    ("text", "line", "column", "fragments"),
    [
        ("move ARM to;", 1, 12, ["unexpected ';'", "a name"]),
        ("move ARM to C", 1, 13, ["unexpected end of program", "VIA", "';'"]),
        ("move ARM to C via;", 1, 18, ["unexpected ';'"]),
        ("move ARM to C with speed = 3;", 1, 20, ["unexpected 'speed'", "DURATION"]),
        ("move ARM to C with duration = 3*seconds with duration = 2*seconds;", 1, 58, ["given twice"]),
    ],
)
def test_al_syntax_errors(text, line, column, fragments):
    with pytest.raises(ProgramError) as info:
        parse(text, language="al")
    assert (info.value.location.line, info.value.location.column) == (line, column)
    for f in fragments:
        assert f in str(info.value)


def test_deep_nesting_is_a_program_error_not_a_recursion_error():
    parse(program_text("  x := " + "(" * 3000 + "1" + ")" * 3000, "  x : INTEGER\n"), language="pdl2")  # flat tree
    with pytest.raises(ProgramError, match="nests too deeply"):
        parse(program_text("IF TRUE THEN\n" * 2000 + "ENDIF\n" * 2000, ""), language="pdl2")
    with pytest.raises(ProgramError, match="nests too deeply"):
        parse(program_text("  b := " + "NOT " * 5000 + "TRUE", "  b : BOOLEAN\n"), language="pdl2")


# ---- facade ----------------------------------------------------------------------------------


def test_the_registry_holds_pdl2_and_al_by_name_extension_and_detection():
    assert list(LANGUAGES) == ["pdl2", "al"]
    pdl2, al = LANGUAGES["pdl2"], LANGUAGES["al"]
    assert (pdl2.extensions, al.extensions) == ((".pdl", ".pdl2"), (".al",))
    assert pdl2.emit is None and al.emit is None  # no language writes programs yet
    assert get_language("pdl2") is pdl2 and get_language("AL") is al
    assert language_for_extension(".pdl") is pdl2 and language_for_extension(".PDL2") is pdl2
    assert language_for_extension(".al") is al
    assert detect_language("-- pick\n\nPROGRAM p\nBEGIN\nEND p") is pdl2
    assert detect_language("  -- frames from the file\nmove ARM to C;") is al
    assert (pdl2.detect(PACK), al.detect(PACK)) == (True, False)
    assert pdl2.parse(PACK, filename="pack.pdl").language == "pdl2"
    assert parse("move ARM to C;").language == "al"
    assert parse(PACK).name == "pack"


def test_unknown_languages_and_extensions_list_the_registered_ones():
    registered = r"registered: pdl2 \(\.pdl, \.pdl2\), al \(\.al\)"
    with pytest.raises(InvalidInput, match="unknown program language 'karel'; " + registered):
        get_language("karel")
    with pytest.raises(InvalidInput, match="unknown program language 'karel'"):
        parse("", language="karel")
    with pytest.raises(InvalidInput, match="no program language has the extension '.txt'; " + registered):
        language_for_extension(".txt")
    with pytest.raises(InvalidInput, match=r"extension \(none\)"):
        language_for_extension("")
    with pytest.raises(InvalidInput, match="cannot tell the language of this program text: no registered "
                                           "language recognises it; pass language= one of: pdl2, al"):
        detect_language("DELAY 5\n")
    with pytest.raises(InvalidInput, match="program text"):
        parse(b"PROGRAM p", language="pdl2")


def test_a_language_is_registered_once_with_its_own_extensions():
    pdl2 = LANGUAGES["pdl2"]
    with pytest.raises(InvalidInput, match="named 'pdl2' is already registered"):
        register_language(pdl2)
    with pytest.raises(InvalidInput, match="the extension '.al' already selects the language 'al'"):
        register_language(Language("krl", (".src", ".al"), lambda t: False, pdl2.parse, pdl2.lower))
    assert "krl" not in LANGUAGES
    with pytest.raises(InvalidInput, match="`name` must be a lower-case identifier"):
        Language("KRL", (".src",), lambda t: False, pdl2.parse, pdl2.lower)
    with pytest.raises(InvalidInput, match="`extensions` must be a non-empty tuple"):
        Language("krl", ("src",), lambda t: False, pdl2.parse, pdl2.lower)
    with pytest.raises(InvalidInput, match="`lower` of language 'krl' must be callable"):
        Language("krl", (".src",), lambda t: False, pdl2.parse, None)
    with pytest.raises(InvalidInput, match="more than one language"):
        try:  # two languages that both claim a text: detection refuses to choose
            register_language(Language("al_too", (".al2",), lambda t: t.lstrip().lower().startswith("move"),
                                       LANGUAGES["al"].parse, LANGUAGES["al"].lower))
            detect_language("move ARM to C;")
        finally:
            from motionstack.program import languages
            languages._REGISTRY.pop("al_too", None)
    assert list(LANGUAGES) == ["pdl2", "al"]


def test_load_program_reads_files_only(tmp_path):
    f = tmp_path / "p.pdl"
    f.write_text(PACK, encoding="utf-8")
    assert load_program(f).filename == str(f)
    assert load_program(str(f)).name == "pack"
    assert load_program(f).language == "pdl2"
    g = tmp_path / "demo.txt"
    g.write_text("move ARM to C;", encoding="utf-8")
    assert load_program(g, language="al").body[0].target.name == "C"
    with pytest.raises(InvalidInput, match="does not exist"):
        load_program(tmp_path / "missing.pdl")
    with pytest.raises(InvalidInput, match=r"cannot tell the language of '.*demo\.txt' from its extension: "
                                           "no program language has the extension '.txt'"):
        load_program(g)
    with pytest.raises(InvalidInput, match="`path` must be a program file path"):
        load_program(None)
