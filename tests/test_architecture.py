"""The package layering of ARCHITECTURE.md, checked on the source: no import climbs.

Every ``import`` and ``from … import`` of every module — at the top or inside a function
(a lazy import that hides a cycle is still a climb) — is resolved to a motionstack package
and checked against the table below. The base modules (``errors``, ``validation``,
``trajectory``, ``budget``, ``quoting``, ``lazy_exports``) may be imported from anywhere.
"""

import ast
import inspect
import typing
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "motionstack"
BASE = {"errors", "validation", "trajectory", "budget", "quoting", "lazy_exports"}   # importable from anywhere; import only each other
FACADE = {"__init__", "__main__", "_console"}     # top-level re-exports, `python -m motionstack`, the console script

# package -> packages it may import directly (ARCHITECTURE.md, "Packages"); closed transitively below
MAY_IMPORT: dict[str, set[str]] = {
    "spatial": set(),
    "limits": set(),
    "timing": {"spatial", "limits"},
    "joint": {"timing", "limits"},
    "robot": {"spatial", "limits"},
    "cartesian": {"spatial", "timing", "limits"},
    "dynamics": {"robot", "timing", "joint"},
    "plan": {"robot", "spatial", "dynamics"},
    "mobile": {"timing", "spatial", "dynamics"},
    "optimize": {"robot", "cartesian"},
    "program": {"spatial"},
    "io": {"spatial", "limits", "timing", "program", "plan"},  # readers build program targets, scripted I/O, trajectories, scenes
    "execute": {"spatial", "limits", "timing", "joint", "robot", "cartesian", "dynamics", "plan",
                "program", "io"},
    "viz": {"io"},
    "batch": {"execute", "plan", "dynamics", "io"},
    "cli": {"execute", "io", "viz", "batch", "mobile", "optimize"},  # the top: everything
}


def _closure() -> dict[str, set[str]]:
    out = {k: set(v) for k, v in MAY_IMPORT.items()}
    changed = True
    while changed:
        changed = False
        for v in out.values():
            extra = set().union(*(out.get(d, set()) for d in v)) - v
            if extra:
                v |= extra
                changed = True
    return out


ALLOWED = _closure()


def _package_of(module: Path) -> str:
    rel = module.relative_to(SRC)
    return rel.parts[0].removesuffix(".py") if len(rel.parts) > 1 else rel.stem


def _imported_packages(module: Path) -> list[tuple[int, str]]:
    """(line, top-level motionstack package) for every import in ``module``."""
    tree = ast.parse(module.read_text(encoding="utf-8"))
    rel_parts = module.relative_to(SRC).parts[:-1]           # the module's package path
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = list(rel_parts[: len(rel_parts) - (node.level - 1)])
                target = base + (node.module.split(".") if node.module else [])
                if not target:  # `from .. import x` at the top level
                    target = [alias.name for alias in node.names][:1]
            elif node.module and node.module.split(".")[0] == "motionstack":
                target = node.module.split(".")[1:] or [node.names[0].name]
            else:
                continue
            found.append((node.lineno, target[0]))
        elif isinstance(node, ast.Import):
            for alias in node.names:
                parts = alias.name.split(".")
                if parts[0] == "motionstack" and len(parts) > 1:
                    found.append((node.lineno, parts[1]))
    return found


MODULES = sorted(p for p in SRC.rglob("*.py"))


def test_every_package_is_in_the_table():
    packages = {p.name for p in SRC.iterdir() if p.is_dir() and (p / "__init__.py").exists()}
    assert packages <= set(MAY_IMPORT), f"add {packages - set(MAY_IMPORT)} to the layering table"


@pytest.mark.parametrize("module", MODULES, ids=lambda p: str(p.relative_to(SRC)))
def test_no_import_climbs(module):
    own = _package_of(module)
    if own in FACADE:
        return
    if own in BASE:
        allowed = set()
    else:
        allowed = ALLOWED[own] | {own}
    bad = [f"line {line}: imports `{pkg}`" for line, pkg in _imported_packages(module)
           if pkg not in BASE and pkg not in allowed and (own not in BASE or pkg != own)]
    assert not bad, f"{module.relative_to(SRC)} ({own}) may import only {sorted(allowed)}: " + "; ".join(bad)


def _targets(module: Path) -> list[tuple[int, list[str], list[str]]]:
    """(line, dotted motionstack target without the root, imported names) of every ``from`` import."""
    tree = ast.parse(module.read_text(encoding="utf-8"))
    rel_parts = module.relative_to(SRC).parts[:-1]
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = list(rel_parts[: len(rel_parts) - (node.level - 1)])
                target = base + (node.module.split(".") if node.module else [])
            elif node.module and node.module.split(".")[0] == "motionstack":
                target = node.module.split(".")[1:]
            else:
                continue
            out.append((node.lineno, target, [a.name for a in node.names]))
        elif isinstance(node, ast.Import):
            for alias in node.names:
                parts = alias.name.split(".")
                if parts[0] == "motionstack" and len(parts) > 2:
                    out.append((node.lineno, parts[1:], []))
    return out


def _public_names(package: str) -> set[str]:
    """The ``__all__`` of a package's facade, read from its source."""
    tree = ast.parse((SRC / package / "__init__.py").read_text(encoding="utf-8"))
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", "") == "__all__" for t in node.targets):
            return set(ast.literal_eval(node.value))
    return set()


PACKAGES = sorted(p.name for p in SRC.iterdir() if (p / "__init__.py").exists())


@pytest.mark.parametrize("module", MODULES, ids=lambda p: str(p.relative_to(SRC)))
def test_other_packages_are_used_through_their_public_names(module):
    """A module reaches another package only through that package's facade and its ``__all__``.

    ``from ..timing import minimum_duration``, never ``from ..timing.scaling import …`` nor a
    ``_private`` name: a package's modules are its own to rearrange.
    """
    own = _package_of(module)
    bad = []
    for line, target, names in _targets(module):
        if not target or target[0] == own or target[0] in BASE or target[0] not in PACKAGES:
            continue
        if len(target) > 1:
            bad.append(f"line {line}: imports the module `{'.'.join(target)}` (import from `{target[0]}`)")
            continue
        public = _public_names(target[0])
        hidden = [n for n in names if n not in public]
        if hidden:
            bad.append(f"line {line}: `{target[0]}` does not export {', '.join(hidden)}")
    assert not bad, f"{module.relative_to(SRC)}: " + "; ".join(bad)


@pytest.mark.parametrize("facade", ["motionstack", *(f"motionstack.{p}" for p in PACKAGES if p != "cli")])
def test_lazy_facades_export_what_their_table_names(facade):
    import importlib

    module = importlib.import_module(facade)
    eager = {name for name in module.__all__ if name in vars(module) and name not in module._EXPORTS}
    assert set(module.__all__) == set(module._EXPORTS) | eager  # eager: bound by the facade itself
    for name in module._EXPORTS:
        value = getattr(module, name)
        if typing.get_origin(value) is not None or inspect.ismodule(value):
            continue  # a type alias (``Literal[...]``) or a public namespace submodule
        assert getattr(value, "__name__", name) == name


@pytest.mark.parametrize("package", [p for p in PACKAGES if p != "cli"])
def test_no_lazily_exported_name_is_also_a_submodule(package):
    """Importing ``pkg.name`` binds the *module* as ``pkg.name``, hiding a lazily exported ``name``.

    So a package's submodules never share a name with what its facade loads lazily — unless
    the name is the submodule itself (a public namespace such as ``mobile.references``).
    """
    import importlib

    module = importlib.import_module(f"motionstack.{package}")
    table = getattr(module, "_EXPORTS", {})
    subs = {p.stem for p in (SRC / package).glob("*.py")} | {
        p.name for p in (SRC / package).iterdir() if (p / "__init__.py").exists()}
    clash = []
    for name, where in table.items():
        if name not in subs:
            continue
        sub = importlib.import_module(f"motionstack.{package}.{name}")
        if where != name or hasattr(sub, name):
            clash.append(name)
    assert not clash, f"motionstack.{package}: rename the submodules {clash} (their names are public names)"
