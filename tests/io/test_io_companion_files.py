"""One discovery rule for a program's companion files, shared by `run` and `run_program` (issue 10 #13)."""

import json
import shutil
from pathlib import Path

import pytest

from motionstack.cli import main
from motionstack.errors import InvalidInput, ProgramError
from motionstack.execute import ExecutionSettings, run_program_file
from motionstack.io import companion_files
from motionstack.program import SimulatedIO
from motionstack.robot import load_robot

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "programs"
NO_SIM = ExecutionSettings(simulate=False)
PUMA = load_robot("puma560")


def pack_copy(tmp_path, *, io: bool) -> Path:
    """pack.pdl with its positions file, and its I/O file when ``io``, in a fresh folder."""
    shutil.copy(EXAMPLES / "pack.pdl", tmp_path / "pack.pdl")
    shutil.copy(EXAMPLES / "pack_positions.yaml", tmp_path / "pack_positions.yaml")
    if io:
        shutil.copy(EXAMPLES / "pack_io.yaml", tmp_path / "pack_io.yaml")
    return tmp_path / "pack.pdl"


def test_the_rule_is_stem_positions_and_stem_io_beside_the_program(tmp_path):
    assert companion_files(tmp_path / "pack.pdl") == companion_files(str(tmp_path / "pack.pdl"))
    found = companion_files(tmp_path / "pack.pdl")
    assert found.positions is None and found.io is None
    (tmp_path / "pack_io.yaml").mkdir()                        # a directory is not a companion file
    (tmp_path / "pack_positions.yml").write_text("{}\n")        # nor another extension
    (tmp_path / "other_io.yaml").write_text("{}\n")             # nor another stem
    assert companion_files(tmp_path / "pack.pdl").io is None
    assert companion_files(tmp_path / "pack.pdl").positions is None
    (tmp_path / "sub").mkdir()
    prog = pack_copy(tmp_path / "sub", io=True)
    found = companion_files(prog)
    assert (found.positions, found.io) == (prog.with_name("pack_positions.yaml"), prog.with_name("pack_io.yaml"))
    with pytest.raises(InvalidInput, match="`program` must be a path"):
        companion_files(3)


def test_run_program_finds_both_companions(tmp_path):
    with pytest.raises(ProgramError) as info:              # positions found, no I/O file: the wait never ends
        run_program_file(PUMA, pack_copy(tmp_path, io=False), settings=NO_SIM)
    assert "no I/O file was given, so $DIN[1] always reads OFF — give one with `--io FILE`" in str(info.value)
    assert info.value.location.line == 10
    found = run_program_file(PUMA, pack_copy(tmp_path, io=True), settings=NO_SIM)
    given = run_program_file(PUMA, EXAMPLES / "pack.pdl", positions=EXAMPLES / "pack_positions.yaml",
                             io=EXAMPLES / "pack_io.yaml", settings=NO_SIM)
    assert found.duration == pytest.approx(given.duration, rel=1e-12)
    assert len(found.samples) == len(given.samples)


def test_explicit_arguments_win_over_companions(tmp_path):
    prog = pack_copy(tmp_path, io=True)
    with pytest.raises(ProgramError, match="no I/O file was given"):
        run_program_file(PUMA, prog, io=SimulatedIO(), settings=NO_SIM)
    with pytest.raises(ProgramError, match=r"\$DIN\[1\] is not in the I/O data, so it always reads OFF"):
        run_program_file(PUMA, prog, io={}, settings=NO_SIM)


def test_cli_run_finds_the_io_file_too(tmp_path, capsys):
    prog = pack_copy(tmp_path, io=True)
    with pytest.raises(SystemExit) as done:
        main(["run", str(prog), "--no-sim", "--json"])
    assert done.value.code == 0
    out = capsys.readouterr().out
    assert json.loads(out)["cycle_times"][0] > 0
    (tmp_path / "b").mkdir()
    bare = pack_copy(tmp_path / "b", io=False)
    with pytest.raises(SystemExit) as info:
        main(["run", str(bare), "--no-sim"])
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert "no I/O file was given" in err and err.count("\n") == 1


def test_cli_run_says_a_directory_program_is_a_directory(tmp_path, capsys):
    (tmp_path / "x.pdl").mkdir()
    with pytest.raises(SystemExit) as info:
        main(["run", str(tmp_path / "x.pdl")])
    assert info.value.code == 2 and "is a directory" in capsys.readouterr().err
