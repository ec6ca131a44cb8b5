"""Keep numba's on-disk kernel cache valid and warm: ``python tools/kernels.py [--force]``.

motionstack's hot loops are numba kernels compiled on first use and cached on disk
(``cache=True``, in ``__pycache__`` beside each source). numba keys a cached kernel on its
own source file only, so a kernel that calls a kernel of another file would keep the
callee's old code after an edit. This script keys the whole cache on one hash instead: the
content of every source file that uses numba, plus the versions of Python, numba, llvmlite
and numpy. When the hash changes (a fresh clone, an edit of a kernel, an upgrade), every
cached kernel is deleted and a workload of the commands a user runs first compiles them
again, once; when it has not changed, nothing happens (a file's date never matters).

``make install`` runs it, so the first ``make demo``, README snippet or test has no compile
pause. It runs the command line in-process and fails if a command of the workload fails.
"""

from __future__ import annotations

import argparse
import ast
import contextlib
import hashlib
import io
import platform
import sys
import time
import warnings
from importlib.metadata import version
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SRC = ROOT / "src" / "motionstack"
EXAMPLES = ROOT / "examples"

# The commands a newcomer runs first (the README's tour, the demo, the how-to pages): between
# them they reach every compiled kernel with the argument types the library passes.
WORKLOAD: list[list[str]] = [
    ["ptp", "--q0", "0,0,0,0,0,0", "--q1", "90,-45,30,120,10,-60", "--vmax", "150,150,180,300,300,400",
     "--amax", "500", "--jmax", "5000", "--deg", "--json"],
    ["ik", "--robot", "ur5", "--pose=-486.9,-109.15,431.859,-90,180,0", "--mm", "--deg", "--json"],
    ["ik", "--robot", "arm7", "--pose", "400,100,700,0,180,0", "--mm", "--deg", "--seed", "0,30,0,-60,0,60,0",
     "--json"],
    ["retime", "--robot", "ur5", "--waypoints", str(EXAMPLES / "waypoints_ur5.csv"), "--amax", "4", "--grid", "200",
     "--json"],
    ["retime", "--robot", "ur5", "--waypoints", str(EXAMPLES / "waypoints_ur5.csv"), "--torque-scale", "0.5",
     "--grid", "200", "--json"],
    ["plan", str(EXAMPLES / "scenes" / "narrow_passage.yaml"), "--seed", "1", "--json"],
    ["plan", str(EXAMPLES / "scenes" / "ur5_boxes.yaml"), "--seed", "1", "--json"],
    ["mobile", "plan", "--model", "car", "--from", "1,1,90,0", "--to", "4,4,-180,0", "--deg", "--vmax", "1",
     "--steering-rate", "1", "--json"],
    ["mobile", "track", "--model", "unicycle", "--reference", "ellipse", "--perturb", "offset=0.2,noise=0.01",
     "--seed", "1", "--duration", "5", "--json"],
    ["run", str(EXAMPLES / "programs" / "pack.pdl"), "--robot", "puma560",
     "--positions", str(EXAMPLES / "programs" / "pack_positions.yaml"),
     "--io", str(EXAMPLES / "programs" / "pack_io.yaml"), "--json"],
]


def _imported_modules(path: Path) -> set[Path]:
    """The package's own modules that ``path`` imports relatively (``from .x import y``)."""
    found: set[Path] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if not isinstance(node, ast.ImportFrom) or node.level == 0:
            continue
        base = path.parents[node.level - 1]
        stems = [node.module.split(".")] if node.module else [[a.name] for a in node.names]
        for parts in stems:
            target = base.joinpath(*parts)
            found.update(p for p in (target.with_suffix(".py"), target / "__init__.py") if p.is_file())
    return found


def api_workload() -> None:
    """What the command line does not reach: state-to-state, waypoint, online and batch timing,
    position and asymmetric limits, numeric IK called with a robot's own arrays."""
    import numpy as np

    from motionstack import JointLimits
    from motionstack.joint import (
        MotionState,
        OnlineGenerator,
        point_to_point,
        point_to_point_durations,
    )
    from motionstack.robot import load_robot

    dof = 7
    lim = JointLimits(velocity=[2.0] * dof, acceleration=[8.0] * dof, jerk=[60.0] * dof,
                      position_min=[-3.0] * dof, position_max=[3.0] * dof)
    rng = np.random.default_rng(0)
    q0, q1 = rng.uniform(-2, 2, (2, dof))
    v0, v1 = rng.uniform(-1, 1, (2, dof))
    a0, a1 = rng.uniform(-2, 2, (2, dof))
    for sync in ("phase", "time"):
        point_to_point(q0, q1, limits=lim, v0=v0, a0=a0, v1=v1, a1=a1, sync=sync).sample(np.linspace(0, 1, 11))
    point_to_point(q0, q1, limits=lim, waypoints=[(q0 + q1) / 2])
    point_to_point([2.5] * dof, [-2.0] * dof, limits=lim, v0=[1.9] * dof)  # a brake toward a position limit
    for n in (16, 2048):  # one core, then the all-core batch kernel
        Q0, Q1 = rng.uniform(-2, 2, (2, n, dof))
        V0, A0 = rng.uniform(-1, 1, (n, dof)), rng.uniform(-2, 2, (n, dof))
        point_to_point_durations(Q0, Q1, limits=lim)
        point_to_point_durations(Q0, Q1, limits=lim, v0=V0, a0=A0, v1=-V0, a1=-A0)
    two = JointLimits(velocity=[2.0, 2.0], acceleration=[5.0, 5.0], jerk=[50.0, 50.0],
                      position_min=[-1.0, -1.0], position_max=[0.06, 1.0])
    point_to_point([0.0, 0.0], [0.05, -0.5], limits=two, v0=[0.5, 0.0])  # a touch of a position limit
    skew = JointLimits(velocity_min=[-0.5, -2.0], velocity_max=[2.0, 2.0], acceleration_min=[-5.0, -5.0],
                       acceleration_max=[2.0, 5.0], jerk=[50.0, 50.0])
    point_to_point([1.0, -0.5], [0.0, 0.0], limits=skew)  # asymmetric limits
    for sync in ("time", "none"):
        otg = OnlineGenerator(dof, lim, period=0.001, sync=sync)
        state = MotionState(np.zeros(dof))
        for k in range(120):  # a fixed target, then one moving every cycle
            t = k * 1e-3
            target = MotionState(q1) if k < 60 else MotionState(0.3 * np.sin(t) * np.ones(dof),
                                                                0.3 * np.cos(t) * np.ones(dof),
                                                                -0.3 * np.sin(t) * np.ones(dof))
            state = otg.update(state, target).state
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # arm7's assumed limits
        arm7 = load_robot("arm7")
    arm7.ik_numeric(arm7.fk(arm7.home + 0.1), arm7.home)  # numeric IK from a robot's own arrays


def kernel_sources() -> list[Path]:
    """The files that define or call a numba kernel, and the package modules they import.

    numba freezes the module-level constants a kernel reads into its compiled code, so a
    constant imported from another module is part of the kernel's source too.
    """
    kernels = {p for p in SRC.rglob("*.py") if "numba" in p.read_text(encoding="utf-8")}
    return sorted(kernels.union(*(_imported_modules(p) for p in kernels)))


def cache_key() -> str:
    """sha256 of the kernel sources' content, this workload and the compiler stack's versions."""
    h = hashlib.sha256()
    for name in ("numba", "llvmlite", "numpy"):
        h.update(f"{name}={version(name)}\n".encode())
    h.update(f"python={platform.python_version()} {platform.machine()}\n".encode())
    h.update(Path(__file__).read_bytes())  # the workload: a new call warms what it reaches
    for path in kernel_sources():
        h.update(str(path.relative_to(SRC)).encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


def clear_cache() -> int:
    """Delete every cached kernel (index ``.nbi`` and data ``.nbc`` files); their count."""
    files = [p for pattern in ("*.nbi", "*.nbc") for p in SRC.rglob(pattern)]
    for p in files:
        p.unlink()
    return len(files)


def warm() -> None:
    """Run the workload in-process; raise SystemExit(1) naming the first command that fails."""
    from motionstack.cli import main  # the package under test: imported after the cache is cleared

    for argv in WORKLOAD:
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                main(argv)
                code = 0
            except SystemExit as exc:
                code = exc.code or 0
        if code != 0:
            sys.exit(f"kernels: `motionstack {' '.join(argv)}` failed (exit {code}): {err.getvalue().strip()}")
    api_workload()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stamp", type=Path, default=ROOT / ".venv" / ".kernels.sha256",
                    help="where the hash of the cached kernels' sources is kept")
    ap.add_argument("--force", action="store_true", help="clear and rebuild even if the hash is unchanged")
    args = ap.parse_args()
    key = cache_key()
    if not args.force and args.stamp.is_file() and args.stamp.read_text().strip() == key:
        return
    removed = clear_cache()
    print(f"compiling kernels, once (about a minute; {removed} stale cache files removed)", flush=True)
    t0 = time.perf_counter()
    args.stamp.unlink(missing_ok=True)
    warm()
    args.stamp.parent.mkdir(parents=True, exist_ok=True)
    args.stamp.write_text(key + "\n")
    print(f"kernels compiled and cached in {time.perf_counter() - t0:.0f} s", flush=True)


if __name__ == "__main__":
    main()
