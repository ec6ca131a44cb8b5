"""The Typer application: commands come from :mod:`.registry` through :class:`.lazy_group.LazyGroup`."""

from __future__ import annotations

from typing import Annotated, Any

import typer

from .lazy_group import HelpFlagGroup, LazyGroup

__all__ = ["app", "commands"]

app = typer.Typer(
    name="motionstack",
    cls=LazyGroup,
    help="Robot motion planning: time-optimal, limit-respecting trajectories.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def commands(**options: Any) -> typer.Typer:
    """The Typer a command module defines its commands on (listed in :data:`.registry.COMMANDS`)."""
    return typer.Typer(add_completion=False, pretty_exceptions_enable=False, **{"cls": HelpFlagGroup, **options})


def _show_version(value: bool) -> None:
    if value:
        import motionstack  # the package itself (its attributes load on first use)

        typer.echo(f"motionstack {motionstack.__version__}")
        raise typer.Exit()


@app.callback()
def _top(
    version: Annotated[bool, typer.Option("--version", callback=_show_version, is_eager=True,
                                          help="Show the version and exit.")] = False,
) -> None:
    pass
