"""Interpretation: every statement form → the right instruction, in SI, with its source line."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from program_samples import DECLS, POSITIONS, line_of, pose_mm_deg, program_text, run

from motionstack.errors import InvalidInput
from motionstack.io import load_io_script, load_positions, load_program
from motionstack.program import (
    AwayTarget,
    CycleStart,
    Delay,
    Hand,
    JointDelta,
    JointTarget,
    Move,
    NearTarget,
    PartialTarget,
    PoseTarget,
    RelativeTarget,
    RotateTarget,
    SetFrame,
    SetOutput,
    SimulatedIO,
    WaitFor,
    interpret,
    parse,
)

ATOL_M = 1e-12     # m: exact unit conversions
ATOL_RAD = 1e-12   # rad
EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "programs"


def one(body: str, decls: str = DECLS, **kw):
    out = run(body, decls, **kw)
    assert len(out) == 1, out
    return out[0]


# ---- MOVE and its destinations ---------------------------------------------------------------


def test_move_to_a_taught_position_carries_the_si_pose_and_the_source():
    text = program_text("  MOVE TO feeder")
    (start, move) = list(interpret(parse(text, language="pdl2", filename="t.pdl"), positions=POSITIONS))
    assert isinstance(start, CycleStart) and start.index == 0
    assert isinstance(move, Move) and move.kind == "joint" and not move.fly and not move.advance
    assert isinstance(move.target, PoseTarget) and move.target.name == "feeder"
    np.testing.assert_allclose(move.target.T, pose_mm_deg(450, -150, 350, 0, 180, 0), atol=ATOL_M)
    assert move.target.T[2, 2] == pytest.approx(-1.0)  # B = 180°: tool pointing down
    assert (move.source.line, move.source.column, move.source.text, move.source.filename) == (
        line_of(text, "MOVE TO feeder"), 3, "MOVE TO feeder", "t.pdl")
    assert (move.speed_override, move.acc_override, move.dec_override, move.cartesian.get("linear_velocity")) == (1.0, 1.0, 1.0, None)


def test_pos_literal_is_mm_and_zyz_degrees_with_its_configuration():
    move = one("  MOVE LINEAR TO POS(450, -150, 350, 30, 150, -60, 'S E W')")
    assert move.kind == "linear" and move.target.config == "S E W" and move.target.name is None
    np.testing.assert_allclose(move.target.T[:3, 3], [0.45, -0.15, 0.35], atol=ATOL_M)
    a, b, c = np.radians([30, 150, -60])

    def rz(t):
        return np.array([[np.cos(t), -np.sin(t), 0], [np.sin(t), np.cos(t), 0], [0, 0, 1]])

    def ry(t):
        return np.array([[np.cos(t), 0, np.sin(t)], [0, 1, 0], [-np.sin(t), 0, np.cos(t)]])

    np.testing.assert_allclose(move.target.T[:3, :3], rz(a) @ ry(b) @ rz(c), atol=1e-12)
    assert one("  MOVE TO POS(1, 2, 3, 0, 0, 0)").target.config is None
    assert one("  MOVE TO POS(1, 2, 3, 0, 0, 0, '')").target.config is None


def test_joint_literal_and_jointpos_entries_are_degrees():
    move = one("  MOVE TO JNTP(0, 90, -90, 0, 45, 180)")
    assert isinstance(move.target, JointTarget)
    np.testing.assert_allclose(move.target.q, [0, math.pi / 2, -math.pi / 2, 0, math.pi / 4, math.pi], atol=ATOL_RAD)
    home = one("  MOVE TO home").target
    np.testing.assert_allclose(home.q, np.radians([0, 20, -160, 0, -40, 0]), atol=ATOL_RAD)
    assert home.name == "home"


def test_prismatic_joints_are_millimetres_with_joint_types():
    types = ("revolute", "revolute", "prismatic", "revolute")
    move = one("  MOVE TO JNTP(90, 0, 150, 0)", "", joint_types=types)
    np.testing.assert_allclose(move.target.q, [math.pi / 2, 0, 0.15, 0], atol=ATOL_M)
    delta = one("  MOVE BY {0, 0, -50, 10}", "", joint_types=types)
    np.testing.assert_allclose(delta.target.dq, [0, 0, -0.05, math.radians(10)], atol=ATOL_M)


def test_circular_and_joint_via_points():
    circ = one("  MOVE CIRCULAR TO table VIA feeder")
    assert circ.kind == "circular" and [v.name for v in circ.vias] == ["feeder"]
    assert circ.target.name == "table" and circ.target.config == "S E W"
    joint = one("  MOVE TO table VIA home")
    assert joint.kind == "joint" and isinstance(joint.vias[0], JointTarget)


def test_with_overrides_are_fractions_and_lin_spd_is_m_per_s():
    move = one("  MOVE LINEAR TO feeder WITH $PROG_SPD_OVR=50, $PROG_ACC_OVR=80, $PROG_DEC_OVR=25, $LIN_SPD=0.6")
    assert (move.speed_override, move.acc_override, move.dec_override, move.cartesian.get("linear_velocity")) == (0.5, 0.8, 0.25, 0.6)


@pytest.mark.parametrize(
    ("statement", "kind", "check"),
    [
        ("MOVE NEAR feeder BY 250.0", NearTarget,
         lambda t: t.distance == pytest.approx(0.25) and t.target.name == "feeder"),
        ("MOVE AWAY 250", AwayTarget, lambda t: t.distance == pytest.approx(0.25)),
        ("MOVE RELATIVE VEC(100, 0, 100) IN TOOL", RelativeTarget,
         lambda t: np.allclose(t.offset, [0.1, 0, 0.1], atol=ATOL_M) and t.frame == "tool"),
        ("MOVE RELATIVE VEC(0, -20, 0) IN BASE", RelativeTarget, lambda t: t.frame == "base"),
        ("MOVE ABOUT VEC(0, 100, 0) BY 90 IN TOOL", RotateTarget,
         lambda t: np.allclose(t.axis, [0, 0.1, 0]) and t.angle == pytest.approx(math.pi / 2) and t.frame == "tool"),
        ("MOVE BY {10, -20, 30, 0, 0, 5}", JointDelta,
         lambda t: np.allclose(t.dq, np.radians([10, -20, 30, 0, 0, 5]), atol=ATOL_RAD)),
        ("MOVE FOR 100 TO table", PartialTarget, lambda t: t.distance == pytest.approx(0.1) and t.target.name == "table"),
        ("MOVE FOR -40 TO home", PartialTarget,
         lambda t: t.distance == pytest.approx(-0.04) and isinstance(t.target, JointTarget)),
        ("MOVE NEAR home BY 50", NearTarget, lambda t: isinstance(t.target, JointTarget)),
    ],
)
def test_relative_destinations_stay_symbolic_in_si(statement, kind, check):
    move = one(f"  {statement}")
    assert isinstance(move.target, kind)
    assert check(move.target), move.target
    assert move.kind == "joint" and move.source.text == statement


def test_movefly_advance_and_arm():
    fly, plain, arm = run("  MOVEFLY TO feeder ADVANCE\n  MOVEFLY LINEAR TO table\n  MOVE ARM[1] TO home ADVANCE")
    assert (fly.fly, fly.advance) == (True, True)
    assert (plain.fly, plain.advance, plain.kind) == (True, False, "linear")
    assert (arm.fly, arm.advance) == (False, True)


# ---- the other statements --------------------------------------------------------------------


def test_hand_wait_delay_output_and_frames():
    text = ("  OPEN HAND 1\n  CLOSE HAND 2\n  WAIT FOR $DIN[3] = OFF\n  WAIT FOR $DIN[1]\n  DELAY 250\n"
            "  $DOUT[4] := ON\n  $BASE := POS(100, 0, 0, 90, 0, 0)\n  $TOOL := POS(0, 0, 120, 0, 0, 0)")
    out = run(text, wait_timeout=5.0)
    assert [type(i) for i in out] == [Hand, Hand, WaitFor, WaitFor, Delay, SetOutput, SetFrame, SetFrame]
    assert (out[0].hand, out[0].action, out[1].hand, out[1].action) == (1, "open", 2, "close")
    assert (out[2].input, out[2].value, out[2].timeout) == (3, False, 5.0)
    assert (out[3].input, out[3].value) == (1, True)
    assert out[4].seconds == pytest.approx(0.25)
    assert (out[5].output, out[5].value) == (4, True)
    assert out[6].frame == "base" and np.allclose(out[6].T, pose_mm_deg(100, 0, 0, 90, 0, 0))
    assert out[7].frame == "tool" and np.allclose(out[7].T[:3, 3], [0, 0, 0.12])
    assert [i.source.line for i in out] == list(range(6, 14))


@pytest.mark.parametrize(
    ("expr", "ms"),
    [
        ("2 * 3 + 4", 10), ("2 * (3 + 4)", 14), ("10 - 2 - 3", 5), ("-(2 - 5)", 3), ("+7", 7),
        ("12 / 4 / 3", 1.0), ("1 / 4", 0.25), ("7 DIV 2", 3), ("10 + (-7 DIV 2)", 7), ("7 MOD 3", 1),
        ("10 + (-7 MOD 3)", 9), ("1.5e2", 150), ("2.5 * 2", 5), ("3 + 0.5", 3.5),
    ],
)
def test_integer_and_real_arithmetic(expr, ms):
    assert one(f"  DELAY {expr}").seconds == pytest.approx(ms * 1e-3, abs=1e-15)


@pytest.mark.parametrize(
    ("cond", "taken"),
    [
        ("1 < 2 AND NOT (2 <= 1)", True), ("TRUE OR FALSE AND FALSE", True), ("NOT TRUE = FALSE", True),
        ("ON <> OFF", True), ("3 = 3.0", True), ("2 >= 3", False), ("2.5 > 2", True), ("1 <> 1", False),
        ("(1 + 1 = 2) = TRUE", True), ("NOT (TRUE AND FALSE) AND 4 MOD 2 = 0", True),
    ],
)
def test_conditions_choose_the_branch(cond, taken):
    (hand,) = run(f"  IF {cond} THEN\n    OPEN HAND 1\n  ELSE\n    CLOSE HAND 1\n  ENDIF")
    assert hand.action == ("open" if taken else "close")
    assert hand.source.line == (7 if taken else 9)


def test_variables_assignments_and_initial_values():
    decls = ("  n : INTEGER (3)\n  r : REAL\n  ok : BOOLEAN (TRUE)\n  v : VECTOR (VEC(0, 0, 50))\n"
             "  p : POSITION\n  j : JOINTPOS\n")
    body = ("  r := n          -- INTEGER into REAL\n  r := r / 2\n  n := n * 10 + 1\n  DELAY n\n  DELAY r\n"
            "  p := POS(500, 0, 400, 0, 180, 0, 'W')\n  MOVE LINEAR TO p\n  j := JNTP(1, 2, 3, 4, 5, 6)\n"
            "  MOVE TO j\n  MOVE RELATIVE v IN TOOL\n  ok := NOT ok\n  IF ok THEN\n    DELAY 1\n  ENDIF")
    d1, d2, m1, m2, m3 = run(body, decls)
    assert d1.seconds == pytest.approx(0.031) and d2.seconds == pytest.approx(0.0015)
    assert m1.target.name == "p" and m1.target.config == "W"
    np.testing.assert_allclose(m1.target.T[:3, 3], [0.5, 0, 0.4], atol=ATOL_M)
    assert m2.target.name == "j" and np.allclose(m2.target.q, np.radians([1, 2, 3, 4, 5, 6]))
    np.testing.assert_allclose(m3.target.offset, [0, 0, 0.05], atol=ATOL_M)


def test_names_ignore_case_in_programs_and_position_files():
    (move,) = run("  MOVE TO FEEDER\n", "  Feeder : POSITION\n")
    assert move.target.name == "Feeder"
    np.testing.assert_allclose(move.target.T, POSITIONS["feeder"].T)


def test_a_taught_value_replaces_the_declared_initial_value():
    (m1, m2) = run("  MOVE TO feeder\n  MOVE TO spot", "  feeder : POSITION (POS(1, 2, 3, 0, 0, 0))\n"
                   "  spot : POSITION (POS(1, 2, 3, 0, 0, 0))\n")
    np.testing.assert_allclose(m1.target.T, POSITIONS["feeder"].T)
    np.testing.assert_allclose(m2.target.T[:3, 3], [1e-3, 2e-3, 3e-3], atol=ATOL_M)


def test_outputs_read_back_and_variables_persist_across_cycles():
    body = "  n := n + 1\n  DELAY n\n  IF $DOUT[1] THEN\n    CLOSE HAND 1\n  ENDIF\n  $DOUT[1] := ON"
    out = run(body, "  n : INTEGER (0)\n", cycles=3, cycle=True)
    kinds = [type(i).__name__ for i in out]
    assert kinds == ["CycleStart", "Delay", "SetOutput", "CycleStart", "Delay", "Hand", "SetOutput",
                     "CycleStart", "Delay", "Hand", "SetOutput"]
    assert [i.index for i in out if isinstance(i, CycleStart)] == [0, 1, 2]
    assert [round(i.seconds * 1e3) for i in out if isinstance(i, Delay)] == [1, 2, 3]
    assert out[0].source.line == 4  # BEGIN CYCLE


def test_a_program_without_cycle_runs_once():
    out = list(interpret(parse(program_text("  DELAY 1"), language="pdl2"), positions=POSITIONS, cycles=5))
    assert [type(i).__name__ for i in out] == ["CycleStart", "Delay"]


def test_inputs_are_read_when_the_statement_is_reached():
    """The generator reads $DIN at clock() only after the previous instruction was executed."""
    io = SimulatedIO.from_dict({"inputs": {1: [{"at": 1.0, "value": True}]}})
    now = [0.0]
    text = program_text("  MOVE TO home\n  IF $DIN[1] = ON THEN\n    OPEN HAND 1\n  ELSE\n    CLOSE HAND 1\n  ENDIF")
    gen = interpret(parse(text, language="pdl2"), positions=POSITIONS, io=io, clock=lambda: now[0])
    assert isinstance(next(gen), CycleStart)
    assert isinstance(next(gen), Move)
    assert io.log == ()          # nothing read yet: the move has not been executed
    now[0] = 2.5                 # the executor ran the move; the program time moved on
    hand = next(gen)
    assert hand.action == "open"
    assert [(e.kind, e.channel, e.t, e.value) for e in io.log] == [("read", 1, 2.5, True)]
    assert list(gen) == []


# ---- the lecture's pack program --------------------------------------------------------------


def pack_destinations(io_file: str, cycles: int) -> list[str]:
    prog = load_program(EXAMPLES / "pack.pdl")
    positions = load_positions(EXAMPLES / "pack_positions.yaml")
    io = load_io_script(EXAMPLES / io_file)
    out = list(interpret(prog, positions=positions, io=io, cycles=cycles, clock=lambda: 1.0))
    return [i.target.name for i in out if isinstance(i, Move) and i.target.name not in ("home", "feeder")]


def test_pack_takes_the_table_branch_when_din2_is_off():
    """REFERENCE §7: IF $DIN[2] = OFF THEN MOVE TO table ELSE MOVE TO discard ENDIF."""
    assert pack_destinations("pack_io_table.yaml", 3) == ["table", "table", "table"]


def test_pack_takes_the_discard_branch_when_din2_is_on():
    assert pack_destinations("pack_io_discard.yaml", 2) == ["discard", "discard"]


def test_pack_follows_the_successive_reads_of_din2():
    assert pack_destinations("pack_io.yaml", 3) == ["table", "discard", "table"]


def test_pack_instruction_stream_matches_the_program():
    prog = load_program(EXAMPLES / "pack.pdl")
    out = list(interpret(prog, positions=load_positions(EXAMPLES / "pack_positions.yaml"),
                         io=load_io_script(EXAMPLES / "pack_io_table.yaml"), cycles=1))
    summary = [(type(i).__name__, i.source.line) for i in out]
    assert summary == [("CycleStart", 7), ("Move", 8), ("Hand", 9), ("WaitFor", 10), ("Move", 12), ("Hand", 13),
                       ("Move", 16), ("Hand", 20)]
    assert out[3].input == 1 and out[3].value is True


# ---- AL --------------------------------------------------------------------------------------


def al(text: str, **kw) -> list[Move]:
    out = list(interpret(parse(text, language="al", filename="demo.al"), positions=POSITIONS, **kw))
    assert isinstance(out[0], CycleStart)
    return out[1:]


def test_al_durations_total_and_first_segment():
    """Craig §5.7: `with duration` is the whole motion; `where duration` the segment to the via."""
    m1, m2, m3, m4, m5 = al(
        "move ARM to C;\n"
        "move ARM to C linearly with duration = 3*seconds;\n"
        "move ARM to C via B, A, D;\n"
        "move ARM to C via B with duration = 6*seconds;\n"
        "move ARM to C via B where duration = 3*seconds;\n")
    assert (m1.kind, m1.duration, m1.first_duration, m1.vias) == ("joint", None, None, ())
    assert (m2.kind, m2.duration) == ("linear", 3.0)
    assert [v.name for v in m3.vias] == ["B", "A", "D"] and isinstance(m3.vias[2], JointTarget)
    assert (m4.duration, m4.first_duration) == (6.0, None)
    assert (m5.duration, m5.first_duration) == (None, 3.0)
    np.testing.assert_allclose(m1.target.T, POSITIONS["C"].T)
    assert [m.source.line for m in (m1, m2, m3, m4, m5)] == [1, 2, 3, 4, 5]
    assert m5.source.filename == "demo.al"


@pytest.mark.parametrize(
    ("expr", "seconds"),
    [("3*seconds", 3.0), ("(1 + 0.5)*seconds", 1.5), ("1500*msec", 1.5), ("2*sec + 250*msec", 2.25),
     ("seconds*4/2", 2.0), ("-(-2)*second", 2.0)],
)
def test_al_duration_expressions(expr, seconds):
    (m,) = al(f"move ARM to C with duration = {expr};")
    assert m.duration == pytest.approx(seconds)


def test_al_with_and_where_together():
    (m,) = al("move ARM to C via B with duration = 6*seconds where duration = 2*seconds;")
    assert (m.duration, m.first_duration) == (6.0, 2.0)


def test_bad_arguments_are_invalid_input():
    prog = parse(program_text("  DELAY 1"), language="pdl2")
    with pytest.raises(InvalidInput, match="`cycles` must be an integer ≥ 1"):
        interpret(prog, cycles=0)
    with pytest.raises(InvalidInput, match="parsed Program"):
        interpret("PROGRAM p")
    with pytest.raises(InvalidInput, match=r"`positions\['x'\]`"):
        interpret(prog, positions={"x": 1})
    with pytest.raises(InvalidInput, match="`joint_types\\[0\\]`"):
        interpret(prog, joint_types=("rotary",))
    with pytest.raises(InvalidInput, match="`wait_timeout`"):
        interpret(prog, wait_timeout=0)
    with pytest.raises(InvalidInput, match="`clock\\(\\)` must return"):
        list(interpret(parse(program_text("  IF $DIN[1] THEN\n  ENDIF"), language="pdl2"), positions=POSITIONS,
                       clock=lambda: float("nan")))


def test_positions_from_a_file_are_read_by_io_not_by_the_interpreter(tmp_path):
    f = tmp_path / "p.yaml"
    f.write_text("feeder: {pos: [450, -150, 350, 0, 180, 0]}\n", encoding="utf-8")
    (m,) = run("  MOVE TO feeder", "  feeder : POSITION\n", positions=load_positions(f))
    np.testing.assert_allclose(m.target.T, POSITIONS["feeder"].T)
    with pytest.raises(InvalidInput, match="read the file with motionstack.io.load_positions"):
        run("  MOVE TO feeder", "  feeder : POSITION\n", positions=f)
