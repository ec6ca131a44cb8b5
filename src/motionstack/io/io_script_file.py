"""The simulated-I/O file (YAML): scripted digital inputs ``$DIN[n]`` for off-line runs.

The form is described in :mod:`motionstack.program.simulated_io`::

    inputs:
      1: [{at: 0.4, value: ON}]        # $DIN[1] turns ON 0.4 s after the start
      2: {reads: [OFF, ON, OFF]}       # successive reads of $DIN[2] return these values
"""

from __future__ import annotations

import os
from collections.abc import Mapping

from ..program import SimulatedIO
from .yaml_loader import read_yaml_file

__all__ = ["load_io_script"]


def load_io_script(path: str | os.PathLike[str]) -> SimulatedIO:
    """Read an I/O file into a fresh :class:`~motionstack.program.SimulatedIO`.

    Parameters
    ----------
    path : path-like
        The YAML file.

    Returns
    -------
    SimulatedIO
        Inputs scripted as the file says; unlisted inputs read OFF.

    Raises
    ------
    InvalidInput
        The file is missing, a directory or not YAML, or an input is malformed (the
        message names the input and the field).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "io.yaml"
    >>> _ = f.write_text("inputs:\\n  1: [{at: 0.4, value: ON}]\\n")
    >>> io = load_io_script(f)
    >>> io.read(1, 0.3), io.read(1, 0.5)
    (False, True)
    """
    doc = read_yaml_file(path, "I/O file")
    data = doc.data
    inputs = data.get("inputs") if isinstance(data, Mapping) else None
    if isinstance(inputs, Mapping):  # locate an error at the input it is about
        for key, spec in inputs.items():
            doc.located(("inputs", key), lambda k=key, s=spec: SimulatedIO.from_dict(
                {"inputs": {k: s}}, origin=doc.origin))
    return doc.located((), lambda: SimulatedIO.from_dict(data, origin=doc.origin))
