"""Issue 10 "Start pose" and issue 11 §5: the first motion is a real motion, errors carry line and column."""

import numpy as np
import pytest

from motionstack import InvalidInput, ProgramError
from motionstack.execute import ExecutionSettings, run_program, start_configuration
from motionstack.program import JointTarget, PoseTarget
from motionstack.robot import Robot, load_robot

PUMA = load_robot("puma560")
NO_SIM = ExecutionSettings(simulate=False)
QS = np.array([0.0, -0.6, 0.3, 0.0, 0.9, 0.0])
QA = np.array([0.4, -0.4, 0.2, 0.2, 0.8, 0.1])
QB = np.array([0.8, -0.2, 0.1, 0.3, 1.0, 0.2])
TWO = "PROGRAM t\nVAR\n  a, b : JOINTPOS\nBEGIN\n  MOVE TO a\n  MOVE TO b\nEND t\n"
POS = {"a": JointTarget(QA, name="a"), "b": JointTarget(QB, name="b"), "s": JointTarget(QS, name="s")}

def test_start_joints_plan_the_first_motion():
    res = run_program(PUMA, TWO, language="pdl2", positions=POS, settings=NO_SIM, start=QS)
    np.testing.assert_allclose(res.samples.q[0], QS, atol=1e-12)
    assert len(res.segments) == 2 and res.segments[0].duration > 0.1
    first = run_program(PUMA, TWO, language="pdl2", positions=POS, settings=NO_SIM, start="first")
    np.testing.assert_allclose(first.samples.q[0], QA, atol=1e-12)
    assert len(first.segments) == 1  # the old rule: the first destination is where the robot stands
    assert res.duration == pytest.approx(first.duration + res.segments[0].duration, abs=1e-9)


def test_start_by_position_name_equals_its_joints():
    by_name = run_program(PUMA, TWO, language="pdl2", positions=POS, settings=NO_SIM, start="s")
    by_value = run_program(PUMA, TWO, language="pdl2", positions=POS, settings=NO_SIM, start=QS)
    np.testing.assert_allclose(by_name.samples.q, by_value.samples.q, atol=1e-12)


def test_al_first_line_duration_is_honoured():
    """`with duration = 6*seconds` on the first line lasted 0 s when the robot teleported there."""
    frames = {"A": PoseTarget(PUMA.fk(QA), name="A"), "B": PoseTarget(PUMA.fk(QB), name="B")}
    res = run_program(PUMA, "move ARM to A with duration = 6*seconds;\nmove ARM to B;\n", language="al",
                      positions=frames, settings=NO_SIM, start=QS)
    assert res.segments[0].duration == pytest.approx(6.0)
    np.testing.assert_allclose(PUMA.fk(res.samples.q[6000]), frames["A"].T, atol=1e-9)


def test_bad_starts_are_one_line_errors():
    with pytest.raises(InvalidInput, match="expected 6 joint values"):
        start_configuration(PUMA, [0.0, 1.0])
    with pytest.raises(InvalidInput, match=r"unknown `start` 'nowhere'.*\(a, b\)"):
        start_configuration(PUMA, "nowhere", positions={"a": POS["a"], "b": POS["b"]})
    with pytest.raises(InvalidInput, match=r"joint 2 position 4.2 rad is above its maximum"):
        start_configuration(PUMA, [0.0, 4.2, 0.0, 0.0, 0.0, 0.0])


@pytest.mark.parametrize("start", ["first", QS])
def test_out_of_range_first_target_names_line_column_and_joint_from_1(start):
    """Issue 11 §5: reported 'joint 2 … at t = 0 s (while holding still)' without a location."""
    bad = QA.copy()
    bad[1] = 4.2  # joint 2 beyond its 225° maximum
    with pytest.raises(ProgramError) as info:
        run_program(PUMA, TWO, language="pdl2", positions={**POS, "a": JointTarget(bad)}, settings=NO_SIM, start=start)
    exc = info.value
    assert (exc.location.line, exc.location.column) == (5, 3)
    assert "joint 2" in str(exc) and "\n" not in str(exc)


def test_missing_limits_message_names_the_field_and_the_fix(tmp_path):
    """A URDF arm loaded without assumed limits has no acceleration limit: one line, field and fix."""
    urdf = tmp_path / "two.urdf"
    links = "".join(f'<link name="l{i}"><inertial><origin xyz="0.2 0 0"/><mass value="1"/><inertia ixx="0.01" '
                    f'ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>' for i in (1, 2))
    joints = "".join(f'<joint name="j{i}" type="revolute"><parent link="{p}"/><child link="l{i}"/>'
                     f'<origin xyz="{0.4 if i == 2 else 0} 0 0"/><axis xyz="0 0 1"/>'
                     f'<limit lower="-3" upper="3" velocity="2" effort="20"/></joint>'
                     for i, p in ((1, "base"), (2, "l1")))
    urdf.write_text(f'<robot name="two"><link name="base"/>{links}{joints}</robot>')
    arm = Robot.from_urdf(urdf, tip="l2", assume_limits=False)
    assert arm.limits.acceleration is None
    pos = {"a": JointTarget(np.array([0.2, 0.3]), name="a"), "b": JointTarget(np.array([0.5, 0.1]), name="b")}
    with pytest.raises(ProgramError) as info:
        run_program(arm, TWO, language="pdl2", positions=pos, settings=NO_SIM, start=np.zeros(2))
    text = str(info.value)
    assert "\n" not in text and "`acceleration`" in text and "with_limits" in text and "--limits" in text
    assert (info.value.location.line, info.value.location.column) == (5, 3)  # the first motion, which needs the limits


def test_default_start_is_home():
    res = run_program(PUMA, TWO, language="pdl2", positions=POS, settings=NO_SIM)
    np.testing.assert_allclose(res.samples.q[0], PUMA.home, atol=1e-12)
    assert len(res.segments) == 2
