"""Getting pyplot without a display, and writing a figure atomically."""

from __future__ import annotations

import os
from typing import Any

from ..errors import InvalidInput
from ..io import atomic_path

__all__ = ["check_figure_path", "pyplot", "save_figure"]


def pyplot() -> Any:
    """``matplotlib.pyplot`` on the Agg backend (imported here, never at module import)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def check_figure_path(path: str | os.PathLike[str]) -> str:
    """The figure format for ``path`` (from its suffix; PNG without one), checked before any work.

    Raises
    ------
    InvalidInput
        The path is empty or a directory, its folder does not exist, or matplotlib cannot
        write that format (the message lists the formats it can).
    """
    text = os.fspath(path)
    if not text:
        raise InvalidInput("the figure path is empty — give a file name such as motion.png")
    if os.path.isdir(text):
        raise InvalidInput(f"cannot write the figure {text!r}: it is a directory — give a file name such as motion.png")
    folder = os.path.dirname(text) or "."
    if not os.path.isdir(folder):
        raise InvalidInput(f"cannot write the figure {text!r}: folder {folder!r} does not exist")
    name = os.path.basename(text)
    fmt = name.rsplit(".", 1)[-1].lower() if "." in name else "png"
    from matplotlib.backend_bases import FigureCanvasBase  # matplotlib stays out of CLI start-up

    supported = FigureCanvasBase.get_supported_filetypes()
    if fmt not in supported:
        raise InvalidInput(f"cannot write a figure as {fmt!r} ({text!r}) — use one of: {', '.join(sorted(supported))}")
    return fmt


def save_figure(fig: Any, path: str | os.PathLike[str], *, dpi: int = 110) -> None:
    """Write ``fig`` to ``path`` atomically (format from the suffix, PNG without one) and close it."""
    fmt = check_figure_path(path)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format=fmt, dpi=dpi)
    pyplot().close(fig)
