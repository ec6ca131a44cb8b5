"""Package facades whose names load on first use (PEP 562): one rule for every facade.

A facade lists each public name with the submodule that defines it; the submodule is
imported when the name is first read, then the value is kept in the package's namespace.
This is a start-up-cost measure — ``import motionstack`` and ``import motionstack.io`` cost
nothing until a name is used — never a way around an import cycle.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from importlib import import_module
from typing import Any

__all__ = ["lazy_exports"]


def lazy_exports(package: str, namespace: dict[str, Any],
                 table: Mapping[str, str]) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """The ``__getattr__`` and ``__dir__`` of ``package`` for the names of ``table``.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    namespace : dict
        Its ``globals()``: a loaded name is stored there, so it is looked up only once.
    table : mapping of str to str
        Public name → the submodule (relative to ``package``) that defines it. A name that
        is its own submodule and defines no such attribute (``"references": "references"``)
        is the submodule itself: a public namespace of the package.
    """

    def __getattr__(name: str) -> Any:
        if name in table:
            module = import_module(f".{table[name]}", package)
            value = module if table[name] == name and not hasattr(module, name) else getattr(module, name)
            namespace[name] = value
            return value
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__() -> list[str]:
        return sorted([*namespace, *table])

    return __getattr__, __dir__
