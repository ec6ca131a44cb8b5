"""URDF loading: the bundled 7-DOF arm against pinocchio's own reader, and malformed files."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from robot_samples import erd_urdf, random_q

from motionstack import InvalidInput
from motionstack.robot import Robot, load_robot
from motionstack.robot.urdf import bundled_urdf

GOOD_JOINT = """
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0.1 0.2 0.3"/><axis xyz="1 1 0"/>
    <limit lower="-1" upper="1" velocity="2" effort="10"/>
  </joint>"""
LINKS = """<link name="base"/><link name="l1"><inertial><origin xyz="0 0 0.1"/><mass value="1"/>
  <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>"""


def write(tmp_path, body: str, name: str = "r.urdf"):
    p = tmp_path / name
    p.write_text(f'<?xml version="1.0"?><robot name="t">{body}</robot>')
    return p


def test_arm7_matches_pinocchio_urdf_reader(robots):
    """Peer check: FK of the flange and RNEA torques equal pinocchio.buildModelFromUrdf's."""
    r = robots["arm7"]
    model = pin.buildModelFromUrdf(str(bundled_urdf("arm7.urdf")))
    model.gravity = pin.Motion(np.array([0.0, 0.0, -9.80665]), np.zeros(3))
    data = model.createData()
    fid = model.getFrameId("flange")
    rng = np.random.default_rng(41)
    for q in random_q(r, 25, seed=42):
        v, a = rng.normal(size=(2, 7))
        pin.framesForwardKinematics(model, data, q)
        np.testing.assert_allclose(r.fk(q), data.oMf[fid].homogeneous, atol=1e-12)
        np.testing.assert_allclose(r.inverse_dynamics(q, v, a), pin.rnea(model, data, q, v, a), atol=1e-10)


def test_arm7_limits_from_urdf(robots):
    lim = robots["arm7"].limits
    np.testing.assert_allclose(lim.position_max, np.radians([170, 120, 170, 120, 170, 120, 175]), atol=1e-6)
    np.testing.assert_allclose(lim.torque, [176, 176, 110, 110, 110, 40, 40])
    assert robots["arm7"].dof == 7 and robots["arm7"].joint_names[0] == "joint1"


def test_fixed_joint_child_inertia_is_merged(tmp_path):
    body = LINKS + GOOD_JOINT + """
      <joint name="fix" type="fixed"><parent link="l1"/><child link="tip"/>
        <origin xyz="0.2 0 0" rpy="0 0 1"/></joint>
      <link name="tip"><inertial><origin xyz="0.05 0 0"/><mass value="0.5"/>
        <inertia ixx="0.001" ixy="0.0001" ixz="0" iyy="0.002" iyz="0" izz="0.003"/></inertial></link>"""
    p = write(tmp_path, body)
    r = Robot.from_urdf(p)
    model = pin.buildModelFromUrdf(str(p))
    model.gravity = pin.Motion(np.array([0.0, 0.0, -9.80665]), np.zeros(3))
    data = model.createData()
    for q in (np.array([0.3]), np.array([-0.7])):
        np.testing.assert_allclose(r.inverse_dynamics(q, [0.5], [1.2]), pin.rnea(model, data, q, np.array([0.5]), np.array([1.2])), atol=1e-12)
        pin.framesForwardKinematics(model, data, q)
        np.testing.assert_allclose(r.fk(q), data.oMf[model.getFrameId("tip")].homogeneous, atol=1e-12)


def test_continuous_and_prismatic_joints(tmp_path):
    body = """<link name="base"/><link name="a"/><link name="b"/>
      <joint name="c" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint>
      <joint name="p" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/>
        <limit lower="0" upper="0.5" velocity="1" effort="100"/></joint>"""
    r = Robot.from_urdf(write(tmp_path, body))
    assert r.joint_types == ("revolute", "prismatic")
    np.testing.assert_allclose(r.fk([np.pi / 2, 0.3])[:3, 3], [0.0, 0.3, 0.0], atol=1e-12)
    assert r.limits.position_max[0] == pytest.approx(2 * np.pi)
    assert not r.has_dynamics


def test_tip_selects_branch(tmp_path):
    body = LINKS + GOOD_JOINT + """<link name="side"/>
      <joint name="j2" type="revolute"><parent link="base"/><child link="side"/>
        <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>"""
    p = write(tmp_path, body)
    with pytest.raises(InvalidInput, match=r"is a tree with leaves \['l1', 'side'\]: pass `tip=`"):
        Robot.from_urdf(p)
    assert Robot.from_urdf(p, tip="l1").dof == 1


@pytest.mark.parametrize(
    ("body", "message"),
    [
        (LINKS + GOOD_JOINT.replace('xyz="0 0 0.1"', 'xyz="0 0"'),
         r"URDF <joint name='j1'> <origin>: `xyz` must be 3 finite numbers, got '0 0'"),
        (LINKS + GOOD_JOINT.replace('type="revolute"', 'type="floating"'),
         r"URDF <joint name='j1'>: unsupported `type` 'floating'; supported: revolute, continuous"),
        (LINKS + GOOD_JOINT.replace('<limit lower="-1" upper="1" velocity="2" effort="10"/>', ""),
         r"URDF <joint name='j1'>: a revolute joint needs <limit"),
        (LINKS + GOOD_JOINT.replace('child link="l1"', 'child link="nope"'),
         r"URDF <joint name='j1'>: refers to undefined link 'nope'"),
        (LINKS + GOOD_JOINT.replace('axis xyz="1 1 0"', 'axis xyz="0 0 0"'),
         r"URDF <joint name='j1'> <axis>: `xyz` must be non-zero"),
        (LINKS.replace('<mass value="1"/>', "") + GOOD_JOINT,
         r"URDF <link name='l1'> <inertial>: missing <mass value=...>"),
        (LINKS + GOOD_JOINT.replace('lower="-1"', 'lower="2"'),
         r"`lower` 2\.0 must be < `upper` 1\.0"),
    ],
)
def test_malformed_urdf_names_the_element(tmp_path, body, message):
    with pytest.raises(InvalidInput, match=message):
        Robot.from_urdf(write(tmp_path, body))


def test_not_xml_and_missing_file(tmp_path):
    p = tmp_path / "bad.urdf"
    p.write_text("<robot><link name='a'></robot>")
    with pytest.raises(InvalidInput, match=r"is not well-formed XML: .*\(line 1, column"):
        Robot.from_urdf(p)
    with pytest.raises(InvalidInput, match="URDF file not found"):
        Robot.from_urdf(tmp_path / "missing.urdf")


def test_load_arm7_by_name():
    assert load_robot("arm7").name == "arm7"


# --- real URDFs (example-robot-data) and the default tip --------------------------------



def _pin_q(model, names, q):
    """A pinocchio configuration with our joints set by name (others, e.g. fingers, at 0)."""
    full = pin.neutral(model)
    for name, v in zip(names, q, strict=True):
        full[model.joints[model.getJointId(name)].idx_q] = v
    return full


@pytest.mark.parametrize(("relative", "tip", "dof"), [
    ("ur_description/urdf/ur5_robot.urdf", "tool0", 6),
    ("panda_description/urdf/panda.urdf", "panda_link8", 7),
])
def test_example_robot_data_arms_match_pinocchio(relative, tip, dof):
    """Issue 10 #7: the Panda's <mimic> finger joint (off the chain) no longer breaks loading;
    the tip defaults to the obvious tool frame (tool0, *_link8); FK equals pinocchio's reader."""
    path = erd_urdf(relative)
    default = Robot.from_urdf(path)                 # tip omitted
    explicit = Robot.from_urdf(path, tip=tip)
    assert default.dof == explicit.dof == dof
    model = pin.buildModelFromUrdf(str(path))
    data = model.createData()
    fid = model.getFrameId(tip)
    for q in random_q(explicit, 20, seed=5):
        pin.framesForwardKinematics(model, data, _pin_q(model, explicit.joint_names, q))
        np.testing.assert_allclose(explicit.fk(q), data.oMf[fid].homogeneous, atol=1e-12)
        np.testing.assert_array_equal(default.fk(q), explicit.fk(q))


def test_ur5_urdf_dynamics_match_pinocchio():
    """Nothing hangs below tool0 with mass, so the chain's RNEA equals pinocchio's whole model."""
    path = erd_urdf("ur_description/urdf/ur5_robot.urdf")
    r = Robot.from_urdf(path)
    model = pin.buildModelFromUrdf(str(path))
    model.gravity = pin.Motion(np.array([0.0, 0.0, -9.80665]), np.zeros(3))
    data = model.createData()
    rng = np.random.default_rng(8)
    for q in random_q(r, 10, seed=9):
        v, a = rng.normal(size=(2, 6))
        np.testing.assert_allclose(r.inverse_dynamics(q, v, a), pin.rnea(model, data, q, v, a), atol=1e-9)


def test_mimic_joint_on_the_chain_is_still_refused(tmp_path):
    body = LINKS + GOOD_JOINT.replace("</joint>", '<mimic joint="j0"/></joint>')
    with pytest.raises(InvalidInput, match=r"<joint name='j1'>: <mimic> joints are not supported on the chain to `tip` 'l1'"):
        Robot.from_urdf(write(tmp_path, body))


def test_off_chain_joints_of_any_kind_are_ignored(tmp_path):
    """A floating sensor, a mimic finger without <limit>: both off the chain to tool0."""
    body = LINKS + GOOD_JOINT + """<link name="tool0"/><link name="cam"/><link name="finger"/>
      <joint name="t" type="fixed"><parent link="l1"/><child link="tool0"/><origin xyz="0 0 0.2"/></joint>
      <joint name="c" type="floating"><parent link="base"/><child link="cam"/></joint>
      <joint name="f" type="prismatic"><parent link="l1"/><child link="finger"/><mimic joint="j1"/></joint>"""
    r = Robot.from_urdf(write(tmp_path, body))
    assert r.dof == 1 and r.joint_names == ("j1",)
    np.testing.assert_allclose(r.fk([0.0])[:3, 3], Robot.from_urdf(write(tmp_path, body), tip="tool0").fk([0.0])[:3, 3])


def test_two_link_urdf_written_here_matches_dh_and_picks_deepest_leaf(tmp_path):
    """A planar 2-link arm (links 0.4 m): FK equals the planar2r DH model; the deepest leaf
    ('hand', below 'l2') is the tip although the tree also has a shallow leaf ('marker')."""
    body = """<link name="base"/><link name="l1"/><link name="l2"/><link name="hand"/><link name="marker"/>
      <joint name="a" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
        <limit lower="-3" upper="3" velocity="2" effort="20"/></joint>
      <joint name="b" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.4 0 0"/>
        <axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="2" effort="20"/></joint>
      <joint name="h" type="fixed"><parent link="l2"/><child link="hand"/><origin xyz="0.4 0 0"/></joint>
      <joint name="m" type="fixed"><parent link="base"/><child link="marker"/></joint>"""
    r = Robot.from_urdf(write(tmp_path, body))
    dh = load_robot("planar2r")
    Q = random_q(dh, 30, seed=3)
    np.testing.assert_allclose(r.fk(Q), dh.fk(Q), atol=1e-12)


def test_no_obvious_tip_lists_the_leaves_on_one_line(tmp_path):
    body = LINKS + GOOD_JOINT + """<link name="side"/>
      <joint name="j2" type="revolute"><parent link="base"/><child link="side"/>
        <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>"""
    with pytest.raises(InvalidInput) as exc:
        Robot.from_urdf(write(tmp_path, body))
    assert "\n" not in str(exc.value) and "['l1', 'side']" in str(exc.value)


def test_load_robot_takes_a_name_or_a_urdf_path(tmp_path):
    assert load_robot("puma560").name == "puma560" and load_robot("arm7").dof == 7
    panda = load_robot(erd_urdf("panda_description/urdf/panda.urdf"), tip="panda_link8")
    assert panda.name == "panda" and panda.dof == 7
    assert load_robot(str(bundled_urdf("arm7.urdf")), name="mine").name == "mine"
    with pytest.raises(InvalidInput, match=r"unknown robot 'nope': not a built-in model \(puma560, .*arm7\) and no such URDF file"):
        load_robot("nope")
    with pytest.raises(InvalidInput, match="`tip` and `name` apply to URDF files"):
        load_robot("ur5", tip="tool0")
    with pytest.raises(InvalidInput, match=r"no such URDF file 'my.urdf' \(relative paths start at .*\); "
                                           r"a built-in model is one of: puma560, .*arm7"):
        load_robot("my.urdf")
    with pytest.raises(InvalidInput, match="`source` must be a robot name or a URDF path, got int"):
        load_robot(5)


def test_robot_names_are_the_built_in_models():
    """The light list of names the CLI's help reads is the list of models the loader builds."""
    from motionstack.robot import ROBOT_NAMES
    from motionstack.robot.builtin_models import _BUILDERS

    assert tuple(_BUILDERS) == ROBOT_NAMES
