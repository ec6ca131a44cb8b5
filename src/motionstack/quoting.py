"""Quoting user values in messages: bounded, whatever the value's size.

A message never formats an unbounded value: a list of a million items or a 1 MB string
from a file is shown as at most :data:`QUOTE_LIMIT` characters.
"""

from __future__ import annotations

import reprlib

__all__ = ["QUOTE_LIMIT", "short_repr"]

#: Longest quotation of a user value in a message, characters.
QUOTE_LIMIT = 80

_REPR = reprlib.Repr()
_REPR.maxlevel = 3
_REPR.maxlist = _REPR.maxtuple = _REPR.maxset = _REPR.maxfrozenset = _REPR.maxdeque = 8
_REPR.maxdict = 4
_REPR.maxstring = QUOTE_LIMIT
_REPR.maxother = QUOTE_LIMIT
_REPR.maxlong = 40


def short_repr(value: object, *, limit: int = QUOTE_LIMIT) -> str:
    """``repr(value)`` on one line, cut to at most ``limit`` characters (``…`` marks a cut).

    Built with :mod:`reprlib`, so the cost is bounded too: a deeply nested or huge value
    is never expanded in full.

    Parameters
    ----------
    value : object
        Any value.
    limit : int
        Longest result, characters (≥ 4).

    Returns
    -------
    str

    Examples
    --------
    >>> short_repr("abc")
    "'abc'"
    >>> len(short_repr(["lol"] * 10**6)) <= 80
    True
    """
    text = " ".join(_REPR.repr(value).split())  # one line: an array's repr spans several
    return text if len(text) <= limit else text[: limit - 1] + "…"
