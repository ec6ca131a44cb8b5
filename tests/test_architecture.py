"""The package layering of ARCHITECTURE.md, checked on the source: no import climbs.

Every ``import`` and ``from … import`` of every module — at the top or inside a function
(a lazy import that hides a cycle is still a climb) — is resolved to a motionstack package
and checked against the table below. The base modules (``errors``, ``validation``,
``trajectory``, ``budget``, ``quoting``, ``lazy_exports``) may be imported from anywhere.
"""

import ast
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


@pytest.mark.parametrize("facade", ["motionstack", "motionstack.io"])
def test_lazy_facades_export_what_their_table_names(facade):
    import importlib

    module = importlib.import_module(facade)
    eager = {name for name in module.__all__ if name in vars(module) and name not in module._EXPORTS}
    assert set(module.__all__) == set(module._EXPORTS) | eager  # eager: bound by the facade itself
    for name in module._EXPORTS:
        value = getattr(module, name)
        assert getattr(value, "__name__", name) == name
