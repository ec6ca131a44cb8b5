"""Issue 10 matrix: every built-in model and three URDF arms (a 2-link arm written here, the UR5 and
Panda of example-robot-data) × {`move`, `ptp`}: exit 0, strict JSON, peaks at most the limits.

`move` goes in a straight line from the TCP pose at the start to the TCP pose of the start plus a
small joint offset toward the middle of each joint's range (reachable by construction, in the plane
for planar arms), seeded at the start; `ptp` moves between the same two configurations under the
robot's own limits (assumed ones where the model has none, a `--limits` file for the URDF arms).
The start is the home pose of the built-in models (their ready poses). A URDF arm's home is all
zeros (clipped into the joint range): the UR5, the Panda and the 2-link arm then stand stretched
out, at an elbow singularity where numeric IK cannot start a Cartesian line, so their start bends
every joint 0.4 rad from home toward the middle of its range.
"""

import importlib.metadata

import numpy as np
import pytest
from cli_wire import run, strict

from motionstack.robot import Robot, load_robot
from motionstack.spatial import pose_to_position

PEAK_SLACK = 1 + 1e-6
BUILT_IN = ["puma560", "ur5", "planar2r", "planar3r", "scara", "arm7"]

TWO_LINK = """<robot name="twolink">
  <link name="base"/>
  <link name="l1"><inertial><origin xyz="0.25 0 0"/><mass value="2"/>
    <inertia ixx="0.01" iyy="0.05" izz="0.05" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.15 0 0"/><mass value="1"/>
    <inertia ixx="0.005" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tool0"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="40" velocity="2"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="20" velocity="3"/></joint>
  <joint name="fix" type="fixed"><parent link="l2"/><child link="tool0"/><origin xyz="0.3 0 0"/></joint>
</robot>
"""


def _erd(name):
    try:
        files = importlib.metadata.files("example-robot-data") or []
    except importlib.metadata.PackageNotFoundError:
        return None
    for f in files:
        if str(f).endswith(name):
            return f.locate()
    return None


URDFS = {"twolink": None, "ur5-urdf": "ur_description/urdf/ur5_robot.urdf", "panda-urdf": "panda_description/urdf/panda.urdf"}


@pytest.fixture(params=BUILT_IN + list(URDFS))
def robot_args(request, tmp_path):
    """(CLI robot options, Robot) for each model of the matrix."""
    name = request.param
    if name in BUILT_IN:
        return ["--robot", name], load_robot(name)
    if name == "twolink":
        path = tmp_path / "twolink.urdf"
        path.write_text(TWO_LINK)
    else:
        path = _erd(URDFS[name])
        if path is None:
            pytest.skip("example-robot-data (a test dependency) is not installed")
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        arm = Robot.from_urdf(path)
    # a limits file for the URDF arms: the URDF's velocities, accelerations and jerks stated
    lim = arm.limits
    limits = tmp_path / "limits.yaml"
    limits.write_text(f"velocity: {np.asarray(lim.velocity).tolist()}\n"
                      f"acceleration: {np.asarray(lim.acceleration).tolist()}\njerk: {np.asarray(lim.jerk).tolist()}\n")
    return ["--urdf", path, "--limits", limits], arm


def _inward(arm, q):
    """+1/−1 per joint: toward the middle of its range (alternating where the model has none)."""
    lim = arm.limits
    if lim.position_min is None or lim.position_max is None:
        return np.where(np.arange(arm.dof) % 2 == 0, 1.0, -1.0)
    mid = 0.5 * (np.asarray(lim.position_min) + np.asarray(lim.position_max))
    return np.where(mid >= q, 1.0, -1.0)


def _start(arm, args):
    home = arm.home
    return home if args[0] == "--robot" else home + 0.4 * _inward(arm, home)


def _offset(arm, q):
    size = np.where(np.array([t == "revolute" for t in arm.joint_types]), 0.05, 0.01)   # rad, m
    return size * _inward(arm, q)


def _joints(q):
    return ",".join(repr(float(v)) for v in q)


def test_move(capsys, robot_args, request):
    args, arm = robot_args
    home = _start(arm, args)
    p0 = pose_to_position(arm.fk(home))
    p1 = pose_to_position(arm.fk(home + _offset(arm, home)))
    code, out, err = run(capsys, "move", *args, f"--from={_joints(p0)}", f"--to={_joints(p1)}",
                         f"--start={_joints(home)}", "--json")
    assert code == 0, err
    doc = strict(out)
    assert doc["duration"] > 0 and doc["path_length"] == pytest.approx(np.linalg.norm(p1[:3] - p0[:3]), rel=1e-9)
    assert [j["joint"] for j in doc["joints"]] == list(range(1, arm.dof + 1))
    for j in doc["joints"]:
        for value in j["peak_fractions"].values():
            assert value is None or 0 <= value <= PEAK_SLACK
    assert doc["max_path_deviation"] < 1e-3


def test_ptp(capsys, robot_args):
    args, arm = robot_args
    home = _start(arm, args)
    goal = home + _offset(arm, home)
    code, out, err = run(capsys, "ptp", *args, f"--q0={_joints(home)}", f"--q1={_joints(goal)}", "--json")
    assert code == 0, err
    doc = strict(out)
    assert doc["robot"] is not None and doc["duration"] > 0
    ratios = [r for n in ("velocity", "acceleration", "jerk") for r in doc["peak_fractions"][n] if r is not None]
    assert ratios and max(ratios) <= PEAK_SLACK
    assert max(ratios) == pytest.approx(1.0, abs=1e-6)      # the binding joint reaches its limit
    assert doc["binding_joint"] is None or 1 <= doc["binding_joint"] <= arm.dof
    lim = arm.limits
    peak_si = np.asarray(doc["peak"]["velocity"])            # rad/s, m/s (no --deg/--mm)
    assert np.all(peak_si <= np.asarray(lim.velocity) * PEAK_SLACK)
