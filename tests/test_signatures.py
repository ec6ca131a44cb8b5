"""The public API's vocabulary, checked on every public signature (docs: guide/conventions.md).

Beside the layering test: every function, class and public method named in a module's
``__all__`` (the CLI excepted: its options are the user's words) keeps one vocabulary:

- ``period`` (s) for every time step — no ``rate``, ``dt``, ``micro``, ``*_dt``; a
  frequency is named ``*_hz`` or ``frequency``;
- boundary states spelled ``q0, q1, v0, v1, a0, a1`` (and ``sd0, sd1`` for the path speed)
  — never ``v_start``, ``qd0``, ``sd_end``;
- synchronisation is ``sync`` and its choices a ``Literal``;
- the robot is the first argument of every robot-bound call, and keyword-only where it
  is optional;
- options (parameters with a default) are keyword-only;
- Cartesian limits travel as one ``CartesianLimits``, never as loose floats.
"""

from __future__ import annotations

import importlib
import inspect
import re
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "motionstack"

# modules whose signatures are the user's words rather than the library's
SKIP_PACKAGES = {"cli"}

TIME_STEP_WORDS = {"rate", "dt", "micro", "timestep", "time_step", "step_size", "sample_time"}
TIME_STEP_PATTERN = re.compile(r".*(_dt|_rate)$")
BOUNDARY_WORDS = {
    "v_start", "v_end", "a_start", "a_end", "q_start", "q_end", "qd0", "qd1", "qdd0", "qdd1",
    "qd_start", "qd_end", "sd_start", "sd_end", "velocity_start", "velocity_end",
    "start_velocity", "end_velocity", "initial_velocity", "final_velocity",
}
SYNC_WORDS = {"synchronization", "synchronisation", "synchronize", "synchronise"}
# data arguments that may be omitted (not options): (callable, parameter) -> why
OMITTABLE_DATA = {
    ("motionstack.spatial.pose.make_pose", "R"): "a pose's rotation; omitted: the identity",
    ("motionstack.spatial.pose.make_pose", "p"): "a pose's position; omitted: the origin",
    ("motionstack.spatial.rotation.rotation_angle", "R_b"): "the second rotation; omitted: the identity",
    ("motionstack.io.yaml_loader.YamlDocument.where", "path"): "the key path in the document; omitted: its root",
    ("motionstack.io.yaml_loader.YamlDocument.error", "path"): "the key path in the document; omitted: its root",
}
LOOSE_CARTESIAN = {"linear_speed", "linear_velocity", "linear_acceleration", "linear_jerk",
                   "angular_speed", "angular_velocity", "angular_acceleration", "angular_jerk"}


def _module_names() -> list[str]:
    names = []
    for path in sorted(SRC.rglob("*.py")):
        rel = path.relative_to(SRC.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts.pop()
        if any(p.startswith("_") for p in parts[1:]) or (len(parts) > 1 and parts[1] in SKIP_PACKAGES):
            continue
        names.append(".".join(parts))
    return names


def _public_callables() -> list[tuple[str, object]]:
    """(qualified name, callable) for every function, class and public method a module exports."""
    seen: set[int] = set()
    found = []
    for modname in _module_names():
        module = importlib.import_module(modname)
        for name in getattr(module, "__all__", ()):
            obj = getattr(module, name, None)
            if obj is None or id(obj) in seen or getattr(obj, "__module__", modname) != modname:
                continue
            seen.add(id(obj))
            if inspect.isfunction(obj):
                found.append((f"{modname}.{name}", obj))
            elif inspect.isclass(obj):
                found.append((f"{modname}.{name}", obj))
                for attr, member in vars(obj).items():
                    if attr.startswith("_"):
                        continue
                    func = member.__func__ if isinstance(member, (classmethod, staticmethod)) else member
                    if inspect.isfunction(func):
                        found.append((f"{modname}.{name}.{attr}", func))
    return found


CALLABLES = _public_callables()


def _parameters(obj: object) -> list[inspect.Parameter]:
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        return []
    params = list(sig.parameters.values())
    if params and params[0].name in {"self", "cls"}:
        params = params[1:]
    return [p for p in params if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]


def _is_samples_or_result(obj: object) -> bool:
    """Sample containers and results hold channels and figures, not options: their fields are data."""
    return inspect.isclass(obj) and (obj.__name__.endswith(("Samples", "Result", "Report")) or
                                     obj.__name__ in {"CartesianLimits"})


def _problems(qualname: str, obj: object) -> list[str]:
    out = []
    params = _parameters(obj)
    for i, p in enumerate(params):
        n = p.name
        if n in TIME_STEP_WORDS or TIME_STEP_PATTERN.match(n):
            out.append(f"`{n}`: a time step is `period` (s), a frequency `*_hz`")
        if n in BOUNDARY_WORDS:
            out.append(f"`{n}`: boundary states are `q0, q1, v0, v1, a0, a1` (`sd0, sd1` for path speed)")
        if n in SYNC_WORDS:
            out.append(f"`{n}`: synchronisation is `sync`")
        if n == "robot":
            if p.default is p.empty and i != 0:
                out.append("`robot` must be the first argument")
            if p.default is not p.empty and p.kind is not p.KEYWORD_ONLY:
                out.append("an optional `robot` must be keyword-only")
        if n in LOOSE_CARTESIAN and not _is_samples_or_result(obj):
            out.append(f"`{n}`: Cartesian limits travel as one `CartesianLimits`")
        if (p.default is not p.empty and p.kind is p.POSITIONAL_OR_KEYWORD and not inspect.isclass(obj)
                and (qualname, n) not in OMITTABLE_DATA):
            out.append(f"`{n}` has a default, so it is an option: make it keyword-only (after `*`)")
        if n == "sync" and p.annotation in (str, "str", p.empty):
            out.append("`sync` must be annotated with the Literal of its choices")
    return out


@pytest.mark.parametrize("qualname,obj", CALLABLES, ids=[q for q, _ in CALLABLES])
def test_public_signature_keeps_the_vocabulary(qualname, obj):
    problems = _problems(qualname, obj)
    assert not problems, f"{qualname}: " + "; ".join(problems)


def test_the_signature_test_sees_the_api():
    names = {q for q, _ in CALLABLES}
    assert "motionstack.joint.point_to_point_motion.point_to_point" in names
    assert len(CALLABLES) > 300
