"""Every program error carries line and column (issue 11 §5), joints numbered from 1, and
keeps its category (issue 23 §2): a located Unreachable is caught by `except Unreachable`
and by `except ProgramError`; a motion from no program carries no location."""

import pickle

import numpy as np
import pytest

from motionstack import (
    InvalidInput,
    LimitViolation,
    MotionError,
    PlanningFailed,
    ProgramError,
    Unreachable,
)
from motionstack.errors import ProgramLocation, located
from motionstack.execute import (
    ControllerDiverged,
    ControllerGains,
    ExecutionSettings,
    execute_instructions,
    execute_path,
    run_program,
)
from motionstack.limits import JointLimits
from motionstack.program import JointTarget, PoseTarget
from motionstack.program import instructions as ins
from motionstack.robot import load_robot

PUMA = load_robot("puma560")
QA = np.array([0.0, -0.5, 0.3, 0.0, 0.8, 0.0])
QB = np.array([0.9, -0.3, 0.2, 0.2, 0.9, 0.1])
TWO = "PROGRAM t\nVAR\n  a, b : JOINTPOS\nBEGIN\n  MOVE TO a\n  MOVE TO b\nEND t\n"
POS = {"a": JointTarget(QA, name="a"), "b": JointTarget(QB, name="b")}


def _located(exc, line, column=3):
    assert (exc.location.line, exc.location.column) == (line, column), str(exc)
    text = str(exc)
    assert f"(line {line}, column {column})" in text and "\n" not in text


@pytest.mark.parametrize("start", ["home", "first"])
def test_first_motion_out_of_range_is_located_joint_from_one(start):
    out = QA.copy()
    out[1] = 3 * PUMA.limits.position_max[1]
    with pytest.raises(ProgramError) as info:
        run_program(PUMA, TWO, language="pdl2", positions={"a": JointTarget(out, name="a"), "b": POS["b"]},
                    settings=ExecutionSettings(simulate=False), start=start)
    _located(info.value, 5)
    assert isinstance(info.value, LimitViolation)
    assert "joint 2" in str(info.value) and "joint range" in str(info.value)


def test_torque_violation_is_located_at_the_motion():
    weak = PUMA.with_limits(JointLimits(torque=[97.6, 186.4, 89.4, 24.2, 20.1, 0.05]))
    with pytest.raises(ProgramError) as info:
        run_program(weak, TWO, language="pdl2", positions=POS, settings=ExecutionSettings(simulate=False, dynamics="check"))
    _located(info.value, 6)
    assert isinstance(info.value, LimitViolation)
    assert "joint 6 torque" in str(info.value) and "override" in str(info.value)


def test_controller_divergence_is_located_at_the_motion():
    tight = ExecutionSettings(gains=ControllerGains(error_bound=1e-12))
    with pytest.raises(ProgramError) as info:
        run_program(PUMA, TWO, language="pdl2", positions=POS, settings=tight, start="first")
    _located(info.value, 6)
    assert isinstance(info.value, ControllerDiverged) and isinstance(info.value, LimitViolation)
    assert info.value.joint >= 1 and info.value.time > 0  # the category's own attributes travel along
    assert "diverged: joint" in str(info.value)


def test_io_and_frame_errors_are_located_at_their_statement():
    def factory(clock):
        yield ins.Move("joint", ins.JointTarget(QA), ins.SourceRef(2, 3))
        yield ins.SetOutput(0, True, ins.SourceRef(3, 5))

    with pytest.raises(ProgramError) as info:
        execute_instructions(PUMA, factory, start=np.zeros(6))
    _located(info.value, 3, 5)
    assert "`n` must be an integer ≥ 1" in str(info.value)


def test_violation_in_a_later_chunk_is_located_at_its_motion():
    """Verification chunk by chunk: a violation in the third chunk names the right line."""
    weak = PUMA.with_limits(JointLimits(torque=[97.6, 186.4, 89.4, 24.2, 20.1, 0.05]))
    text = "PROGRAM t\nVAR\n  a, b : JOINTPOS\nBEGIN\n  MOVE TO a\n  DELAY 4000\n  MOVE TO b\nEND t\n"
    with pytest.raises(ProgramError) as info:
        run_program(weak, text, language="pdl2", positions=POS, start="first",
                    settings=ExecutionSettings(simulate=False, chunk_samples=1500, dynamics="check"))
    _located(info.value, 7)


# ---- the category is kept (issue 23 §2) --------------------------------------------------------

FAR_TEXT = "PROGRAM t\nVAR\n  a : JOINTPOS\n  far : POSITION\nBEGIN\n  MOVE TO a\n  MOVE TO far\nEND t\n"


def _far_pose() -> np.ndarray:
    """A pose 1.6 m beyond the reach of the PUMA (its reach is below 1 m)."""
    T = PUMA.fk(QA)
    T[:3, 3] += 1.6 * T[:3, 3] / np.linalg.norm(T[:3, 3])
    return T


def test_an_unreachable_pose_is_caught_as_unreachable_and_as_a_program_error():
    positions = {"a": JointTarget(QA), "far": PoseTarget(_far_pose())}
    settings = ExecutionSettings(simulate=False)
    with pytest.raises(Unreachable) as info:
        run_program(PUMA, FAR_TEXT, positions=positions, settings=settings, start="first")
    err = info.value
    assert isinstance(err, ProgramError) and isinstance(err, ValueError) and isinstance(err, SyntaxError)
    assert type(err).__name__ == "Unreachable"
    assert err.location == ProgramLocation(7, 3, "MOVE TO far\n  ^", None)
    assert (err.lineno, err.offset) == (7, 3)
    assert str(err).startswith("position unreachable: ") and str(err).endswith(" (line 7, column 3)")
    assert "\n" not in str(err)
    assert isinstance(err.__cause__, Unreachable) and not isinstance(err.__cause__, ProgramError)
    try:  # both handlers fire, whichever comes first
        run_program(PUMA, FAR_TEXT, positions=positions, settings=settings, start="first")
    except ProgramError as caught:
        assert isinstance(caught, Unreachable)


def test_a_limit_violation_is_caught_as_a_limit_violation_with_its_location():
    weak = PUMA.with_limits(JointLimits(torque=[97.6, 186.4, 89.4, 24.2, 20.1, 0.05]))
    with pytest.raises(LimitViolation) as info:
        run_program(weak, TWO, positions=POS, settings=ExecutionSettings(simulate=False, dynamics="check"))
    err = info.value
    assert isinstance(err, ProgramError)
    assert (err.location.line, err.location.column, err.location.context) == (6, 3, "MOVE TO b\n  ^")
    assert "joint 6 torque" in err.msg and str(err) == f"{err.msg} (line 6, column 3)"


def test_a_budget_error_in_a_program_stays_invalid_input_and_is_located():
    text = "PROGRAM t\nVAR\n  a : JOINTPOS\nBEGIN\n  MOVE TO a\n  DELAY 100000000\nEND t\n"
    with pytest.raises(InvalidInput) as info:
        run_program(PUMA, text, positions=POS, settings=ExecutionSettings(simulate=False), start="first")
    assert isinstance(info.value, ProgramError) and info.value.location.line == 6
    assert "holding still for 1e+05 s" in str(info.value)


def test_a_path_from_no_program_carries_no_location():
    weak = PUMA.with_limits(JointLimits(torque=[97.6, 186.4, 89.4, 24.2, 20.1, 0.05]))
    path = [QA, QB]
    with pytest.raises(LimitViolation) as info:
        execute_path(weak, path, settings=ExecutionSettings(simulate=False, dynamics="check"))
    assert not isinstance(info.value, ProgramError) and "line" not in str(info.value)
    res = execute_path(PUMA, path, settings=ExecutionSettings(simulate=False))
    assert {e.line for e in res.events} == {None}  # no invented line 1
    with pytest.raises(LimitViolation) as info:  # with a statement to run for, it is located there
        execute_path(weak, path, settings=ExecutionSettings(simulate=False, dynamics="check"),
                     source=ins.SourceRef(4, 2, "MOVE ALONG p"))
    assert isinstance(info.value, ProgramError) and info.value.location == ProgramLocation(4, 2, "MOVE ALONG p\n ^")


# ---- located() ---------------------------------------------------------------------------------


def test_located_keeps_class_message_result_and_cause():
    base = PlanningFailed("no path within 1 s", result="the tree")
    err = located(base, ProgramLocation(3, 5, "MOVE TO c\n    ^", "p.pdl"))
    assert isinstance(err, PlanningFailed) and isinstance(err, ProgramError) and isinstance(err, RuntimeError)
    assert (str(err), err.msg, err.result, err.__cause__) == ("no path within 1 s (line 3, column 5)",
                                                           "no path within 1 s", "the tree", base)
    assert (err.filename, err.text) == ("p.pdl", "MOVE TO c")
    assert type(located(Unreachable("x"), ProgramLocation(1))) is type(located(Unreachable("y"), ProgramLocation(2)))
    assert located(err, ProgramLocation(9)) is err  # already located: the innermost location stands
    plain = located(ProgramError("bad"), ProgramLocation(2, 1))
    assert type(plain) is ProgramError and str(plain) == "bad (line 2, column 1)"
    assert str(ProgramError("no location")) == "no location" and ProgramError("x").location is None
    with pytest.raises(TypeError, match="`error` must be a MotionError"):
        located(ValueError("x"), ProgramLocation(1))


def test_every_error_can_carry_a_result():
    assert MotionError("m").result is None
    assert InvalidInput("m", result=3).result == 3 and LimitViolation("m", result=[1]).result == [1]


def test_located_errors_survive_pickling():
    err = located(Unreachable("far", result=2.5), ProgramLocation(7, 3, "MOVE TO far\n  ^", "t.pdl"))
    back = pickle.loads(pickle.dumps(err))
    assert type(back) is type(err) and isinstance(back, Unreachable)
    assert (str(back), back.location, back.result) == (str(err), err.location, 2.5)
    diverged = located(ControllerDiverged("lost", time=1.5, joint=2), ProgramLocation(4))
    again = pickle.loads(pickle.dumps(diverged))
    assert isinstance(again, ControllerDiverged) and (again.time, again.joint, str(again)) == (1.5, 2, "lost (line 4)")
