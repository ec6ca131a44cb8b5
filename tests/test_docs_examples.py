"""Every ```python block of README.md and docs/**/*.md runs, and what it shows it prints.

How a page is run
-----------------
- One test per page. The page's ```python blocks run **in order, in one namespace** (a
  reader follows a page from the top, so a later block may use an earlier block's names),
  in-process, with matplotlib's Agg backend, in a scratch folder holding a copy of
  ``examples/`` (so ``"examples/programs/pack.pdl"`` resolves and written files land there).
- Shell blocks (```console, ```sh, ```text, ```yaml, …) are not run here; the README
  tour's commands are checked by ``tests/test_readme.py``.

How a shown output is checked (two markers)
-------------------------------------------
- ``# → expected`` at the end of a top-level statement (its last line): the text that
  statement prints must be ``expected``. Typically ``print(x)  # → 1.5``.
- A ```text title="output" block right after a ```python block (only blank lines or one
  short line of prose such as "prints" between them): the whole block's printed text must be
  that block's text.

Comparison: runs of whitespace (line breaks included) count as one space and the ends are
stripped, so numpy's column padding and the rendering of a long line do not matter; ``…``
matches any text (a changing timing, or output left out).

Markers that change what runs
-----------------------------
- ``<!-- skip -->`` on the line before a ```python block: the block is not run (a fragment
  that needs hardware, a cluster or a long time). Keep these rare.
- ``<!-- docs-test: slow -->`` anywhere on a page: the page's test is marked ``slow`` (run
  by ``make test-all``). README.md and docs/getting-started.md must never be slow.
"""

from __future__ import annotations

import ast
import contextlib
import io
import re
import shutil
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
ARROW = "# →"
SKIP = "<!-- skip -->"
SLOW = "<!-- docs-test: slow -->"
_OPEN = re.compile(r"^(`{3,})\s*([\w+-]*)(.*)$")


@dataclass(frozen=True)
class Block:
    language: str
    info: str           # what follows the language on the fence line
    line: int           # 1-based line of the opening fence
    text: str
    skip: bool
    output: str | None  # the text of the ```text title="output" block that follows, if any


def parse(markdown: str) -> list[Block]:
    """The fenced blocks of a page, each python block with the output block that follows it."""
    raw: list[tuple[str, str, int, str, bool, int]] = []   # lang, info, line, text, skip, end line
    lines = markdown.splitlines()
    i = 0
    prev = ""
    while i < len(lines):
        m = _OPEN.match(lines[i].strip())
        if not m:
            if lines[i].strip():
                prev = lines[i].strip()
            i += 1
            continue
        fence, lang, info = m.group(1), m.group(2).lower(), m.group(3).strip()
        start, body = i + 1, []
        i += 1
        while i < len(lines) and lines[i].strip() != fence:
            body.append(lines[i])
            i += 1
        raw.append((lang, info, start, "\n".join(body) + "\n", prev == SKIP, i + 1))
        prev = ""
        i += 1
    out: list[Block] = []
    for k, (lang, info, start, text, skip, end) in enumerate(raw):
        output = None
        if lang in ("python", "py") and k + 1 < len(raw):
            nlang, ninfo, nstart, ntext, _, _ = raw[k + 1]
            between = [s for s in lines[end:nstart - 1] if s.strip()]
            if nlang == "text" and 'title="output"' in ninfo and len(between) <= 1 and \
                    all(len(s) < 40 for s in between):
                output = ntext
        out.append(Block(lang, info, start, text, skip, output))
    return out


def normalise(text: str) -> str:
    return " ".join(text.split())


def matches(expected: str, actual: str) -> bool:
    """``…`` in ``expected`` matches any text; whitespace runs are one space."""
    parts = [re.escape(p) for p in normalise(expected).split("…")]
    pattern = r"\s*.*?\s*".join(parts)
    return re.fullmatch(pattern, normalise(actual), flags=re.S) is not None


def _arrow(source_lines: list[str], stmt: ast.stmt) -> str | None:
    last = source_lines[stmt.end_lineno - 1]
    if ARROW not in last:
        return None
    # the marker must be in a comment, not inside a string literal of the statement
    tail = last[stmt.end_col_offset:]
    if ARROW not in tail:
        return None
    return tail.split(ARROW, 1)[1].strip()


def run_block(block: Block, namespace: dict, filename: str) -> None:
    """Run one block statement by statement, checking each ``# →`` and the output block."""
    source = block.text
    lines = source.splitlines()
    tree = ast.parse(source, filename=filename)
    shown = io.StringIO()
    for stmt in tree.body:
        expected = _arrow(lines, stmt)
        code = compile(ast.Module(body=[stmt], type_ignores=[]), filename, "exec")
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            exec(code, namespace)
        shown.write(buf.getvalue())
        if expected is not None:
            line = block.line + stmt.end_lineno
            assert matches(expected, buf.getvalue()), (
                f"{filename}:{line}: shown `# → {expected}`, printed {buf.getvalue()!r}")
    if block.output is not None:
        assert matches(block.output, shown.getvalue()), (
            f"{filename}: the output block after line {block.line} shows\n{block.output}\n"
            f"but the block printed\n{shown.getvalue()}")


def pages() -> list[Path]:
    found = [ROOT / "README.md"] if (ROOT / "README.md").exists() else []
    found += sorted((ROOT / "docs").rglob("*.md")) if (ROOT / "docs").is_dir() else []
    return [p for p in found if any(b.language in ("python", "py") for b in parse(p.read_text("utf-8")))]


def _param(page: Path):
    rel = page.relative_to(ROOT).as_posix()
    slow = SLOW in page.read_text("utf-8")
    return pytest.param(page, id=rel, marks=[pytest.mark.slow] if slow else [])


@pytest.fixture
def scratch(tmp_path, monkeypatch):
    if (ROOT / "examples").is_dir():
        shutil.copytree(ROOT / "examples", tmp_path / "examples")
    monkeypatch.chdir(tmp_path)
    return tmp_path


@pytest.mark.parametrize("page", [_param(p) for p in pages()])
def test_page_examples_run_and_print_what_they_show(page, scratch):
    import matplotlib

    matplotlib.use("Agg")
    rel = page.relative_to(ROOT).as_posix()
    namespace: dict = {"__name__": "__docs__"}
    for block in parse(page.read_text("utf-8")):
        if block.language in ("python", "py") and not block.skip:
            run_block(block, namespace, f"{rel}:{block.line}")


def test_readme_and_getting_started_are_in_the_default_run():
    for name in ("README.md", "docs/getting-started.md"):
        path = ROOT / name
        if path.exists():
            assert SLOW not in path.read_text("utf-8"), f"{name} must run in the default test run"


def test_the_runner_on_a_fixed_text():
    text = ("# T\n```python\nx = 2\nprint(x)  # → 2\n```\nprints\n\n```text title=\"output\"\n2\n```\n"
            "<!-- skip -->\n```python\nraise SystemExit\n```\n```console\n$ motionstack --help\n```\n"
            "```python\nprint([0.5, x], 'a')  # → [0.5, 2] …\nfor k in range(2):\n    print(k)  # → 1\n```\n")
    found = parse(text)
    assert [(b.language, b.line, b.skip, b.output) for b in found] == [
        ("python", 2, False, "2\n"), ("text", 8, False, None), ("python", 12, True, None),
        ("console", 15, False, None), ("python", 18, False, None)]
    ns: dict = {}
    run_block(found[0], ns, "t")
    with pytest.raises(AssertionError, match="shown `# → 1`"):
        run_block(found[4], ns, "t")          # the loop prints "0 1", not "1"
    assert matches("a … d", "a b\n c   d") and not matches("a b", "a c")
