"""Issue 10 "Tests": every built-in model runs a program (joint, linear, circular move) and `move`;
so do three URDF arms (`run --urdf FILE [--tip LINK]`): a 2-link arm written here and the UR5
and Panda URDFs of `example-robot-data`.

Exit 0, valid JSON (NaN rejected), finite tracking error below 5 mrad (5 mm for prismatic
joints; the computed_torque default controller), peaks at most the limits.
"""

import importlib.metadata
import json
import warnings
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from motionstack.cli import app
from motionstack.execute import ExecutionSettings, run_program_file
from motionstack.robot import Robot, load_robot
from motionstack.spatial import pose_to_position

TRACKING_BOUND = 5e-3  # rad (m): the stated bound for the default controller at 10 Hz
PEAK_SLACK = 1 + 1e-9

# start, then a: the joint move's goal; b, v, c: joint configurations whose TCP poses the
# linear and circular moves go to (reachable by construction, planar for planar arms)
MODELS = {
    "puma560": ([0.0, -0.6, 0.3, 0.0, 0.9, 0.0], [0.3, -0.5, 0.2, 0.1, 0.8, 0.1]),
    "ur5": ([0.0, -1.2, 1.3, -1.6, -1.57, 0.0], [0.3, -1.1, 1.2, -1.6, -1.57, 0.2]),
    "planar2r": ([0.3, 1.2], [0.5, 1.0]),
    "planar3r": ([0.3, 1.0, -0.6], [0.5, 0.9, -0.5]),
    "scara": ([0.2, 0.9, 0.05, 0.0], [0.4, 0.8, 0.08, 0.3]),
    "arm7": ([0.0, 0.4, 0.0, -1.2, 0.0, 0.8, 0.0], [0.2, 0.5, 0.1, -1.1, 0.1, 0.8, 0.1]),
}

# URDF arms: (file, tip, start, a) — ``a`` the joint move's goal; b, v, c derived as for the built-ins
TWO_LINK = """<robot name="two_link"><link name="base"/>
  <link name="l1"><inertial><origin xyz="0.2 0 0"/><mass value="2.0"/>
    <inertia ixx="0.002" iyy="0.03" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.2 0 0"/><mass value="1.0"/>
    <inertia ixx="0.001" iyy="0.015" izz="0.015" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="hand"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2" effort="30"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.4 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2" effort="15"/></joint>
  <joint name="h" type="fixed"><parent link="l2"/><child link="hand"/><origin xyz="0.4 0 0"/></joint>
</robot>"""
URDF_ARMS = {
    "two_link": (None, None, [0.3, 1.2], [0.5, 1.0]),
    "ur5_urdf": ("ur_description/urdf/ur5_robot.urdf", "tool0",
                 [0.0, -1.2, 1.3, -1.6, -1.57, 0.0], [0.3, -1.1, 1.2, -1.6, -1.57, 0.2]),
    "panda_urdf": ("panda_description/urdf/panda.urdf", "panda_link8",
                   [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785], [0.2, -0.7, 0.1, -2.2, 0.1, 1.6, 0.9]),
}
PROGRAM = ("PROGRAM m\nVAR\n  a, b, v, c : JOINTPOS\nBEGIN\n  MOVE TO a\n  MOVE LINEAR TO b\n"
           "  MOVE CIRCULAR TO c VIA v\nEND m\n")


def erd_urdf(relative):
    """Path of a URDF of the example-robot-data package (a test dependency)."""
    try:
        files = importlib.metadata.files("example-robot-data") or []
    except importlib.metadata.PackageNotFoundError:
        pytest.skip("example-robot-data is not installed")
    for f in files:
        if str(f).endswith(relative):
            return Path(f.locate())
    pytest.skip(f"example-robot-data has no {relative}")


def json_strict(text):
    def reject(constant):
        raise ValueError(f"invalid JSON constant {constant}")

    return json.loads(text, parse_constant=reject)


def _targets(name, arm=None, start_a=None):
    arm = load_robot(name) if arm is None else arm
    start, a = (np.array(x) for x in (MODELS[name] if start_a is None else start_a))
    sign = np.where(np.arange(arm.dof) % 2 == 0, -1.0, 1.0)
    b = a + 0.075 * sign
    v = b + 0.1
    c = b + np.where(np.arange(arm.dof) % 2 == 0, 0.2, -0.05)
    return arm, start, {"a": a, "b": b, "v": v, "c": c}


def _degrees_mm(arm, q):
    rev = np.array([t == "revolute" for t in arm.joint_types])
    return np.where(rev, np.degrees(q), q * 1000.0)


def _write_program(tmp_path, arm, q):
    prog = tmp_path / "m.pdl"
    prog.write_text(PROGRAM)
    (tmp_path / "m_positions.yaml").write_text(
        "".join(f"{k}: {{joints: {_degrees_mm(arm, x).tolist()}}}\n" for k, x in q.items()))
    return prog


def _check_run_payload(arm, payload):
    kinds = [e["motion"] for e in payload["events"] if e["kind"] == "move_start"]
    assert kinds == ["joint", "linear", "circular"]
    for quantity, peak in payload["peak_fractions"].items():
        assert peak is None if (quantity == "torque" and not arm.has_dynamics) else 0 < peak <= PEAK_SLACK
    te = payload["tracking_error"]["max"]
    if arm.has_dynamics:
        assert te is not None and np.isfinite(te) and 0 < te < TRACKING_BOUND
    else:
        assert te is None


@pytest.mark.parametrize("name", MODELS)
def test_run_joint_linear_circular(tmp_path, name):
    arm, start, q = _targets(name)
    prog = _write_program(tmp_path, arm, q)
    r = CliRunner().invoke(app, ["run", str(prog), "--robot", name, "--json", "--start", ",".join(map(repr, start.tolist()))])
    assert r.exit_code == 0, r.output
    _check_run_payload(arm, json_strict(r.stdout))


@pytest.mark.parametrize("name", MODELS)
def test_move_line(name):
    arm, start, q = _targets(name)
    p0 = pose_to_position(arm.fk(q["b"]))
    p1 = pose_to_position(arm.fk(q["c"]))
    args = ["move", "--robot", name, f"--from={','.join(map(repr, p0.tolist()))}",
            f"--to={','.join(map(repr, p1.tolist()))}", f"--start={','.join(map(repr, q['b'].tolist()))}", "--json"]
    r = CliRunner().invoke(app, args)
    assert r.exit_code == 0, r.output
    payload = json_strict(r.stdout)
    assert payload["path_length"] == pytest.approx(float(np.linalg.norm(p1[:3] - p0[:3])), rel=1e-9)
    assert all(0 < v <= PEAK_SLACK for v in payload["peak_fractions"].values())
    assert payload["max_path_deviation"] < 1e-3


@pytest.mark.parametrize("name", MODELS)
def test_run_starts_from_home_by_default(tmp_path, name):
    arm, _, q = _targets(name)
    prog = tmp_path / "h.pdl"
    prog.write_text("PROGRAM h\nVAR\n  a : JOINTPOS\nBEGIN\n  MOVE TO a\nEND h\n")
    (tmp_path / "h_positions.yaml").write_text(f"a: {{joints: {_degrees_mm(arm, q['a']).tolist()}}}\n")
    r = CliRunner().invoke(app, ["run", str(prog), "--robot", name, "--json"])
    assert r.exit_code == 0, r.output
    payload = json_strict(r.stdout)
    assert payload["duration"] > 0 and payload["events"][0]["t"] == 0.0


def _urdf_arm(tmp_path, name):
    relative, tip, start, a = URDF_ARMS[name]
    if relative is None:
        path = tmp_path / "two_link.urdf"
        path.write_text(TWO_LINK)
    else:
        path = erd_urdf(relative)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the assumed acceleration limits (URDFs carry none)
        arm = Robot.from_urdf(path, tip=tip)
    return path, tip, _targets(name, arm, (start, a))


@pytest.mark.parametrize("name", URDF_ARMS)
def test_run_joint_linear_circular_on_urdf_arms(tmp_path, name):
    """`run --urdf FILE [--tip LINK]`: the same program on URDF arms (limits assumed where missing)."""
    path, tip, (arm, start, q) = _urdf_arm(tmp_path, name)
    prog = _write_program(tmp_path, arm, q)
    args = ["run", str(prog), "--urdf", str(path), "--json", "--start", ",".join(map(repr, start.tolist()))]
    r = CliRunner().invoke(app, args + (["--tip", tip] if tip else []))
    assert r.exit_code == 0, r.output
    payload = json_strict(r.stdout)
    _check_run_payload(arm, payload)
    assert arm.has_dynamics and payload["peak_fractions"]["torque"] is not None


def test_two_link_urdf_follows_the_line_in_its_plane(tmp_path):
    """A 2-link arm has two task axes (x, y, inferred from the URDF): its linear move keeps the TCP
    on the straight line (the orientation it cannot hold is not asked of it)."""
    _, _, (arm, start, q) = _urdf_arm(tmp_path, "two_link")
    assert arm.task_axes == ("x", "y")
    prog = _write_program(tmp_path, arm, q)
    res = run_program_file(arm, prog, start=start, settings=ExecutionSettings(simulate=False))
    line = res.segments[1]
    t = res.samples.t
    inside = (t >= line.t0) & (t <= line.t1)
    p = arm.fk(res.samples.q[inside])[:, :3, 3]
    p0, p1 = arm.fk(q["a"])[:3, 3], arm.fk(q["b"])[:3, 3]
    u = (p1 - p0) / np.linalg.norm(p1 - p0)
    off = np.linalg.norm((p - p0) - np.outer((p - p0) @ u, u), axis=1)
    assert off.max() < 1e-4 and np.allclose(p[-1], p1, atol=1e-6)
