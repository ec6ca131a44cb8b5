"""The example programs in examples/programs: they interpret, and every pose they visit is
comfortably reachable by the puma560 model (within the joint limits, wrist away from its
singularity), including the straight and circular segments between them."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from motionstack.io import load_io_script, load_positions, load_program
from motionstack.program import (
    AwayTarget,
    CycleStart,
    JointDelta,
    JointTarget,
    Move,
    NearTarget,
    PoseTarget,
    RelativeTarget,
    RotateTarget,
    SetOutput,
    SimulatedIO,
    interpret,
)
from motionstack.robot import load_robot
from motionstack.spatial import axis_angle_to_matrix, make_pose

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "programs"
MIN_WRIST_DEG = 20.0      # |q5| above this: away from the PUMA wrist singularity
MIN_CONDITION = 0.03      # Jacobian condition index σmin/σmax (the cell's poses are ≥ 0.045)
CASES = [  # program, positions, I/O, cycles, expected instruction count
    ("pack.pdl", "pack_positions.yaml", "pack_io.yaml", 3, 24),
    ("palletize.pdl", "palletize_positions.yaml", "palletize_io.yaml", 4, 48),
    ("weld.pdl", "weld_positions.yaml", None, 1, 14),
    ("al_demo.al", "al_demo_positions.yaml", None, 1, 11),
]


@pytest.fixture(scope="module")
def puma():
    return load_robot("puma560")


def instructions(program, positions, io, cycles, robot):
    return list(interpret(load_program(EXAMPLES / program),
                          positions=load_positions(EXAMPLES / positions, joint_types=robot.joint_types),
                          io=load_io_script(EXAMPLES / io) if io else SimulatedIO(), cycles=cycles,
                          joint_types=robot.joint_types))


def trans(d):
    return make_pose(np.eye(3), d)


def check_pose(robot, T, config, where):
    sols = robot.ik(T, config=config)
    assert len(sols) > 0, f"{where}: {sols.reason}"
    s = sols[0]
    assert abs(np.degrees(s.q[4])) > MIN_WRIST_DEG, f"{where}: wrist q5 = {np.degrees(s.q[4]):.1f}°"
    assert s.condition_index > MIN_CONDITION, f"{where}: condition index {s.condition_index:.3f}"
    return s.q


def segment(T0, T1, n=11):
    for s in np.linspace(0.0, 1.0, n):
        T = T0.copy()
        T[:3, 3] = T0[:3, 3] + s * (T1[:3, 3] - T0[:3, 3])
        yield T


@pytest.mark.parametrize(("program", "positions", "io", "cycles", "count"), CASES, ids=[c[0] for c in CASES])
def test_example_poses_and_segments_are_reachable(puma, program, positions, io, cycles, count):
    out = instructions(program, positions, io, cycles, puma)
    assert len(out) == count
    assert isinstance(out[0], CycleStart)
    q = None
    T = None
    config = None
    for ins in out:
        if not isinstance(ins, Move):
            continue
        where = f"{program} line {ins.source.line}"
        t = ins.target
        if isinstance(t, PoseTarget):
            goal, config = t.T, t.config
        elif isinstance(t, JointTarget):
            goal, config = puma.fk(t.q), str(puma.configuration(t.q))
        elif isinstance(t, NearTarget):
            base = t.target.T if isinstance(t.target, PoseTarget) else puma.fk(t.target.q)
            goal = base @ trans([0, 0, -t.distance])
        elif isinstance(t, AwayTarget):
            goal = T @ trans([0, 0, -t.distance])
        elif isinstance(t, RelativeTarget):
            goal = T @ trans(t.offset) if t.frame == "tool" else trans(t.offset) @ T
        elif isinstance(t, RotateTarget):
            goal = T.copy()
            goal[:3, :3] = T[:3, :3] @ axis_angle_to_matrix(t.axis / np.linalg.norm(t.axis), t.angle)
        elif isinstance(t, JointDelta):
            goal = puma.fk(q + t.dq)
        else:  # pragma: no cover - the examples use no other target
            raise AssertionError(type(t))
        for v in ins.vias:
            check_pose(puma, v.T if isinstance(v, PoseTarget) else puma.fk(v.q), config, where + " (via)")
        if ins.kind in ("linear", "circular") and T is not None:
            points = [T, *(v.T for v in ins.vias if isinstance(v, PoseTarget)), goal]
            for a, b in zip(points[:-1], points[1:], strict=True):
                assert np.linalg.norm(b[:3, 3] - a[:3, 3]) < 0.3, f"{where}: Cartesian segment too long"
                for Ts in segment(a, b):
                    check_pose(puma, Ts, config, where + " (segment)")
        q = check_pose(puma, goal, config, where)
        T = goal


def test_palletize_fills_the_pallet_and_signals_it(puma):
    out = instructions("palletize.pdl", "palletize_positions.yaml", "palletize_io.yaml", 5, puma)
    slots = [tuple(np.round(i.target.T[:3, 3] * 1e3).astype(int)) for i in out
             if isinstance(i, Move) and isinstance(i.target, PoseTarget) and i.target.name == "slot"]
    assert slots == [(650, 50, 300), (730, 50, 300), (650, 130, 300), (730, 130, 300), (650, 50, 300)]
    assert [i.value for i in out if isinstance(i, SetOutput)] == [False, False, False, True, False]
    flies = [i for i in out if isinstance(i, Move) and i.fly]
    assert flies and all(i.advance for i in flies)


def test_weld_uses_lin_spd_and_overrides(puma):
    out = instructions("weld.pdl", "weld_positions.yaml", None, 1, puma)
    moves = [i for i in out if isinstance(i, Move)]
    assert (moves[0].speed_override, moves[0].acc_override, moves[0].dec_override) == (0.5, 0.8, 0.8)
    seam, arc = moves[3], moves[4]
    assert (seam.kind, seam.cartesian["linear_velocity"]) == ("linear", 0.05)
    assert (arc.kind, arc.cartesian["linear_velocity"], arc.vias[0].name) == ("circular", 0.05, "arc_mid")
