"""MkDocs hook: the command-line reference, generated from the Typer app at build time.

``docs/reference/cli.md`` holds the marker ``<!-- cli-reference -->``; this hook replaces
it with one section per command. Commands are found by asking each group for
``list_commands`` and then ``get_command`` -- the way ``motionstack --help`` finds them --
so commands that a lazily loading group imports on demand (and the ``mobile`` subgroup)
appear as well. Nothing here is hand-written: a new option shows up on the next build.
"""

from __future__ import annotations

import inspect
import re
from typing import Any

MARKER = "<!-- cli-reference -->"
PAGE = "reference/cli.md"


def _escape(text: str) -> str:
    """Brackets outside code spans escaped, so ``[default: 1]`` is not read as a link."""
    parts = re.split(r"(`[^`]*`)", text)
    for k in range(0, len(parts), 2):
        parts[k] = parts[k].replace("[", "\\[").replace("]", "\\]").replace("<", "&lt;")
    return "".join(parts)


def _cell(text: str) -> str:
    """A Markdown table cell: one line, brackets and pipes escaped."""
    return _escape(" ".join(text.split())).replace("|", "\\|")


def _help_text(command: Any) -> str:
    text = inspect.cleandoc(command.help or "")
    # Typer's "\b" (no-rewrap) markers and trailing backslash-escapes are help-screen devices.
    return _escape(text.replace("\b\n", "").replace("\b", ""))


def _params_table(command: Any, ctx: Any) -> list[str]:
    rows = []
    for param in command.get_params(ctx):
        if getattr(param, "hidden", False):
            continue
        record = param.get_help_record(ctx)
        if record is None:
            continue
        names, help_ = record
        kind = "argument" if type(param).__name__.endswith("Argument") else "option"
        rows.append(f"| `{' '.join(names.split())}` | {kind} | {_cell(help_)} |")
    if not rows:
        return []
    return ["| name | kind | meaning |", "|---|---|---|", *rows, ""]


def _walk(command: Any, ctx: Any, path: list[str], level: int, out: list[str]) -> None:
    name = " ".join(path)
    anchor = "cli-" + "-".join(path[1:]) if len(path) > 1 else "cli-motionstack"
    out.append(f"{'#' * level} `{name}` {{#{anchor}}}")
    out.append("")
    out.append("```text")
    out.append(command.get_usage(ctx).strip())
    out.append("```")
    out.append("")
    text = _help_text(command)
    if text:
        out.append(text)
        out.append("")
    out.extend(_params_table(command, ctx))
    if hasattr(command, "list_commands"):
        names = command.list_commands(ctx)
        subs = []
        for sub_name in names:
            sub = command.get_command(ctx, sub_name)
            if sub is None or getattr(sub, "hidden", False):
                continue
            subs.append((sub_name, sub))
        if subs:
            out.append("| command | summary |")
            out.append("|---|---|")
            for sub_name, sub in subs:
                link = "cli-" + "-".join([*path[1:], sub_name])
                # the help's first line whole (click's short help stops at the first ". ",
                # which cuts citations such as "[Rocco, pp. 63–82]")
                summary = (sub.short_help or (sub.help or "").strip().split("\n")[0]).strip()
                out.append(f"| [`{sub_name}`](#{link}) | {_cell(summary)} |")
            out.append("")
        for sub_name, sub in subs:
            sub_ctx = sub.context_class(sub, info_name=sub_name, parent=ctx)
            _walk(sub, sub_ctx, [*path, sub_name], min(level + 1, 4), out)


def render() -> str:
    import typer

    from motionstack.cli import app

    root = typer.main.get_command(app)
    ctx = root.context_class(root, info_name="motionstack")
    out: list[str] = []
    _walk(root, ctx, ["motionstack"], 2, out)
    return "\n".join(out)


def on_page_markdown(markdown: str, page: Any, config: Any, files: Any) -> str:
    if page.file.src_uri != PAGE or MARKER not in markdown:
        return markdown
    return markdown.replace(MARKER, render())


if __name__ == "__main__":  # preview: python docs/hooks/cli_reference.py
    print(render())
