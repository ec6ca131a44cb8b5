"""Positions files and simulated I/O files: their exact forms, round trips and bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest
from program_samples import pose_mm_deg

from motionstack.errors import InvalidInput, ProgramError
from motionstack.io import load_io_script, load_positions, save_position
from motionstack.program import (
    JointTarget,
    PoseTarget,
    SimulatedIO,
    SourceRef,
    check_config,
    format_position_entry,
    positions_from_dict,
)

ATOL_M = 1e-9      # m: the file keeps 1e-6 mm
ATOL_RAD = 1e-9    # rad: the file keeps 1e-6 deg

ISSUE_FORM = """\
home:   {joints: [0, -45, 180, 0, 45, 0]}          # JOINTPOS, degrees
feeder: {pos: [450, -150, 350, 0, 180, 0]}         # POSITION: mm, ZYZ degrees
table:  {pos: [450, 250, 350, 0, 180, 0], config: "S E W"}   # optional configuration string
"""


def test_positions_file_in_the_issue_form(tmp_path):
    f = tmp_path / "positions.yaml"
    f.write_text(ISSUE_FORM, encoding="utf-8")
    pos = load_positions(f)
    assert list(pos) == ["home", "feeder", "table"]
    assert isinstance(pos["home"], JointTarget) and pos["home"].name == "home"
    np.testing.assert_allclose(pos["home"].q, np.radians([0, -45, 180, 0, 45, 0]), atol=1e-15)
    assert isinstance(pos["feeder"], PoseTarget) and pos["feeder"].config is None
    np.testing.assert_allclose(pos["feeder"].T, pose_mm_deg(450, -150, 350, 0, 180, 0), atol=1e-15)
    assert pos["table"].config == "S E W"


def test_prismatic_joints_are_read_in_mm():
    pos = positions_from_dict({"up": {"joints": [90, 0, 120, 0]}},
                              joint_types=("revolute", "revolute", "prismatic", "revolute"))
    np.testing.assert_allclose(pos["up"].q, [math.pi / 2, 0, 0.12, 0], atol=1e-15)


def test_save_position_round_trips_and_keeps_other_entries_and_comments(tmp_path):
    f = tmp_path / "positions.yaml"
    f.write_text(ISSUE_FORM, encoding="utf-8")
    T = pose_mm_deg(412.5, -37.25, 501.125, 30, 120, -45)
    line = save_position(f, "spot", PoseTarget(T, config="left up flip"))
    assert line == 'spot: {pos: [412.5, -37.25, 501.125, 30, 120, -45], config: "left up flip"}'
    save_position(f, "feeder", PoseTarget(pose_mm_deg(400, -100, 300, 0, 180, 0)))
    text = f.read_text(encoding="utf-8")
    assert "# optional configuration string" in text and "# JOINTPOS, degrees" in text
    assert text.splitlines()[1] == "feeder: {pos: [400, -100, 300, 0, 180, 0]}"   # replaced in place
    pos = load_positions(f)
    assert list(pos) == ["home", "feeder", "table", "spot"]
    np.testing.assert_allclose(pos["spot"].T, T, atol=ATOL_M)
    assert pos["spot"].config == "left up flip"
    np.testing.assert_allclose(pos["feeder"].T[:3, 3], [0.4, -0.1, 0.3], atol=ATOL_M)
    q = np.array([0.1, -0.2, 0.3, 0.4, -0.5, 0.6])
    save_position(f, "home", JointTarget(q))
    np.testing.assert_allclose(load_positions(f)["home"].q, q, atol=ATOL_RAD)


def test_save_position_creates_a_file_and_quotes_yaml_words(tmp_path):
    f = tmp_path / "new.yaml"
    save_position(f, "on", JointTarget(np.zeros(3)))
    assert f.read_text(encoding="utf-8") == '"on": {joints: [0, 0, 0]}\n'
    assert list(load_positions(f)) == ["on"]


def test_save_position_rewrites_multi_line_entries(tmp_path):
    f = tmp_path / "block.yaml"
    f.write_text("home:\n  joints: [1, 2, 3]\nfeeder:\n  pos: [1, 2, 3, 0, 0, 0]\n", encoding="utf-8")
    save_position(f, "home", JointTarget(np.radians([4, 5, 6])))
    pos = load_positions(f)
    np.testing.assert_allclose(pos["home"].q, np.radians([4, 5, 6]), atol=ATOL_RAD)
    np.testing.assert_allclose(pos["feeder"].T[:3, 3], [1e-3, 2e-3, 3e-3], atol=ATOL_M)


def test_save_position_leaves_a_bad_file_untouched(tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text("home: {joints: [1, two, 3]}\n", encoding="utf-8")
    with pytest.raises(InvalidInput, match=r"entry `home`: `joints`, joint 2, must be a number"):
        save_position(f, "x", JointTarget(np.zeros(3)))
    assert f.read_text(encoding="utf-8") == "home: {joints: [1, two, 3]}\n"
    assert list(tmp_path.iterdir()) == [f]   # no temporary file left behind


@pytest.mark.parametrize(
    ("text", "fragments"),
    [
        ("home: [0, 1]", ["entry `home`: must be a mapping"]),
        ("home: {joint: [0, 1]}", ["entry `home`: unknown field `joint`", "valid fields: joints, pos, config"]),
        ("home: {joints: [0], pos: [1, 2, 3, 4, 5, 6]}", ["give exactly one of `pos`"]),
        ("home: {config: 'S'}", ["give exactly one of `pos`"]),
        ("p: {pos: [1, 2, 3, 4, 5]}", ["entry `p`: `pos` needs 6 numbers", "got 5"]),
        ("p: {pos: [1, 2, 3, 4, 5, x]}", ["`pos[5]` must be a number, got 'x'"]),
        ("p: {pos: [1, 2, 3, 4, 5, .nan]}", ["`pos[5]` must be finite"]),
        ("p: {pos: 7}", ["`pos` must be a list of numbers"]),
        ("p: {pos: [1, 2, 3, 4, 5, 6], config: 'S Q'}", ["entry `p`", "unknown configuration token 'Q'"]),
        ("p: {pos: [1, 2, 3, 4, 5, 6], config: 3}", ["`config` must be a configuration string"]),
        ("j: {joints: [1, 2], config: 'S'}", ["`config` applies to `pos` entries only"]),
        ("j: {joints: []}", ["`joints` is empty"]),
        ("1bad: {joints: [1]}", ["entry name '1bad' is not a valid name"]),
        ("- a\n- b", ["must be a mapping of names to entries"]),
        ("p: {pos: [1, 2", ["is not valid YAML at line"]),
    ],
)
def test_bad_positions_files_name_the_entry_and_field(tmp_path, text, fragments):
    f = tmp_path / "p.yaml"
    f.write_text(text + "\n", encoding="utf-8")
    with pytest.raises(InvalidInput) as info:
        load_positions(f)
    for fragment in fragments:
        assert fragment in str(info.value), str(info.value)
    assert "p.yaml" in str(info.value)


def test_positions_file_errors_for_files_and_joint_counts(tmp_path):
    with pytest.raises(InvalidInput, match="does not exist"):
        load_positions(tmp_path / "missing.yaml")
    (tmp_path / "empty.yaml").write_text("", encoding="utf-8")
    assert load_positions(tmp_path / "empty.yaml") == {}
    with pytest.raises(InvalidInput, match="3 joint values given, but the robot has 6 joints"):
        positions_from_dict({"j": {"joints": [1, 2, 3]}}, joint_types=("revolute",) * 6)
    with pytest.raises(InvalidInput, match=r"`joint_types\[1\]`"):
        positions_from_dict({}, joint_types=("revolute", "linear"))


def test_format_and_save_reject_bad_values(tmp_path):
    with pytest.raises(InvalidInput, match="not a valid name"):
        format_position_entry("my spot", JointTarget(np.zeros(2)))
    with pytest.raises(InvalidInput, match="PoseTarget or a JointTarget"):
        format_position_entry("x", np.eye(4))
    with pytest.raises(InvalidInput, match="`x` config"):
        format_position_entry("x", PoseTarget(np.eye(4), config="sideways"))
    with pytest.raises(InvalidInput, match="folder"):
        save_position(tmp_path / "no" / "such" / "p.yaml", "x", JointTarget(np.zeros(2)))


def test_configuration_strings():
    assert check_config("S E W") == "S E W" and check_config("left, up; noflip") == "left, up; noflip"
    assert check_config("  ") is None and check_config(None) is None
    with pytest.raises(InvalidInput, match="unknown configuration token 's'"):
        check_config("s")
    with pytest.raises(InvalidInput, match="sets the wrist flag twice"):
        check_config("W noflip")


# ---- simulated I/O ---------------------------------------------------------------------------

IO_FORM = """\
inputs:
  1: [{at: 0.4, value: ON}]        # $DIN[1] turns ON 0.4 s after the start
  2: {reads: [OFF, ON, OFF]}       # successive reads of $DIN[2] return these values
"""


def test_io_file_in_the_issue_form(tmp_path):
    f = tmp_path / "io.yaml"
    f.write_text(IO_FORM, encoding="utf-8")
    io = load_io_script(f)
    assert [io.read(1, t) for t in (0.0, 0.3999, 0.4, 10.0)] == [False, False, True, True]
    assert [io.read(2, 0.0) for _ in range(5)] == [False, True, False, False, False]
    assert io.read(3, 1.0) is False                       # not listed: OFF
    assert [(e.kind, e.channel, e.t, e.value) for e in io.log][:2] == [("read", 1, 0.0, False), ("read", 1, 0.3999, False)]
    assert len(io.log) == 10


def test_time_scheduled_inputs_toggle():
    io = SimulatedIO.from_dict({"inputs": {5: [{"at": 1, "value": "ON"}, {"at": 2.5, "value": "off"}, {"at": 4, "value": True}]}})
    assert [io.read(5, t) for t in (0.5, 1.0, 2.0, 2.5, 3.9, 4.0)] == [False, True, True, False, False, True]


def test_wait_until_time_scheduled_is_exact():
    io = SimulatedIO.from_dict({"inputs": {1: [{"at": 0.4, "value": True}, {"at": 2.0, "value": False}]}})
    assert io.wait_until(1, True, 0.1) == 0.4             # waits for the change
    assert io.wait_until(1, True, 1.0) == 1.0             # already holds
    assert io.wait_until(1, False, 1.0) == 2.0
    assert io.wait_until(1, False, 0.0) == 0.0
    assert io.log[0].kind == "wait" and io.log[0].end == 0.4


def test_wait_until_polls_read_lists_every_10_ms():
    io = SimulatedIO.from_dict({"inputs": {2: {"reads": [False, False, True, False]}}})
    assert io.wait_until(2, True, 1.0) == pytest.approx(1.02)
    assert [(e.kind, round(e.t, 6), e.value) for e in io.log] == [
        ("read", 1.0, False), ("read", 1.01, False), ("read", 1.02, True), ("wait", 1.0, True)]
    assert io.wait_until(2, False, 3.0) == 3.0             # the next read is OFF, and OFF stays


def test_a_wait_that_never_ends_is_a_program_error_naming_the_line():
    src = SourceRef(7, 3, "WAIT FOR $DIN[1] = ON", "pack.pdl")
    io = SimulatedIO()
    with pytest.raises(ProgramError) as info:
        io.wait_until(1, True, 0.0, timeout=60.0, source=src)
    err = info.value
    assert (err.location.line, err.location.column, err.location.filename) == (7, 3, "pack.pdl")
    assert "never holds within the 60 s timeout" in str(err)
    assert "no I/O file was given, so $DIN[1] always reads OFF — give one with `--io FILE`" in str(err)
    assert len(str(err)) < 300
    with pytest.raises(ProgramError, match=r"\$DIN\[1\] is not in the I/O file 'io.yaml', so it always reads OFF"):
        SimulatedIO.from_dict({"inputs": {2: {"reads": [True]}}}, origin="I/O file 'io.yaml'").wait_until(1, True, 0.0)
    assert err.location.context == "WAIT FOR $DIN[1] = ON\n  ^"
    late = SimulatedIO.from_dict({"inputs": {1: [{"at": 100, "value": True}]}})
    with pytest.raises(ProgramError, match="becomes ON only at 100 s"):
        late.wait_until(1, True, 10.0, timeout=60.0, source=src)
    assert late.wait_until(1, True, 50.0, timeout=60.0) == 100.0
    reads = SimulatedIO.from_dict({"inputs": {2: {"reads": [True, True]}}})
    with pytest.raises(ProgramError, match="scripted reads of \\$DIN\\[2\\] end with ON"):
        reads.wait_until(2, False, 0.0)
    long = SimulatedIO.from_dict({"inputs": {2: {"reads": [False] * 50 + [True]}}})
    with pytest.raises(ProgramError, match="within 11 polls"):
        long.wait_until(2, True, 0.0, timeout=0.1)


def test_outputs_hands_and_reset():
    io = SimulatedIO.from_dict({"inputs": {1: {"reads": [True, False]}}})
    io.write(3, True, 0.5)
    io.hand(1, "close", 0.7)
    assert io.output(3) is True and io.output(4) is False and io.hand_closed(1) and not io.hand_closed(2)
    assert io.read(1, 0.8) is True
    assert [(e.kind, e.channel, e.t, e.value) for e in io.log] == [
        ("write", 3, 0.5, True), ("hand", 1, 0.7, True), ("read", 1, 0.8, True)]
    io.reset()
    assert io.log == () and io.output(3) is False and io.read(1, 0.0) is True


@pytest.mark.parametrize(
    ("data", "fragment"),
    [
        ([1, 2], "must be a mapping with the key `inputs`"),
        ({"input": {}}, "unknown key `input`; valid keys: inputs"),
        ({"inputs": [1]}, "`inputs` must map input numbers"),
        ({"inputs": {0: [{"at": 0, "value": True}]}}, "input number 0 must be an integer ≥ 1"),
        ({"inputs": {"x": [{"at": 0, "value": True}]}}, "input number 'x'"),
        ({"inputs": {1: [{"at": 0, "value": "MAYBE"}]}}, "inputs.1[0]: `value` must be ON or OFF, got 'MAYBE'"),
        ({"inputs": {1: [{"at": -1, "value": True}]}}, "`at` must be a time ≥ 0"),
        ({"inputs": {1: [{"at": 1, "value": True}, {"at": 0.5, "value": False}]}}, "list the changes in time order"),
        ({"inputs": {1: [{"time": 1, "value": True}]}}, "a change is {at: seconds, value: ON|OFF}"),
        ({"inputs": {1: []}}, "the list of changes is empty"),
        ({"inputs": {1: {"reads": []}}}, "`reads` must be a non-empty list"),
        ({"inputs": {1: {"values": [True]}}}, "unknown field `values`"),
        ({"inputs": {1: {"reads": [True, 2]}}}, "reads[1] must be ON or OFF"),
        ({"inputs": {1: "ON"}}, "an input is a list of changes"),
        ({"inputs": {1: {"reads": [True]}, "1": {"reads": [True]}}}, "input 1 is listed twice"),
    ],
)
def test_bad_io_data_names_the_input_and_field(data, fragment):
    with pytest.raises(InvalidInput) as info:
        SimulatedIO.from_dict(data, origin="io.yaml")
    assert fragment in str(info.value) and "io.yaml" in str(info.value)


def test_bad_io_calls(tmp_path):
    io = SimulatedIO()
    with pytest.raises(InvalidInput, match="`n` must be an integer ≥ 1"):
        io.read(0, 0.0)
    with pytest.raises(InvalidInput, match="`t` must be a finite time"):
        io.read(1, float("inf"))
    with pytest.raises(InvalidInput, match="`timeout` must be > 0"):
        io.wait_until(1, False, 0.0, timeout=0.0)
    with pytest.raises(InvalidInput, match="`value` must be True"):
        io.write(1, 1, 0.0)
    with pytest.raises(InvalidInput, match="`action` must be 'open' or 'close'"):
        io.hand(1, "grip", 0.0)
    with pytest.raises(InvalidInput, match="does not exist"):
        load_io_script(tmp_path / "none.yaml")
    (tmp_path / "empty.yaml").write_text("", encoding="utf-8")
    assert load_io_script(tmp_path / "empty.yaml").read(1, 0.0) is False
