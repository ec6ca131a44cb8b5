"""The top-level command group: commands listed from the registry, each imported when used.

``motionstack --help`` reads :data:`~.registry.COMMANDS` only; ``motionstack CMD …`` imports
the one module that defines ``CMD``. A command, once built, is kept for the process (a
batch runs many command lines in one process).
"""

from __future__ import annotations

import importlib
from collections.abc import Iterator
from contextlib import contextmanager
from difflib import get_close_matches
from typing import Any

import typer
import typer.core
import typer.main

from .registry import COMMANDS, CommandEntry, entry

__all__ = ["HelpFlagGroup", "LazyGroup", "load_command"]

_built: dict[str, Any] = {}  # command name -> its click command, once imported


def load_command(item: CommandEntry) -> Any:
    """The click command of ``item``, built from its module's Typer (imported on first use)."""
    if item.name not in _built:
        owner = getattr(importlib.import_module(item.module), item.attribute)
        command = typer.main.get_command(owner)
        if not item.group:
            command = command.commands[item.name] if isinstance(command, typer.core.TyperGroup) else command
        command.name = item.name
        _built[item.name] = command
    return _built[item.name]


class HelpFlagGroup(typer.core.TyperGroup):
    """A group whose own ``--help``, when not given, is ``False`` rather than ``None``.

    Typer coerces a ``None`` flag through pydantic on the way to a subcommand, and importing
    pydantic for that alone costs ``motionstack CMD --help`` about 0.1 s.
    """

    def get_help_option(self, ctx: Any) -> Any:
        option = super().get_help_option(ctx)
        if option is not None and option.default is None:
            option.default = False
        return option


class LazyGroup(HelpFlagGroup):
    """A :class:`typer.core.TyperGroup` whose commands come from the registry, imported on demand."""

    _listing = False  # True while the help is written: commands are then the registry's stubs

    def list_commands(self, ctx: Any) -> list[str]:
        return [*(e.name for e in COMMANDS), *(n for n in self.commands if entry(n) is None)]

    def get_command(self, ctx: Any, cmd_name: str) -> Any:
        if cmd_name in self.commands:
            return self.commands[cmd_name]
        item = entry(cmd_name)
        if item is None:
            return None
        if self._listing and item.name not in _built:
            return typer.core.TyperCommand(name=item.name, help=item.help, callback=None)
        return load_command(item)

    @contextmanager
    def _listed(self) -> Iterator[None]:
        """While the help is written, unbuilt commands are the registry's stubs."""
        self._listing = True
        try:
            yield
        finally:
            self._listing = False

    def format_help(self, ctx: Any, formatter: Any) -> None:
        with self._listed():
            super().format_help(ctx, formatter)

    def format_commands(self, ctx: Any, formatter: Any) -> None:
        with self._listed():
            super().format_commands(ctx, formatter)

    def resolve_command(self, ctx: Any, args: list[str]) -> Any:
        try:
            return self._click_resolve_command(ctx, args)
        except typer.TyperException as exc:  # a usage error: "Did you mean …?" from the registry's names
            matches = get_close_matches(args[0], self.list_commands(ctx)) if args else []
            if self.suggest_commands and matches and isinstance(getattr(exc, "message", None), str):
                exc.message = f"{exc.message.rstrip('.')}. Did you mean {', '.join(map(repr, matches))}?"
            raise
