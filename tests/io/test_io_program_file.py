"""Program files: read by io, parsed by program (issue 9 §4, issue 11 §3)."""

import pytest

from motionstack.errors import InvalidInput, ProgramError
from motionstack.io import load_program, program_language


def test_a_directory_given_as_a_program_says_so(tmp_path):
    d = tmp_path / "pack.pdl"
    d.mkdir()
    for arg in (d, str(d)):
        with pytest.raises(InvalidInput, match=r"program file '.*pack\.pdl' is a directory; give the file itself"):
            load_program(arg)


def test_program_files_keep_their_name_and_language(tmp_path):
    f = tmp_path / "p.al"
    f.write_text("move ARM to C;\n", encoding="utf-8")
    assert program_language(f).name == "al" and program_language(f, language="pdl2").name == "pdl2"
    prog = load_program(f)
    assert (prog.language, prog.filename, prog.body[0].target.name) == ("al", str(f), "C")
    assert load_program(f, filename="shown.al").filename == "shown.al"
    bad = tmp_path / "bad.pdl"
    bad.write_text("PROGRAM p\nBEGIN\n  MOVE TO\nEND p\n", encoding="utf-8")
    with pytest.raises(ProgramError) as info:
        load_program(bad)
    assert info.value.location.filename == str(bad) and info.value.location.line == 3
    assert info.value.location.context == "  MOVE TO\n         ^"


def test_non_utf8_program_is_one_line(tmp_path):
    f = tmp_path / "p.pdl"
    f.write_bytes(b"PROGRAM p\n-- \xff\nBEGIN\nEND p\n")
    with pytest.raises(InvalidInput, match=r"is not UTF-8 text \(byte 13 is 0xff\); save it as UTF-8"):
        load_program(f)
