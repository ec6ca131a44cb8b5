"""An arm among workspace obstacles: coal distances, the Lipschitz motion bound, planning and
timing end to end (issue 13)."""

import numpy as np
import pytest
from plan_scenes import SCENES

from motionstack import JointLimits
from motionstack.io import load_scene
from motionstack.plan import PlanStatus, Problem, Scene, WBox, WSphere, plan, pose_from_xyz_rpy
from motionstack.plan.benchmark_scenes import ur5_scene
from motionstack.robot import load_robot

LIMIT_RTOL = 1e-9


@pytest.fixture(scope="module")
def scene():
    return ur5_scene()


def test_sphere_distance_matches_geometry():
    """A planar 2R arm (capsules r = 0.05 along its links) and a ball on the x axis."""
    arm = load_robot("planar2r")
    s = Scene.arm(arm, [WSphere([1.2, 0.0, 0.0], 0.1)], [0.0, 0.0], [0.5, 0.5], link_radius=0.05)
    v = Problem(s, seed=0, time_limit=1).validity
    d = v.distances(np.array([[0.0, 0.0]]))
    # the tip of link 2 is at x = 0.8: gap to the ball surface 1.2 − 0.1 − 0.8 − 0.05
    assert d.min() == pytest.approx(0.25, abs=1e-9)


def test_motion_bound_covers_real_displacement(scene):
    """Σ|Δq_i|·R_bi bounds the largest displacement of every capsule's points (FK sampled)."""
    p = Problem(scene, seed=0, time_limit=1)
    ch = p.checker
    rng = np.random.default_rng(0)
    qa = rng.uniform(-np.pi, np.pi, (30, 6))
    qb = qa + rng.uniform(-0.3, 0.3, (30, 6))
    bound = ch.motion_bound(qb - qa)
    for n in range(30):
        for s in np.linspace(0, 1, 6):
            q = qa[n] + s * (qb[n] - qa[n])
            for b, ((_, Ta, geo), (_, Tq, _)) in enumerate(zip(ch.body_poses(qa[n]), ch.body_poses(q), strict=True)):
                ends = np.array([[0, 0, -geo.halfLength, 1], [0, 0, geo.halfLength, 1]]).T
                moved = np.linalg.norm((Tq @ ends - Ta @ ends)[:3], axis=0).max()
                assert moved <= s * bound[n, b] + 1e-12


def test_ur5_planned_timed_and_verified(scene):
    res = plan(scene, planner="rrt-connect", seed=1, time_limit=20.0)
    assert res.status is PlanStatus.EXACT, res.reason
    assert res.clearance > 0.0
    robot = scene.robot
    lim = JointLimits(velocity=robot.limits.velocity, acceleration=robot.limits.acceleration, jerk=np.full(6, 100.0))
    traj = res.to_trajectory(limits=lim)
    t = np.arange(0.0, traj.duration, 1e-3)
    s = traj.sample(t)
    assert np.all(np.abs(s.qd) <= lim.velocity * (1 + LIMIT_RTOL))
    assert np.all(np.abs(s.qdd) <= lim.acceleration * (1 + LIMIT_RTOL))
    assert np.all(np.abs(s.qddd) <= lim.jerk * (1 + LIMIT_RTOL))
    np.testing.assert_allclose(s.q[0], scene.start, atol=1e-12)
    np.testing.assert_allclose(traj.sample(traj.duration).q[0], scene.goal, atol=1e-9)
    # every 1 ms sample keeps the certified clearance (the motion stays on the polyline)
    v = Problem(scene, seed=0, time_limit=1).validity
    assert v.clearance(s.q[::10]).min() >= res.clearance - 1e-9
    # without jerk limits: trapezoidal edges, same path
    traj2 = res.to_trajectory(robot=robot)
    assert traj2.duration <= traj.duration + 1e-9


def test_ur5_scene_file_is_the_benchmark_scene(scene):
    s = load_scene(SCENES / "ur5_boxes.yaml")
    np.testing.assert_allclose(s.start, scene.start)
    np.testing.assert_allclose(s.goal, scene.goal)
    assert len(s.obstacles) == 2 and s.robot.name == "ur5" and s.link_radius == 0.04


def test_arm_in_collision_is_infeasible():
    robot = load_robot("ur5")
    box = WBox(pose_from_xyz_rpy("box", [0.0, 0.0, 0.1]), [0.3, 0.3, 0.3])   # around the base and shoulder
    s = Scene.arm(robot, [box], np.zeros(6), np.full(6, 0.5), bounds=np.tile([-np.pi, np.pi], (6, 1)))
    res = plan(s, seed=0, time_limit=1.0)
    assert res.status is PlanStatus.INFEASIBLE and "start" in res.reason


def test_mesh_obstacle_distance(tmp_path):
    """An STL cube of edge 0.1 m at x = 1.2: 0.3 m from the tip capsule of a stretched 2R arm."""
    import itertools

    v = np.array(list(itertools.product([-0.05, 0.05], repeat=3)))
    faces = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1), (2, 3, 7), (2, 7, 6),
             (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    lines = ["solid cube"]
    for f in faces:
        lines += [" facet normal 0 0 0", "  outer loop", *(f"   vertex {x:g} {y:g} {z:g}" for x, y, z in v[list(f)]),
                  "  endloop", " endfacet"]
    stl = tmp_path / "cube.stl"
    stl.write_text("\n".join(lines + ["endsolid cube"]) + "\n")
    from motionstack.plan import WMesh

    s = Scene.arm(load_robot("planar2r"), [WMesh(stl, pose_from_xyz_rpy("m", [1.2, 0.0, 0.0]))], [0.0, 0.0], [0.5, 0.5],
                  link_radius=0.05)
    d = Problem(s, seed=0, time_limit=1).validity.distances(np.array([[0.0, 0.0]]))
    assert d.min() == pytest.approx(0.30, abs=1e-9)
