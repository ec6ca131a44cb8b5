"""User-facing text names its sources by bibliography key, never by internal numbering.

Docstrings are the API reference and messages reach the user, so no docstring or string
literal in ``src/`` — no page of ``docs/`` or the README, no docstring, string or comment of
the benchmarks (``bench/*.py``), the examples (``examples/**``) or the tools (``tools/*.py``),
and no line of the example programs, scenes and data files — may name a tracker issue
("issue 16"), a source document by file number ("000 pp. 63–82", "seed 002 §3.3.1",
"001's planar arm") or the maintainers' private formula notes. Sources are cited as
``[Key, page or section]`` with a key defined in ``docs/bibliography.md``.
"""

from __future__ import annotations

import ast
import io
import re
import tokenize
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "motionstack"
DOCS = ROOT / "docs"
#: Shipped beside the package and read by users: benchmarks, examples, tools.
SCRIPTS = [ROOT / "bench", ROOT / "tools"]
EXAMPLES = ROOT / "examples"
#: Example files read as text, every line (programs, scenes, positions, waypoints, jobs).
EXAMPLE_TEXT_SUFFIXES = {".pdl", ".al", ".yaml", ".yml", ".csv", ".jsonl", ".json", ".md", ".txt"}
BIBLIOGRAPHY = DOCS / "bibliography.md"

# A source-document number: 000, 001, 002, 004 standing alone (not 0.001, 20,001, #000,
# 1_000, 10:00:01 or a path); a "seed" followed by a number; an issue number.
FORBIDDEN = {
    "an issue number": re.compile(r"\bissues? #?\d+", re.IGNORECASE),
    "a seed number": re.compile(r"\bseeds? 00\d\b|(?<![\w.,#:/\\-])(?<!\d )(?<!\d\u2009)(?<!\d\u202f)00[0-4](?![\w:/.,-]?\d)(?!\w)"),
    "the private formula notes": re.compile(r"REFERENCE\.md|\bREFERENCE §|\bREFERENCE\b(?= writes)"),
}

# ``[Key]`` or ``[Key, p. 5]``: a capitalised word in brackets, not a Markdown link
# (``[Text](url)``, ``[Text][id]``, ``[id]: url``) and not a subscript (``Mapping[str]``).
CITATION = re.compile(r"(?<![\w\]`\[])\[(?!(?:True|False|None)\b)([A-Z][a-z][A-Za-z]*)(, [^\]\n]+)?\](?![(\[:])")


def _bibliography_keys() -> set[str]:
    return set(re.findall(r"\*\*\[([A-Za-z]+)\]\*\*", BIBLIOGRAPHY.read_text(encoding="utf-8")))


def _python_strings(path: Path) -> list[tuple[int, str]]:
    """Every string literal of a module (docstrings included), with its line."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            out.append((node.lineno, node.value))
    return out


def _python_comments(path: Path) -> list[tuple[int, str]]:
    """Every comment of a module, with its line."""
    tokens = tokenize.generate_tokens(io.StringIO(path.read_text(encoding="utf-8")).readline)
    return [(tok.start[0], tok.string) for tok in tokens if tok.type == tokenize.COMMENT]


def _script_files() -> list[Path]:
    files = [path for folder in SCRIPTS for path in folder.glob("*.py")]
    return sorted([*files, *EXAMPLES.rglob("*.py")])


def _example_text_files() -> list[Path]:
    return sorted(p for p in EXAMPLES.rglob("*") if p.is_file() and p.suffix.lower() in EXAMPLE_TEXT_SUFFIXES)


def _texts() -> list[tuple[str, int, str]]:
    texts = []
    for path in sorted(SRC.rglob("*.py")):
        rel = str(path.relative_to(ROOT))
        texts += [(rel, line, s) for line, s in _python_strings(path)]
    for path in _script_files():
        rel = str(path.relative_to(ROOT))
        texts += [(rel, line, s) for line, s in [*_python_strings(path), *_python_comments(path)]]
    for path in _example_text_files():
        for line, s in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            texts.append((str(path.relative_to(ROOT)), line, s))
    for path in sorted([*DOCS.rglob("*.md"), ROOT / "README.md"]):
        if path.is_file():
            for line, s in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                texts.append((str(path.relative_to(ROOT)), line, s))
    return texts


TEXTS = _texts()


@pytest.mark.parametrize("what", sorted(FORBIDDEN))
def test_no_internal_numbering(what: str) -> None:
    pattern = FORBIDDEN[what]
    hits = []
    for where, line, text in TEXTS:
        for match in pattern.finditer(text):
            hits.append(f"{where}:{line}: {match.group(0)!r} in {text.strip()[:100]!r}")
    assert not hits, f"{len(hits)} texts name {what} (cite a bibliography key instead):\n" + "\n".join(hits)


def test_scripts_and_examples_are_checked() -> None:
    """The benchmarks, tools, example scripts and example programs are among the texts checked."""
    where = {w for w, _, _ in TEXTS}
    for expected in ("bench/plan.py", "tools/kernels.py", "examples/mobile_parking.py",
                     "examples/programs/pack.pdl", "examples/programs/al_demo.al",
                     "examples/scenes/narrow_passage.yaml"):
        if (ROOT / expected).is_file():
            assert expected in where, expected
    comments = {(w, t) for w, _, t in TEXTS if t.startswith("#")}
    assert any(w.startswith(("bench/", "examples/")) for w, _ in comments), "comments of scripts are not checked"


def test_bibliography_defines_keys() -> None:
    assert {"Rocco", "Chowdhury", "ZhaChen", "Niku"} <= _bibliography_keys()


def test_every_citation_key_is_in_the_bibliography() -> None:
    keys = _bibliography_keys()
    unknown = []
    for where, line, text in TEXTS:
        for match in CITATION.finditer(text):
            if match.group(2) is None and match.group(1) not in keys:
                # A bare capitalised word in brackets is a citation only if it looks like one.
                continue
            if match.group(1) not in keys:
                unknown.append(f"{where}:{line}: {match.group(0)}")
    assert not unknown, "citations with keys missing from docs/bibliography.md:\n" + "\n".join(unknown)


def test_bare_keys_cite_defined_works() -> None:
    """``[Rocco]`` alone is fine; ``[Rocco]`` must still be a defined key where it is one."""
    keys = _bibliography_keys()
    for where, line, text in TEXTS:
        for match in CITATION.finditer(text):
            if match.group(2) is None and match.group(1).lower() in {k.lower() for k in keys}:
                assert match.group(1) in keys, f"{where}:{line}: {match.group(0)} (key spelled differently)"


def test_patterns_catch_what_they_should() -> None:
    bad = ["issue 16", "(issue 13)", "000 pp. 63–82", "004 §5.5", "seed 002 §3.3.1",
           "002's planar arm", "REFERENCE.md", "REFERENCE §4", "see 001 (question 3)"]
    good = ["0.001 s", "20,001 points", "10 000-point", "00:01", "#000", "1_000", "[Rocco, pp. 63–82]",
            "[Niku, §5.5]", "random seed", "the seed converged", "2.000 s", "20_001"]
    for text in bad:
        assert any(p.search(text) for p in FORBIDDEN.values()), text
    for text in good:
        assert not any(p.search(text) for p in FORBIDDEN.values()), text
    assert CITATION.search("[ZhaChen, §3.3.1, eq. 11]").group(1) == "ZhaChen"
    assert CITATION.search("see [JointSamples](formats/samples.md)") is None
    assert CITATION.search("Mapping[Str, int]") is None
    assert CITATION.search(">>> [False, True]") is None
