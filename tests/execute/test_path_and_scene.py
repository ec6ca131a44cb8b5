"""Planned paths executed like program motions, and a scene beside a run (issue 13)."""

import json
from pathlib import Path

import numpy as np
import pytest

from motionstack import InvalidInput, LimitViolation, ProgramError
from motionstack.cli import main
from motionstack.execute import (
    CollisionWatch,
    ExecutionSettings,
    PathMotion,
    execute_instructions,
    execute_path,
    read_run_scene,
    run_program_file,
)
from motionstack.io import load_scene
from motionstack.limits import JointLimits
from motionstack.plan import CBox, Scene, WBox, make_checker, plan
from motionstack.program import instructions as ins
from motionstack.robot import load_robot

ROOT = Path(__file__).resolve().parents[2]
PROGRAMS = ROOT / "examples" / "programs"
UR5_SCENE = ROOT / "examples" / "scenes" / "ur5_boxes.yaml"
PUMA = load_robot("puma560")
NO_SIM = ExecutionSettings(simulate=False)


def _box(centre, size=0.05):
    T = np.eye(4)
    T[:3, 3] = centre
    return WBox(T, [size, size, size])


@pytest.fixture(scope="module")
def pack_run():
    return run_program_file(PUMA, PROGRAMS / "pack.pdl", settings=NO_SIM)


@pytest.fixture(scope="module")
def ur5_plan():
    scene = load_scene(UR5_SCENE)
    return scene, plan(scene, planner="rrt-connect", seed=1, time_limit=10.0)


# --- planned paths as motions ----------------------------------------------------------------


def test_planned_path_runs_through_the_pipeline(ur5_plan):
    scene, res = ur5_plan
    out = execute_path(scene.robot, res, scene=scene)
    assert [(e.kind, e.detail.get("motion")) for e in out.events] == [("move_start", "path"), ("move_end", "path")]
    assert out.peak_fraction("velocity") <= 1 + 1e-9 and out.peak_fraction("acceleration") <= 1 + 1e-9
    assert out.peak_fraction("torque") <= 1
    assert 0 < out.tracking_error["max"] < 1e-2                      # the controller simulation ran
    # stop-and-go on the certified polyline: every 1 ms sample lies on one of its straight edges
    W = res.path
    q = out.samples.q
    off = np.full(len(q), np.inf)
    for a, b in zip(W[:-1], W[1:], strict=True):
        u = np.clip((q - a) @ (b - a) / ((b - a) @ (b - a)), 0.0, 1.0)
        off = np.minimum(off, np.linalg.norm(q - (a + u[:, None] * (b - a)), axis=1))
    assert off.max() < 1e-9
    np.testing.assert_allclose(q[0], W[0], atol=1e-12)
    np.testing.assert_allclose(q[-1], W[-1], atol=1e-9)
    # and it is free at every sample (the checker agrees with the run's verdict)
    assert make_checker(scene).distances(q).min() > 0


def test_straight_path_through_the_post_is_a_located_contact(ur5_plan):
    scene, _ = ur5_plan
    with pytest.raises(ProgramError) as info:
        execute_path(scene.robot, [scene.start, scene.goal], scene=scene, source=ins.SourceRef(7, 2))
    text = str(info.value)
    assert (info.value.location.line, info.value.location.column) == (7, 2) and "collision at t = " in text
    assert "robot body 'link" in text and "obstacle 1 (box at [-0.45, 0.0, 0.25])" in text
    assert execute_path(scene.robot, [scene.start, scene.goal], settings=NO_SIM).duration > 0  # no scene: free to go


def test_path_must_start_where_the_robot_stands(ur5_plan):
    scene, res = ur5_plan
    with pytest.raises(InvalidInput, match=r"starts 0\.9 rad away .*\(joint 1: 0\.9 against 0\)") as info:
        execute_path(scene.robot, res, start="home", settings=NO_SIM)
    assert not isinstance(info.value, ProgramError)  # a path from no program: no invented line
    with pytest.raises(InvalidInput, match="6 joints"):
        execute_path(scene.robot, [[0.0, 0.0], [1.0, 1.0]], settings=NO_SIM)
    with pytest.raises(InvalidInput, match=r"`waypoints\[0, 1\]` must be finite"):
        PathMotion([[0.0, np.nan]])
    with pytest.raises(InvalidInput, match="`speed_override`"):
        PathMotion([[0.0], [1.0]], speed_override=1.5)


def test_path_motion_between_program_motions_and_retimed_for_torque():
    qa = np.array([0.0, -0.5, 0.3, 0.0, 0.8, 0.0])
    path = np.array([qa, [0.9, -0.5, 0.3, 0.0, 0.8, 0.0], [0.9, -0.2, 0.1, 0.2, 0.9, 0.0]])

    def factory(clock):
        yield ins.Move("joint", ins.JointTarget(qa, name="a"), ins.SourceRef(2))
        yield PathMotion(path, source=ins.SourceRef(3), label="around")
        yield ins.Move("joint", ins.JointTarget(qa, name="a"), ins.SourceRef(4))

    weak = PUMA.with_limits(JointLimits(torque=[0.1 * 97.6, 186.4, 89.4, 24.2, 20.1, 21.3]))
    res = execute_instructions(weak, factory, settings=NO_SIM, start=np.zeros(6))
    assert [s.kind for s in res.segments] == ["joint", "path", "joint"]
    path_seg = res.segments[1]
    k = np.searchsorted(res.samples.t, [path_seg.t0, path_seg.t1])
    np.testing.assert_allclose(res.samples.q[k[1]], path[-1], atol=1e-6)
    assert "path" in {e.detail["motion"] for e in res.events if e.kind == "retime"}
    tau = weak.inverse_dynamics(res.samples.q, res.samples.qd, res.samples.qdd)
    assert np.max(np.abs(tau) / weak.limits.torque) <= 1.0
    with pytest.raises(ProgramError) as info:
        execute_instructions(weak, factory, settings=ExecutionSettings(simulate=False, dynamics="check"),
                             start=np.zeros(6))
    assert isinstance(info.value, LimitViolation)
    assert info.value.location.line in (2, 3, 4) and "torque" in str(info.value)


# --- a scene beside a run --------------------------------------------------------------------


def test_box_on_the_pack_path_is_the_first_contact(pack_run):
    seg = pack_run.segments[1]                                  # line 12: home → feeder
    assert seg.source.line == 12
    k = int(round((seg.t0 + 0.5 * seg.duration) / 1e-3))
    wrist = PUMA.joint_origins(pack_run.samples.q[k])[4]
    start_wrist = PUMA.joint_origins(pack_run.samples.q[0])[4]
    assert np.linalg.norm(start_wrist - wrist) > 0.2               # nowhere near it at the start
    scene = Scene.arm(PUMA, [_box(wrist)], PUMA.home, PUMA.home, name="cell")
    with pytest.raises(ProgramError) as info:
        run_program_file(PUMA, PROGRAMS / "pack.pdl", settings=NO_SIM, scene=scene)
    err = info.value
    t = float(str(err).split("collision at t = ")[1].split(" s")[0])
    assert err.location.line == 12 and seg.t0 <= t <= seg.t0 + 0.5 * seg.duration + 1e-3
    assert "robot body 'link" in str(err) and "obstacle 1 (box at" in str(err) and "'cell'" in str(err)
    # the sample just before the reported time is free, the one at it is not
    checker = make_checker(scene)
    n = int(round(t / 1e-3))
    d = checker.distances(pack_run.samples.q[n - 1:n + 1]).min(axis=1)
    assert d[0] > 0 >= d[1]


def test_scene_far_away_changes_nothing(pack_run):
    far = Scene.arm(PUMA, [_box([3.0, 3.0, 3.0], 0.2)], PUMA.home, PUMA.home)
    res = run_program_file(PUMA, PROGRAMS / "pack.pdl", settings=NO_SIM, scene=far)
    np.testing.assert_array_equal(res.samples.q, pack_run.samples.q)
    assert res.events == pack_run.events


def test_cspace_scene_forbids_joint_values(pack_run):
    q = pack_run.samples.q[int(round(2.5 / 1e-3))]              # during line 16 (→ table)
    box = CBox(q - 0.02, q + 0.02)
    bounds = np.column_stack([PUMA.limits.position_min, PUMA.limits.position_max])
    scene = Scene(bounds=bounds, obstacles=(box,), start=PUMA.home, goal=PUMA.home, name="forbidden")
    with pytest.raises(ProgramError) as info:
        run_program_file(PUMA, PROGRAMS / "pack.pdl", settings=NO_SIM, scene=scene)
    assert info.value.location.line == 16 and "the configuration touches obstacle 1 (box)" in str(info.value)


def test_scene_for_another_robot_is_refused(tmp_path):
    with pytest.raises(InvalidInput, match="is for ur5 .* the run's robot is puma560"):
        CollisionWatch(PUMA, load_scene(UR5_SCENE))
    nameless = tmp_path / "cell.yaml"
    nameless.write_text("obstacles:\n  - box: {center: [3, 3, 3], size: [0.1, 0.1, 0.1]}\n")
    scene = read_run_scene(PUMA, nameless, robot_name="puma560")
    assert scene.robot.name == "puma560" and len(scene.obstacles) == 1
    with pytest.raises(InvalidInput, match="names no robot"):
        read_run_scene(PUMA, nameless)


def _main(args):
    with pytest.raises(SystemExit) as info:
        main(args)
    return info.value.code


def test_cli_run_scene(tmp_path, capsys, pack_run):
    seg = pack_run.segments[1]
    wrist = PUMA.joint_origins(pack_run.samples.q[int(round((seg.t0 + 0.5 * seg.duration) / 1e-3))])[4]
    hit = tmp_path / "hit.yaml"
    hit.write_text(f"obstacles:\n  - box: {{center: {wrist.tolist()}, size: [0.05, 0.05, 0.05]}}\n")
    far = tmp_path / "far.yaml"
    far.write_text("robot: puma560\nobstacles:\n  - sphere: {center: [3, 3, 3], radius: 0.2}\n")
    base = ["run", str(PROGRAMS / "pack.pdl"), "--no-sim"]
    assert _main([*base, "--scene", str(far), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["duration"] == pytest.approx(pack_run.duration)
    assert _main([*base, "--scene", str(hit)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "collision at t = " in err and "line 12" in err
    assert _main([*base, "--scene", str(UR5_SCENE)]) == 2
    assert "is for ur5" in capsys.readouterr().err


def test_certified_samples_agree_with_every_distance(pack_run):
    """The anchors + motion bound decide every sample as computing each distance would, with fewer queries."""
    seg = pack_run.segments[1]
    wrist = PUMA.joint_origins(pack_run.samples.q[int(round((seg.t0 + 0.5 * seg.duration) / 1e-3))])[4]
    near = Scene.arm(PUMA, [_box(wrist + [0.0, -0.2, 0.0])], PUMA.home, PUMA.home)   # a near miss
    watch = CollisionWatch(PUMA, near)
    Q = pack_run.samples.q
    decided = watch._block(Q)
    exact = make_checker(near).distances(Q).min(axis=1)
    assert 0 < exact.min() < 0.05                              # free, but within 5 cm
    known = np.isfinite(decided)
    np.testing.assert_allclose(decided[known], exact[known], atol=1e-5)   # coal: ~1e-6 m, warm-started
    assert np.all(exact[~known] > 0) and (~known).sum() > len(Q) // 2
    assert watch.queries < len(Q)
