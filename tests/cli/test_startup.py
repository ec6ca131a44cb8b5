"""The command line answers at once: commands registered without importing them.

``motionstack --help`` is written from :data:`motionstack.cli.registry.COMMANDS`; a
command's module is imported only when that command runs or shows its own help, and a
command module's top level imports nothing heavy (bench/startup.py times it).
"""

from __future__ import annotations

import importlib
import inspect
import json
import re
import subprocess
import sys
import warnings
from pathlib import Path
from typing import Any

import pytest
import typer
from typer.testing import CliRunner

import motionstack
import motionstack.cli
from motionstack.cli import app, main
from motionstack.cli.registry import COMMANDS

HEAVY = ("pinocchio", "numba", "scipy", "matplotlib", "plotly", "ray", "lark")

_CHILD = """
import io, json, sys
from contextlib import redirect_stdout
from motionstack.cli import main
from motionstack.cli.registry import COMMANDS

def run(argv):
    out = io.StringIO()
    try:
        with redirect_stdout(out):
            main(argv)
    except SystemExit as exc:
        return exc.code, out.getvalue()

heavy = {}
top = run(["--help"])
heavy["--help"] = [m for m in HEAVY if m in sys.modules]
for entry in COMMANDS:
    run([entry.name, "--help"])
    heavy[entry.name + " --help"] = [m for m in HEAVY if m in sys.modules]
print(json.dumps({"top": top, "heavy": heavy, "pydantic": "pydantic" in sys.modules}))
"""


@pytest.fixture(scope="module")
def child() -> dict:
    """One fresh interpreter: the help of the top level and of every command, then ``sys.modules``."""
    proc = subprocess.run([sys.executable, "-c", f"HEAVY = {HEAVY!r}\n{_CHILD}"], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout.strip().splitlines()[-1])


def test_help_imports_nothing_heavy(child):
    """Neither the top-level help nor any command's own help imports pinocchio, numba, scipy, …"""
    loaded = {what: mods for what, mods in child["heavy"].items() if mods}
    assert not loaded, f"--help imported heavy modules: {loaded}"


def test_help_does_not_wait_for_pydantic(child):
    """Typer validates option values with pydantic (~0.1 s to import); no --help needs it.

    (cli.lazy_group.HelpFlagGroup: a group's own unset --help is False, not None, so typer
    does not coerce it on the way to the subcommand's help.)
    """
    assert child["pydantic"] is False


def test_top_level_help_lists_every_command_with_its_line(child):
    code, text = child["top"]
    assert code == 0
    flat = " ".join(text.split())
    for entry in COMMANDS:
        assert f" {entry.name} " in flat
        first_words = " ".join(entry.help.split()[:4])
        assert first_words in flat, f"{entry.name}: {first_words!r} not in the help"


def test_version(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0
    assert capsys.readouterr().out.strip() == f"motionstack {motionstack.__version__}" == "motionstack 0.1.0"
    result = CliRunner().invoke(app, ["--version"])
    assert result.exit_code == 0 and result.stdout.strip() == "motionstack 0.1.0"


def _defined(entry) -> Any:
    owner = getattr(importlib.import_module(entry.module), entry.attribute)
    assert isinstance(owner, typer.Typer), f"{entry.module}.{entry.attribute} is not a typer.Typer"
    if entry.group:
        return typer.main.get_group(owner)
    names = {c.name or c.callback.__name__.replace("_", "-") for c in owner.registered_commands}
    assert entry.name in names, f"{entry.module} defines {sorted(names)}, not {entry.name!r}"
    command = typer.main.get_command(owner)
    return command.commands[entry.name] if isinstance(command, typer.core.TyperGroup) else command


@pytest.mark.parametrize("entry", COMMANDS, ids=lambda e: e.name)
def test_every_registry_entry_names_a_command_its_module_defines(entry):
    command = _defined(entry)
    text = command.help or ""
    assert inspect.cleandoc(text).split("\n\n")[0].replace("\n", " ") == entry.help, (
        f"{entry.name}: the registry's help line differs from the command's")


def test_every_module_with_commands_is_registered():
    modules = {e.module for e in COMMANDS}
    for path in sorted(Path(motionstack.cli.__file__).parent.glob("*.py")):
        text = path.read_text(encoding="utf-8")
        if re.search(r"^@\w+\.command\(", text, flags=re.MULTILINE):
            assert f"motionstack.cli.{path.stem}" in modules, f"{path.name} defines commands the registry does not list"


def test_choice_lists_spelt_out_for_the_help_agree_with_the_library():
    from motionstack.cli import mobile_commands, plan_command
    from motionstack.mobile import references
    from motionstack.mobile.models import MODEL_NAMES
    from motionstack.plan import BUILTIN_PLANNERS, planner_names

    assert plan_command.BUILTIN_PLANNERS == planner_names()[: len(BUILTIN_PLANNERS)]   # the registry's own
    assert mobile_commands._MODEL_NAMES == MODEL_NAMES
    assert set(mobile_commands._CURVES) == set(references.REFERENCE_NAMES)


def test_unknown_command_suggests_the_nearest(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["ptpp"])
    assert exc.value.code == 2
    assert "No such command 'ptpp'. Did you mean 'ptp'?" in capsys.readouterr().err


def test_no_arguments_prints_the_help_once(capsys):
    with pytest.raises(SystemExit) as exc:
        main([])
    assert exc.value.code == 2
    assert capsys.readouterr().out.count("Usage: motionstack") == 1


def test_the_models_assumed_limits_warning_is_one_short_line(capsys, tmp_path):
    """arm7 has no acceleration/jerk limits: one line naming them and `--limits`; none once they are given."""
    from motionstack.errors import AssumedLimitsWarning
    from motionstack.robot import load_robot

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        load_robot("arm7")
    assert any(issubclass(w.category, AssumedLimitsWarning) for w in caught)  # the warning the CLI replaces
    with pytest.raises(SystemExit) as exc:
        main(["fk", "--robot", "arm7", "--q", "0,0,0,0,0,0,0"])
    err = capsys.readouterr().err
    assert exc.value.code == 0 and err.count("\n") == 1
    assert err.startswith("motionstack: warning: arm7: assumed joint limits for acceleration and jerk")
    assert "--limits FILE" in err and len(err) < 200
    lim = tmp_path / "lim.yaml"
    lim.write_text("acceleration: [5, 5, 5, 5, 5, 5, 5]\njerk: [50, 50, 50, 50, 50, 50, 50]\n")
    with pytest.raises(SystemExit) as exc:
        main(["fk", "--robot", "arm7", "--q", "0,0,0,0,0,0,0", "--limits", str(lim)])
    assert exc.value.code == 0 and capsys.readouterr().err == ""
