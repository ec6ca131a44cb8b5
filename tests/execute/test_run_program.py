"""Robot programs end to end: parse → interpret → execute → verify → controller (issue 6)."""

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from motionstack import ProgramError
from motionstack.cli import app, main
from motionstack.execute import ExecutionSettings, run_program, run_program_file, sample_timeline
from motionstack.program import JointTarget, PoseTarget
from motionstack.robot import load_robot

PROGRAMS = Path(__file__).resolve().parents[2] / "examples" / "programs"
PUMA = load_robot("puma560")
NO_SIM = ExecutionSettings(simulate=False)
QA = np.array([0.0, -0.5, 0.3, 0.0, 0.8, 0.0])
QB = np.array([0.5, -0.3, 0.2, 0.2, 0.9, 0.1])
QC = np.array([0.9, -0.2, 0.1, 0.3, 1.0, 0.2])
FRAMES = {"A": PoseTarget(PUMA.fk(QA), name="A"), "B": PoseTarget(PUMA.fk(QB), name="B"),
          "C": PoseTarget(PUMA.fk(QC), name="C"), "home": JointTarget(QA, name="home")}


def pack(io_file, cycles=1, settings=NO_SIM):
    return run_program_file(PUMA, PROGRAMS / "pack.pdl", positions=PROGRAMS / "pack_positions.yaml",
                            io=PROGRAMS / io_file, cycles=cycles, settings=settings, start="first")


def moves_to(result, name):
    return [e for e in result.events if e.kind == "move_start" and e.detail.get("target") == name]


def state_at(result, t):
    s = sample_timeline(result.samples.q[0], result.segments, np.array([t])).samples
    return s.q[0], s.qd[0]


@pytest.mark.parametrize(("io_file", "taken", "skipped"), [("pack_io_table.yaml", "table", "discard"),
                                                           ("pack_io_discard.yaml", "discard", "table")])
def test_pack_takes_the_branch_the_io_file_selects(io_file, taken, skipped):
    res = pack(io_file)
    assert len(moves_to(res, taken)) == 1 and not moves_to(res, skipped)
    waits = [e for e in res.events if e.kind == "wait"]
    assert waits and waits[0].t + waits[0].detail["seconds"] == pytest.approx(0.4)  # $DIN[1] ON at 0.4 s
    hands = [e.detail["action"] for e in res.events if e.kind == "hand"]
    assert hands == ["open", "close", "open"]


def test_pack_three_cycles_both_branches_with_controller():
    res = pack("pack_io.yaml", cycles=3, settings=ExecutionSettings())
    assert len(res.cycle_times) == 3 and sum(res.cycle_times) == pytest.approx(res.duration)
    assert [len(moves_to(res, n)) for n in ("table", "discard")] == [2, 1]
    assert res.peak_fraction("velocity") <= 1 + 1e-9 and res.peak_fraction("acceleration") <= 1 + 1e-9
    assert 0 < res.peak_fraction("torque") <= 1
    assert res.tracking_error["max"] < 5e-3
    s = res.samples
    assert np.all(np.diff(s.t)[:-1] == pytest.approx(1e-3)) and np.diff(s.t)[-1] <= 1e-3 + 1e-12
    # every non-fly motion ends at its target, at rest
    for e in res.events:
        if e.kind == "move_end" and e.t > 0:
            _, qd = state_at(res, e.t)
            assert np.max(np.abs(qd)) < 1e-9


def test_movefly_shortens_the_cycle_and_keeps_moving_at_the_fly_point(tmp_path):
    body = "  MOVE TO a\n  {move} TO b\n  MOVE TO c\n"
    results = {}
    for move in ("MOVE", "MOVEFLY"):
        prog = tmp_path / f"{move.lower()}.pdl"
        prog.write_text("PROGRAM t\nVAR\n  a, b, c : JOINTPOS\nBEGIN\n" + body.format(move=move) + "END t\n")
        results[move] = run_program_file(PUMA, prog, positions={"a": JointTarget(QA), "b": JointTarget(QB),
                                                                "c": JointTarget(QC)}, settings=NO_SIM, start="first")
    assert results["MOVEFLY"].duration < results["MOVE"].duration - 0.05
    fly = next(e for e in results["MOVEFLY"].events if e.kind == "fly")
    _, qd = state_at(results["MOVEFLY"], fly.t)
    assert np.max(np.abs(qd)) > 0.05
    assert fly.line == 6
    np.testing.assert_allclose(results["MOVEFLY"].samples.q[-1], QC, atol=1e-9)


def test_with_speed_override_lengthens_joint_moves(tmp_path):
    durations = []
    for ovr in ("", " WITH $PROG_SPD_OVR = 50"):
        prog = tmp_path / "ovr.pdl"
        prog.write_text(f"PROGRAM t\nVAR\n  a, c : JOINTPOS\nBEGIN\n  MOVE TO a\n  MOVE TO c{ovr}\nEND t\n")
        far = QA + np.array([2.0, 0, 0, 0, 0, 0])
        res = run_program_file(PUMA, prog, positions={"a": JointTarget(QA), "c": JointTarget(far)}, settings=NO_SIM, start="first")
        durations.append(res.segments[-1].duration)
    v, a = PUMA.limits.velocity[0], PUMA.limits.acceleration[0]
    j = a * NO_SIM.jerk_factor
    assert durations[0] == pytest.approx(2.0 / v + v / a + a / j, rel=1e-9)
    assert durations[1] == pytest.approx(2.0 / (v / 2) + (v / 2) / a + a / j, rel=1e-9)


def test_al_duration_rules():
    """004 §5.7: total 6 s split between the segments; `where` fixes the first at 3 s."""
    total = run_program(PUMA, "move ARM to A;\nmove ARM to C via B with duration = 6*seconds;\n",
                        positions=FRAMES, language="al", settings=NO_SIM, start="first")
    assert total.segments[-1].duration == pytest.approx(6.0)
    first = run_program(PUMA, "move ARM to A;\nmove ARM to C via B where duration = 3*seconds;\n",
                        positions=FRAMES, language="al", settings=NO_SIM, start="first")
    seg = first.segments[-1]
    q, _ = state_at(first, seg.t0 + 3.0)
    np.testing.assert_allclose(PUMA.fk(q), FRAMES["B"].T, atol=1e-6)
    linear = run_program(PUMA, "move ARM to A;\nmove ARM to C linearly with duration = 3*seconds;\n",
                         positions=FRAMES, language="al", settings=NO_SIM, start="first")
    assert linear.segments[-1].duration == pytest.approx(3.0, abs=0.011)
    assert linear.segments[-1].kind == "linear"


def test_every_example_program_runs():
    for prog in sorted(PROGRAMS.glob("*.pdl")) + sorted(PROGRAMS.glob("*.al")):
        positions = next((p for p in (PROGRAMS / f"{prog.stem}_positions.yaml",) if p.is_file()), None)
        io = PROGRAMS / f"{prog.stem}_io.yaml"
        res = run_program_file(PUMA, prog, positions=positions, io=io if io.is_file() else None, settings=NO_SIM, start="first")
        assert res.duration > 0 and res.peak_fraction("velocity") <= 1 + 1e-9, prog.name


def test_run_errors_carry_the_program_line(tmp_path):
    prog = tmp_path / "bad.pdl"
    prog.write_text("PROGRAM t\nVAR\n  a : JOINTPOS\n  far : POSITION\nBEGIN\n  MOVE TO a\n  MOVE TO far\nEND t\n")
    far = PUMA.fk(QA)
    far[:3, 3] = [3.0, 0.0, 0.0]
    with pytest.raises(ProgramError) as info:
        run_program_file(PUMA, prog, positions={"a": JointTarget(QA), "far": PoseTarget(far)}, settings=NO_SIM, start="first")
    assert info.value.location.line == 7 and "unreachable" in str(info.value)
    prog.write_text("PROGRAM t\nVAR\n  a, b : POSITION\nBEGIN\n  MOVE TO a\n  MOVE TO b\nEND t\n")
    with pytest.raises(ProgramError) as info:
        run_program_file(PUMA, prog, positions={"a": PoseTarget(PUMA.fk(QA)), "b": PoseTarget(PUMA.fk(QB), config="S E W")},
                         settings=NO_SIM, start="first")
    assert info.value.location.line == 6 and "configuration" in str(info.value)


def test_cli_run_json_and_outputs(tmp_path):
    out, ev, fig = tmp_path / "s.csv", tmp_path / "e.jsonl", tmp_path / "f.png"
    r = CliRunner().invoke(app, ["run", str(PROGRAMS / "pack.pdl"), "--start", "first", "--io", str(PROGRAMS / "pack_io.yaml"),
                                 "--cycles", "2", "--json", "--out", str(out), "--events", str(ev), "--plot", str(fig)])
    assert r.exit_code == 0, r.output
    payload = json.loads(r.stdout)
    assert set(payload) == {"binding", "cycle_times", "duration", "events", "peak_fractions", "tracking_error",
                            "warnings"}
    assert len(payload["cycle_times"]) == 2 and set(payload["peak_fractions"]) == {"velocity", "acceleration", "torque"}
    kinds = {e["kind"] for e in payload["events"]}
    assert {"move_start", "move_end", "hand", "wait"} <= kinds
    assert all({"t", "line", "kind"} <= set(e) for e in payload["events"])
    lines = ev.read_text().splitlines()
    assert len(lines) == len(payload["events"])
    rows = np.loadtxt(out, delimiter=",", skiprows=1)
    assert rows.shape[1] == 1 + 4 * 6 and rows[-1, 0] == pytest.approx(payload["duration"], abs=1e-9)
    assert fig.stat().st_size > 10_000


def test_cli_run_failure_writes_nothing(tmp_path, capsys):
    prog = tmp_path / "syntax.pdl"
    prog.write_text("PROGRAM t\nBEGIN\n  MOVE TO TO a\nEND t\n")
    out = tmp_path / "s.csv"
    with pytest.raises(SystemExit) as info:
        main(["run", str(prog), "--out", str(out), "--events", str(tmp_path / "e.jsonl")])
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "line 3" in err and "column" in err
    assert list(tmp_path.iterdir()) == [prog]


def test_cartesian_movefly_blends_in_the_plane_of_the_two_lines(tmp_path):
    """MOVEFLY LINEAR → LINEAR: the two straight motions superpose in Cartesian space."""
    T0 = PUMA.fk(QB)
    a = T0[:3, 3]
    b = a + [0.12, 0.0, 0.0]
    c = b + [0.0, 0.12, 0.0]
    frames = {"a": PoseTarget(T0), "b": PoseTarget(_moved(T0, b)), "c": PoseTarget(_moved(T0, c))}
    results = {}
    for move in ("MOVE", "MOVEFLY"):
        prog = tmp_path / f"{move}.pdl"
        prog.write_text("PROGRAM t\nVAR\n  a, b, c : POSITION\nBEGIN\n  MOVE TO a\n"
                        f"  {move} LINEAR TO b\n  MOVE LINEAR TO c\nEND t\n")
        results[move] = run_program_file(PUMA, prog, positions=frames, settings=NO_SIM, start="first")
    fly = results["MOVEFLY"]
    assert fly.duration < results["MOVE"].duration - 0.05
    ev = next(e for e in fly.events if e.kind == "fly")
    q, qd = state_at(fly, ev.t)
    assert np.max(np.abs(qd)) > 1e-3
    p = PUMA.fk(fly.samples.q)[:, :3, 3]
    assert np.max(np.abs(p[:, 2] - a[2])) < 1e-4  # the whole motion stays in the plane z = const
    corner_gap = np.min(np.linalg.norm(p - b, axis=1))
    assert 1e-3 < corner_gap < 0.06  # passes near, not through, the fly point
    np.testing.assert_allclose(p[-1], c, atol=1e-6)


def _moved(T, p):
    out = T.copy()
    out[:3, 3] = p
    return out
