"""A URDF robot's dynamics are those of the whole URDF, not of the bare root→tip chain.

The hand and fingers past the Panda's flange, the Z1's gripper, the head, the other arm
and the mobile base of TIAGo and PR2 ride on the chain with their joints held still: the
reference is pinocchio's model of the *whole* URDF with those joints at the same values
and at rest, whose torques on the chain joints are the chain's whole-robot torques.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from robot_samples import erd_urdf

from motionstack.errors import InvalidInput
from motionstack.robot import Robot
from motionstack.robot.urdf import read_urdf

TOL = 1e-9  # N·m
GRAVITY = 9.80665


def _load(path: Path, tip: str, locked: dict | None = None) -> Robot:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # assumed acceleration limits
        return Robot.from_urdf(path, tip=tip, locked=locked)


def _set(model: pin.Model, q: np.ndarray, name: str, value: float) -> None:
    joint = model.joints[model.getJointId(name)]
    if joint.nq == 1:
        q[joint.idx_q] = value
    else:  # a continuous joint: (cos, sin)
        q[joint.idx_q: joint.idx_q + 2] = np.cos(value), np.sin(value)


class WholeModel:
    """Pinocchio's model of the whole URDF, off-chain joints held at ``held`` and at rest."""

    def __init__(self, path: Path, robot: Robot, held: dict[str, float]) -> None:
        self.model = pin.buildModelFromUrdf(str(path))
        self.model.gravity = pin.Motion(np.array([0.0, 0.0, -GRAVITY]), np.zeros(3))
        self.data = self.model.createData()
        self.names = robot.joint_names
        self.held = held
        self.idx = [self.model.joints[self.model.getJointId(n)].idx_v for n in self.names]

    def state(self, q, qd, qdd):
        qf, vf, af = pin.neutral(self.model), np.zeros(self.model.nv), np.zeros(self.model.nv)
        for name, value in self.held.items():
            _set(self.model, qf, name, value)
        for name, a, b, c in zip(self.names, q, qd, qdd, strict=True):
            _set(self.model, qf, name, a)
            i = self.model.joints[self.model.getJointId(name)].idx_v
            vf[i], af[i] = b, c
        return qf, vf, af

    def gravity(self, q):
        qf, _, _ = self.state(q, q * 0, q * 0)
        return pin.computeGeneralizedGravity(self.model, self.data, qf)[self.idx]

    def inverse_dynamics(self, q, qd, qdd):
        return pin.rnea(self.model, self.data, *self.state(q, qd, qdd))[self.idx]

    def mass_matrix(self, q):
        qf, _, _ = self.state(q, q * 0, q * 0)
        M = pin.crba(self.model, self.data, qf)
        M = np.triu(M) + np.triu(M, 1).T
        return M[np.ix_(self.idx, self.idx)]


ROBOTS = [
    ("panda_description/urdf/panda.urdf", "panda_link8", None),                 # hand and fingers past the tip
    ("z1_description/urdf/z1.urdf", "link06", None),                            # the gripper past the flange
    ("z1_description/urdf/z1.urdf", "link06", {"jointGripper": -0.8}),          # … held open
    ("tiago_description/robots/tiago.urdf", "arm_tool_link", None),             # torso + arm; head, base, hand
    ("pr2_description/urdf/pr2.urdf", "r_gripper_palm_link", {"l_shoulder_lift_joint": 0.5}),  # the other arm
]


def _states(robot: Robot, n: int, seed: int):
    rng = np.random.default_rng(seed)
    lo, hi = np.maximum(robot.limits.position_min, -3.0), np.minimum(robot.limits.position_max, 3.0)
    for _ in range(n):
        yield rng.uniform(lo, hi), rng.uniform(-1.0, 1.0, robot.dof), rng.uniform(-2.0, 2.0, robot.dof)


@pytest.mark.parametrize(("relative", "tip", "locked"), ROBOTS, ids=lambda v: str(v))
def test_dynamics_equal_pinocchios_whole_urdf_model(relative, tip, locked):
    path = erd_urdf(relative)
    robot = _load(path, tip, locked)
    held = dict(read_urdf(path, tip=tip, locked=locked).held)
    for name, value in (locked or {}).items():
        assert held[name] == value
    ref = WholeModel(path, robot, held)
    for q, qd, qdd in _states(robot, 8, seed=1):
        np.testing.assert_allclose(robot.gravity(q), ref.gravity(q), atol=TOL, rtol=0)
        np.testing.assert_allclose(robot.inverse_dynamics(q, qd, qdd), ref.inverse_dynamics(q, qd, qdd),
                                   atol=TOL, rtol=0)
        np.testing.assert_allclose(robot.mass_matrix(q), ref.mass_matrix(q), atol=TOL, rtol=0)


def test_the_attached_bodies_are_what_changes_the_torques():
    """Holding the Z1's gripper open moves its mass (the torques change); the Panda carries all its bodies."""
    path = erd_urdf("z1_description/urdf/z1.urdf")
    closed, opened = _load(path, "link06"), _load(path, "link06", {"jointGripper": -1.5})
    q = np.array([0.0, 1.0, -1.0, 0.3, 0.0, 0.0])
    assert not np.allclose(closed.gravity(q), opened.gravity(q), atol=1e-6)
    panda = erd_urdf("panda_description/urdf/panda.urdf")
    def carried(tip):
        return sum(li.mass for li in read_urdf(panda, tip=tip).inertias if li is not None)
    whole = pin.buildModelFromUrdf(str(panda))
    # every body but the fixed base's, whichever link of the hand is the tip
    assert carried("panda_link8") == pytest.approx(carried("panda_hand"))
    assert carried("panda_link8") == pytest.approx(sum(whole.inertias[i].mass for i in range(1, whole.njoints)))


def _arm_with_gripper(tmp_path, extra: str) -> Path:
    body = f"""<robot name="g">
      <link name="base"/><link name="l1"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"/></inertial></link>
      <link name="tool0"/>
      <link name="finger"><inertial><mass value="0.2"/><origin xyz="0 0 0.05"/>
        <inertia ixx="0.001" iyy="0.001" izz="0.001"/></inertial></link>
      <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 1 0"/>
        <limit lower="-3" upper="3" velocity="2" effort="20"/></joint>
      <joint name="t" type="fixed"><parent link="l1"/><child link="tool0"/><origin xyz="0.5 0 0"/></joint>
      {extra}
    </robot>"""
    path = tmp_path / "g.urdf"
    path.write_text(body)
    return path


FINGER = """<joint name="f" type="prismatic"><parent link="tool0"/><child link="finger"/><axis xyz="1 0 0"/>
        <limit lower="0" upper="0.04" velocity="0.1" effort="10"/></joint>"""


def test_a_locked_finger_is_carried_where_it_is_held(tmp_path):
    """The finger (0.2 kg, 0.05 m above its joint) slides along x: gravity on j1 follows it."""
    path = _arm_with_gripper(tmp_path, FINGER)
    for x in (0.0, 0.04):
        robot = _load(path, "tool0", {"f": x} if x else None)
        # j1 turns about +y and the arm lies along +x at q = 0, so a body at x_i has
        # V = m_i g (−x_i sin q + …) and ∂V/∂q = −m_i g x_i; link 1's mass sits on the axis
        assert robot.gravity([0.0])[0] == pytest.approx(-0.2 * GRAVITY * (0.5 + x), abs=1e-12)


@pytest.mark.parametrize(("locked", "message"), [
    ({"nope": 0.0}, "is not a joint"),
    ({"j1": 0.0}, "joint of the arm's chain"),
    ({"f": 0.5}, "outside the joint's range"),
    ({"f": float("nan")}, "finite number"),
    ({"t": 0.0}, "joint of the arm's chain"),
])
def test_bad_locked_values_are_refused_by_name(tmp_path, locked, message):
    path = _arm_with_gripper(tmp_path, FINGER)
    with pytest.raises(InvalidInput, match=message):
        _load(path, "tool0", locked)


def test_a_heavy_finger_that_mimics_an_arm_joint_is_refused(tmp_path):
    mimic = FINGER.replace('<axis xyz="1 0 0"/>', '<axis xyz="1 0 0"/><mimic joint="j1"/>')
    with pytest.raises(InvalidInput, match="mimics 'j1'"):
        _load(_arm_with_gripper(tmp_path, mimic), "tool0")


def _ur5_with_part(tmp_path, xyz: str, rpy: str = "0 0 0") -> tuple[Path, Path]:
    """The UR5 URDF, and a copy whose tool0 carries a fixed 'part' link (2 kg, off-centre)."""
    src = erd_urdf("ur_description/urdf/ur5_robot.urdf")
    text = src.read_text()
    part = f"""<link name="part"><inertial><origin xyz="0.01 -0.02 0.05"/><mass value="2.0"/>
        <inertia ixx="0.004" iyy="0.005" izz="0.003" ixy="0.0005" ixz="0.0" iyz="0.0002"/></inertial></link>
      <joint name="part_joint" type="fixed"><parent link="tool0"/><child link="part"/>
        <origin xyz="{xyz}" rpy="{rpy}"/></joint>
    </robot>"""
    with_part = tmp_path / "ur5_part.urdf"
    with_part.write_text(text[: text.rindex("</robot>")] + part)
    return src, with_part


PART = {"mass": 2.0, "com": (0.01, -0.02, 0.05),
        "inertia": [[0.004, 0.0005, 0.0], [0.0005, 0.005, 0.0002], [0.0, 0.0002, 0.003]]}


def _same_dynamics(a: Robot, b: Robot) -> None:
    for q, qd, qdd in _states(a, 6, seed=3):
        np.testing.assert_allclose(a.gravity(q), b.gravity(q), atol=TOL, rtol=0)
        np.testing.assert_allclose(a.inverse_dynamics(q, qd, qdd), b.inverse_dynamics(q, qd, qdd), atol=TOL, rtol=0)
        np.testing.assert_allclose(a.mass_matrix(q), b.mass_matrix(q), atol=TOL, rtol=0)


def test_a_payload_is_the_same_as_a_body_appended_at_the_tcp(tmp_path):
    bare, with_part = _ur5_with_part(tmp_path, "0 0 0")
    _same_dynamics(_load(bare, "tool0").with_payload(PART["mass"], com=PART["com"], inertia=PART["inertia"]),
                   _load(with_part, "tool0"))


def test_a_payload_follows_the_tcp_of_a_tool(tmp_path):
    """A payload given in the TCP frame of a tool 0.1 m out and turned 90° about z."""
    bare, with_part = _ur5_with_part(tmp_path, "0 0 0.1", "0 0 1.5707963267948966")
    T = np.eye(4)
    T[:3, :3] = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    T[2, 3] = 0.1
    tooled = _load(bare, "tool0").with_tool(T)
    _same_dynamics(tooled.with_payload(PART["mass"], com=PART["com"], inertia=PART["inertia"]),
                   _load(with_part, "tool0").with_tool(T))
    assert tooled.with_payload(2.0).payload.mass == 2.0 and tooled.with_payload(0.0).payload is None


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"mass": -1.0}, "mass"),
    ({"mass": float("nan")}, "mass"),
    ({"mass": 1.0, "com": (0.0, 0.0)}, "com"),
    ({"mass": 1.0, "inertia": [[1.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]}, "symmetric"),
    ({"mass": 1.0, "inertia": np.diag([1.0, -1.0, 1.0])}, "positive semi-definite"),
])
def test_bad_payloads_are_refused(kwargs, message):
    from motionstack.robot import load_robot

    with pytest.raises(InvalidInput, match=message):
        load_robot("puma560").with_payload(**kwargs)


def test_a_payload_needs_an_inertial_model():
    from motionstack.robot import load_robot

    with pytest.raises(InvalidInput, match="no inertial model"):
        load_robot("scara").with_payload(1.0)
