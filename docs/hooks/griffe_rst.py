"""Griffe extension: the docstrings' reST-isms, rendered as Markdown for the API pages.

motionstack's docstrings are NumPy style with Sphinx roles (``:class:`~pkg.Name```) and
bare doctest blocks (``>>>`` lines in the description). mkdocstrings renders Markdown, so
this extension, loaded from ``mkdocs.yml``, rewrites each docstring before it is parsed:

* a role becomes an *optional* cross-reference: a link when the target is documented on
  the site, plain code otherwise (so a role naming a private helper costs no warning);
  ``~`` keeps only the last component of the name, as in Sphinx;
* a doctest block (``>>>`` / ``...`` lines and their output, up to a blank line) outside
  a fence becomes a ``pycon`` code block, so its output is not read as Markdown.

Only the text changes; no object, signature or member is touched.
"""

from __future__ import annotations

import html
import re
from typing import Any

import griffe

ROLE = re.compile(r":(?:py:)?(?:func|class|meth|mod|data|attr|exc|obj|const|type|term):`([^`]+)`")


def _identifier(obj: Any, target: str) -> str:
    """The full path of ``target`` as seen from ``obj`` (best effort: the module's names)."""
    if target.startswith("motionstack"):
        return target
    head = target.split(".", 1)[0]
    module = obj if obj.is_module else obj.module
    scopes = [module]
    if module.parent is not None:
        scopes.append(module.parent)
    for scope in scopes:
        try:
            if head in scope.members:
                return f"{scope.path}.{target}"
        except Exception:  # noqa: BLE001 - an unresolvable alias: leave the name as written
            pass
    return target


def _role(obj: Any, match: re.Match[str]) -> str:
    text = match.group(1).strip()
    explicit = re.fullmatch(r"(.*?)\s*<(.+)>", text)
    if explicit:
        title, target = explicit.group(1), explicit.group(2)
    else:
        target = text.lstrip("~")
        title = target.rsplit(".", 1)[-1] if text.startswith("~") else target
    target = target.lstrip("~").rstrip("()")
    ident = _identifier(obj, target)
    return (f'<autoref identifier="{html.escape(ident)}" optional>'
            f"<code>{html.escape(title)}</code></autoref>")


def _fence_doctests(text: str) -> str:
    lines = text.split("\n")
    out: list[str] = []
    in_fence = False
    i = 0
    while i < len(lines):
        line = lines[i]
        stripped = line.lstrip()
        if stripped.startswith(("```", "~~~")):
            in_fence = not in_fence
            out.append(line)
            i += 1
            continue
        if not in_fence and stripped.startswith(">>>"):
            indent = line[: len(line) - len(stripped)]
            block = []
            while i < len(lines) and lines[i].strip():
                block.append(lines[i])
                i += 1
            out += [f"{indent}```pycon", *block, f"{indent}```"]
            continue
        out.append(line)
        i += 1
    return "\n".join(out)


def _rewrite_code_aware(obj: Any, text: str) -> str:
    """Replace roles outside fenced code blocks."""
    parts = re.split(r"(^[ \t]*```.*?^[ \t]*```[ \t]*$)", text, flags=re.M | re.S)
    for k in range(0, len(parts), 2):
        parts[k] = ROLE.sub(lambda m: _role(obj, m), parts[k])
    return "".join(parts)


class ReSTisms(griffe.Extension):
    """Rewrite Sphinx roles and bare doctests in every docstring (see the module notes)."""

    def on_object(self, *, obj: Any, **kwargs: Any) -> None:
        if obj.is_alias or obj.docstring is None:
            return
        value = obj.docstring.value
        if ":`" not in value and ">>>" not in value:
            return
        obj.docstring.value = _rewrite_code_aware(obj, _fence_doctests(value))
