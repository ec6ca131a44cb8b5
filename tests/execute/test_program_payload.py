"""PDL2 ``$TOOL_MASS`` and ``$TOOL_CNTR``: picking a part changes the verified torques from the next motion on."""

from __future__ import annotations

import numpy as np
import pytest

from motionstack import InvalidInput, ProgramError
from motionstack.execute import ExecutionSettings, run_program
from motionstack.program import JointTarget
from motionstack.robot import load_robot

PUMA = load_robot("puma560")
QA = np.array([0.0, -0.5, 0.3, 0.0, 0.8, 0.0])
QB = np.array([0.5, -0.3, 0.2, 0.2, 0.9, 0.1])
POSITIONS = {"a": JointTarget(QA), "b": JointTarget(QB)}
SETTINGS = ExecutionSettings(simulate=False, dynamics="check")


def program(body: str) -> str:
    return f"PROGRAM t\nVAR\n  a, b : JOINTPOS\nBEGIN\n  MOVE TO a\n{body}  MOVE TO b\nEND t\n"


def run(body: str):
    return run_program(PUMA, program(body), positions=POSITIONS, settings=SETTINGS, start="first")


def test_a_tool_mass_raises_the_torques_of_the_next_motion():
    empty = run("")
    loaded = run("  $TOOL_MASS := 4.0\n  $TOOL_CNTR := VEC(0, 0, 100)\n")
    t_empty = empty.report.peak_values()["torque"]
    t_loaded = loaded.report.peak_values()["torque"]
    assert t_loaded[1] > t_empty[1] + 1.0        # the shoulder holds 4 kg: several N·m more
    events = [e.detail for e in loaded.events if "payload_kg" in e.detail]
    assert [d["payload_kg"] for d in events] == [4.0, 4.0]
    assert events[-1]["payload_com_m"] == pytest.approx([0.0, 0.0, 0.1])


def test_the_same_as_a_robot_that_carries_the_payload_from_the_start():
    loaded = run("  $TOOL_MASS := 4.0\n  $TOOL_CNTR := VEC(0, 0, 100)\n")
    carried = run_program(PUMA.with_payload(4.0, com=(0.0, 0.0, 0.1)), program(""), positions=POSITIONS,
                          settings=SETTINGS, start="first")
    np.testing.assert_allclose(loaded.report.peak_values()["torque"], carried.report.peak_values()["torque"],
                               rtol=1e-12, atol=1e-9)


def test_a_tool_mass_needs_a_number():
    with pytest.raises(ProgramError, match="tool mass"):
        run("  $TOOL_MASS := VEC(0, 0, 1)\n")


def test_a_negative_tool_mass_is_refused_at_its_line():
    with pytest.raises(ProgramError, match="≥ 0") as info:
        run("  $TOOL_MASS := -2\n")
    assert info.value.location.line == 6


def test_a_tool_mass_on_a_robot_without_dynamics_is_refused_where_it_is_set():
    scara = load_robot("scara")
    q = scara.home
    text = "PROGRAM t\nVAR\n  a : JOINTPOS\nBEGIN\n  MOVE TO a\n  $TOOL_MASS := 1\n  MOVE TO a\nEND t\n"
    with pytest.raises(InvalidInput, match="no inertial model") as info:
        run_program(scara, text, positions={"a": JointTarget(q)}, settings=SETTINGS, start="first")
    assert isinstance(info.value, ProgramError) and info.value.location.line == 6


def test_a_robot_without_dynamics_says_so_in_the_result():
    """SCARA has no inertial model: no torque check, no controller simulation — and one warning saying it."""
    scara = load_robot("scara")
    q0 = scara.home
    q1 = q0 + np.array([0.3, -0.2, 0.01, 0.4])
    text = "PROGRAM t\nVAR\n  a, b : JOINTPOS\nBEGIN\n  MOVE TO a\n  MOVE TO b\nEND t\n"
    res = run_program(scara, text, positions={"a": JointTarget(q0), "b": JointTarget(q1)}, start="first")
    said = [w for w in res.warnings if "no inertial model" in w]
    assert len(said) == 1 and "not simulated" in said[0]
    assert res.controller is None and "torque" not in res.report.peak_fractions()
    puma = run("")
    assert not any("inertial model" in w for w in puma.warnings)
