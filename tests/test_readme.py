"""The README is a page a newcomer reads to the end, and everything it shows is true.

What is checked:

- **Shape**: at most 250 lines; it shows ``make demo`` and ``make test`` and how to call the
  installed command; it never points outside the repository (``../shared``) and names no
  issue or source-file number; its pictures exist and are small; every relative link points
  to a file that exists or to a page of the site's nav (``mkdocs.yml``).
- **The tour's commands**: every line of a ```console block that starts with
  ``$ motionstack`` (joined with its ``\\`` continuation lines; anything after a shell
  ``;``, ``|`` or ``&&`` is dropped) runs through ``motionstack.cli.main`` in this process
  (what the console script calls; its start-up is tested by ``tests/cli``), in order, in a
  scratch folder holding a copy of ``examples/``. The exit code must be 0 (or 2 with exactly
  one ``motionstack: error:`` line when the README shows one), and **the output shown under
  the command must be what it prints**: whitespace runs count as one space and ``…`` matches
  any text (a solve time).
- **The tour's Python** runs in ``tests/test_docs_examples.py`` (with every page of the
  site); here we only check that its shown outputs are marked, so that they are compared.
"""

from __future__ import annotations

import re
import shlex
import shutil
from dataclasses import dataclass
from pathlib import Path

import pytest

from test_docs_examples import matches, parse

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
MAX_LINES = 250
MAX_PICTURE_BYTES = 300_000
#: user-facing text cites sources by bibliography key ([Rocco, p. 69]), never by file number
FORBIDDEN = [r"\bissue \d+", r"REFERENCE\.md", r"\bseed 00\d", r"\b00[0-4] (p|pp|§|eq|Fig)\.?\s*\d",
             r"\.\./shared"]


@dataclass(frozen=True)
class Command:
    line: int
    argv: tuple[str, ...]
    output: str
    expect_error: bool


def commands(markdown: str) -> list[Command]:
    """The ``$ motionstack`` lines of the console blocks, each with the output shown under it."""
    out = []
    for block in parse(markdown):
        if block.language != "console":
            continue
        lines = block.text.splitlines()
        i = 0
        while i < len(lines):
            line = lines[i]
            i += 1
            if not line.startswith("$ motionstack"):
                continue
            start = block.line + i
            text = line[2:]
            while text.endswith("\\") and i < len(lines):
                text = text[:-1] + " " + lines[i].strip()
                i += 1
            tokens = []
            lexer = shlex.shlex(text, posix=True, punctuation_chars=";|&")
            lexer.whitespace_split = True
            for tok in lexer:
                if tok in (";", "|", "||", "&", "&&"):
                    break
                tokens.append(tok)
            shown = []
            while i < len(lines) and not lines[i].startswith("$ "):
                shown.append(lines[i])
                i += 1
            error = any(o.startswith("motionstack: error:") for o in shown)
            out.append(Command(start, tuple(tokens[1:]), "\n".join(shown), error))
    return out


TEXT = README.read_text(encoding="utf-8") if README.exists() else ""
CONSOLE = commands(TEXT)


def test_readme_is_short_and_shows_the_two_commands():
    assert len(TEXT.splitlines()) <= MAX_LINES
    for needed in ("make demo", "make test", ".venv/bin/motionstack", "source .venv/bin/activate"):
        assert needed in TEXT, needed


@pytest.mark.parametrize("pattern", FORBIDDEN)
def test_readme_names_no_issue_source_number_or_outside_path(pattern):
    hits = [m.group(0) for m in re.finditer(pattern, TEXT)]
    assert not hits, hits


def test_pictures_exist_and_are_small():
    pictures = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", TEXT)
    assert pictures, "the README shows one picture"
    for pic in pictures:
        path = ROOT / pic
        assert path.is_file(), pic
        assert path.stat().st_size < MAX_PICTURE_BYTES, (pic, path.stat().st_size)


def test_links_point_to_files_or_pages_of_the_site():
    nav = (ROOT / "mkdocs.yml").read_text(encoding="utf-8")
    for target in re.findall(r"(?<!!)\[[^\]]*\]\(([^)#]+)(?:#[^)]*)?\)", TEXT):
        if "://" in target:
            continue
        path = ROOT / target
        in_nav = target.startswith("docs/") and re.search(rf":\s*{re.escape(target[5:])}\s*$", nav, re.M)
        assert path.exists() or in_nav, f"README links to {target}, which is neither a file nor a page of the nav"


def test_the_tour_python_shows_checked_outputs():
    tour = [b for b in parse(TEXT) if b.language == "python"]
    assert tour and all(not b.skip for b in tour)
    assert any("# →" in b.text for b in tour), "the tour's outputs are marked `# →` so they are compared"


def test_the_tour_has_commands():
    assert len(CONSOLE) >= 2


def test_extractor_finds_commands_and_their_output():
    text = ("# T\n```console\n$ motionstack fk --robot ur5 \\\n    --q 0,0,0,0,0,0\nout\n"
            "$ motionstack ik --robot planar2r --pose 1,0,0,0,0,0; echo $?\nmotionstack: error: no\n2\n"
            "$ echo hi\n```\n")
    cmds = commands(text)
    assert [c.argv for c in cmds] == [("fk", "--robot", "ur5", "--q", "0,0,0,0,0,0"),
                                      ("ik", "--robot", "planar2r", "--pose", "1,0,0,0,0,0")]
    assert [c.expect_error for c in cmds] == [False, True] and cmds[1].line == 6
    assert cmds[0].output == "out"


@pytest.fixture(scope="module")
def scratch(tmp_path_factory):
    d = tmp_path_factory.mktemp("readme")
    if (ROOT / "examples").is_dir():
        shutil.copytree(ROOT / "examples", d / "examples")
    return d


@pytest.mark.parametrize("command", CONSOLE, ids=lambda c: f"line{c.line}-{c.argv[0] if c.argv else ''}")
def test_tour_command_prints_what_the_readme_shows(command, scratch, monkeypatch, capsys):
    """In this process (``motionstack.cli.main``, as the console script calls it): the
    process start-up is tested elsewhere, and one interpreter per line would cost seconds."""
    import matplotlib

    from motionstack.cli import main

    matplotlib.use("Agg")
    monkeypatch.chdir(scratch)
    try:
        main(list(command.argv))
        code = 0
    except SystemExit as exc:
        code = exc.code
    out, err = capsys.readouterr()
    assert "Traceback" not in err and "Traceback" not in out, err[-2000:]
    if command.expect_error:
        lines = err.strip().splitlines()
        assert code == 2 and len(lines) == 1 and lines[0].startswith("motionstack: error:"), err
        assert matches(command.output.split("motionstack: error:", 1)[1].splitlines()[0],
                       lines[0].split("motionstack: error:", 1)[1])
    else:
        assert code == 0, err[-2000:]
        assert matches(command.output, out), f"README line {command.line} shows\n{command.output}\nbut it printed\n{out}"
