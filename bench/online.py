"""Benchmark: the online generator's cost per control cycle, beside Ruckig's ``update`` in the same run.

7 DOF, 1 ms period, v = 2, a = 5, j = 50 rad/s… per joint. Two runs, each timed per cycle
for us (``OnlineGenerator.update``) and Ruckig (``Ruckig(dof, period).update``):

* moving target — a sinusoid (position, velocity, acceleration) that changes every cycle,
  so both plan every cycle; synchronised (``time``) and unsynchronised (``none``);
  the largest state difference between the two generators along the run;
* fixed target — one plan, then every cycle only advances along it.

Run: ``.venv/bin/python bench/online.py [--cycles N]``.
"""

from __future__ import annotations

import argparse
import time
from types import ModuleType

import numpy as np

from motionstack import JointLimits
from motionstack.joint import MotionState, OnlineGenerator

DOF = 7
PERIOD = 1e-3
V, A, J = 2.0, 5.0, 50.0
AMP = np.linspace(0.2, 0.5, DOF)  # rad
OMEGA = np.linspace(1.0, 2.0, DOF)  # rad/s


def moving_target(t: float) -> MotionState:
    s, c = np.sin(OMEGA * t), np.cos(OMEGA * t)
    return MotionState(0.3 + AMP * s, AMP * OMEGA * c, -AMP * OMEGA**2 * s)


def fixed_target(_t: float) -> MotionState:
    return MotionState(np.linspace(-1.0, 1.5, DOF))


def ours(cycles: int, target, sync: str) -> tuple[np.ndarray, float, OnlineGenerator]:
    otg = OnlineGenerator(DOF, JointLimits(velocity=[V] * DOF, acceleration=[A] * DOF, jerk=[J] * DOF),
                          period=PERIOD, sync=sync)
    state = MotionState(np.zeros(DOF))
    out = np.empty((cycles, 3, DOF))
    goals = [target(k * PERIOD) for k in range(cycles)]
    each = np.empty(cycles)
    for k in range(cycles):
        t0 = time.perf_counter()
        state = otg.update(state, goals[k]).state
        each[k] = time.perf_counter() - t0
        out[k] = state.position, state.velocity, state.acceleration
    return out, each, otg


def theirs(ruckig: ModuleType, cycles: int, target, sync: str) -> tuple[np.ndarray, float]:
    gen = ruckig.Ruckig(DOF, PERIOD)
    inp, res = ruckig.InputParameter(DOF), ruckig.OutputParameter(DOF)
    inp.current_position, inp.current_velocity, inp.current_acceleration = [0.0] * DOF, [0.0] * DOF, [0.0] * DOF
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [V] * DOF, [A] * DOF, [J] * DOF
    if sync == "none":
        inp.synchronization = ruckig.Synchronization.No
    goals = [target(k * PERIOD) for k in range(cycles)]
    lists = [(g.position.tolist(), g.velocity.tolist(), g.acceleration.tolist()) for g in goals]
    out = np.empty((cycles, 3, DOF))
    elapsed = 0.0
    for k in range(cycles):
        inp.target_position, inp.target_velocity, inp.target_acceleration = lists[k]
        t0 = time.perf_counter()
        gen.update(inp, res)
        res.pass_to_input(inp)
        elapsed += time.perf_counter() - t0
        out[k] = res.new_position, res.new_velocity, res.new_acceleration
    return out, elapsed / cycles


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cycles", type=int, default=2000)
    args = parser.parse_args()
    try:
        import ruckig
    except ImportError:  # the peer is a test dependency
        ruckig = None
    ours(5, moving_target, "time")  # compile / load the kernels
    ours(5, moving_target, "none")
    print(f"{DOF}-DOF online generation, period {PERIOD * 1e3:g} ms, {args.cycles} cycles per run")
    print(f"{'run':<28}{'ours µs/cycle':>14}{'(median)':>9}{'Ruckig µs/cycle':>17}{'ratio':>8}{'max |Δp| rad':>14}"
          f"{'max |Δv| rad/s':>16}{'max |Δa| rad/s²':>17}  plans")
    for name, target, sync in (("moving target, sync time", moving_target, "time"),
                               ("moving target, sync none", moving_target, "none"),
                               ("fixed target, sync time", fixed_target, "time")):
        x, each, otg = ours(args.cycles, target, sync)
        cost = float(np.mean(each))
        line = f"{name:<28}{cost * 1e6:>14.1f}{np.median(each) * 1e6:>9.1f}"
        if ruckig is not None:
            y, ref = theirs(ruckig, args.cycles, target, sync)
            d = np.max(np.abs(x - y), axis=(0, 2))
            line += f"{ref * 1e6:>17.1f}{cost / ref:>8.0f}×{d[0]:>13.2e}{d[1]:>16.2e}{d[2]:>17.2e}"
        else:
            line += f"{'(no ruckig)':>17}"
        print(f"{line}  {otg.replans} ({otg.fallbacks} unsynchronised)")
    err = np.abs(x[-1, 0] - fixed_target(0.0).position).max()
    print(f"fixed target reached to {err:.1e} rad")


if __name__ == "__main__":
    main()
