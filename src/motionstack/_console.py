"""The ``motionstack`` console script: Ctrl-C while the command line loads exits quietly.

Importing the command line (typer, rich) takes a tenth of a second — a command's own
modules load when it runs; a Ctrl-C in that window is one line on stderr and exit code
130, like a Ctrl-C during a command.
"""

from __future__ import annotations

import sys


def main() -> None:
    """Load the command line and run it on ``sys.argv``."""
    try:
        from .cli import main as cli_main  # deferred: start-up cost is what this guards
    except KeyboardInterrupt:
        print("motionstack: interrupted", file=sys.stderr)
        sys.exit(130)
    cli_main()
