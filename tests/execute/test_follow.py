"""Following Cartesian trajectories with a robot: IK at 10 ms, micro-interpolation at 1 ms."""

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from motionstack import InvalidInput, LimitViolation, Singularity, Unreachable
from motionstack.cartesian import Arc, Line, SlerpInterpolation, Stationary, plan_pose_trajectory
from motionstack.cli import app
from motionstack.execute import follow, micro_interpolate
from motionstack.limits import CartesianLimits
from motionstack.robot import load_robot

PUMA = load_robot("puma560")
Q_START = np.array([0.1, -0.6, 0.3, 0.2, 0.9, 0.1])
LIM = CartesianLimits(linear_velocity=0.25, linear_acceleration=1.0, linear_jerk=10.0,
                      angular_velocity=1.0, angular_acceleration=3.0)


def line_move(offset, rot=None):
    T0 = PUMA.fk(Q_START)
    T1 = T0.copy()
    T1[:3, 3] += offset
    if rot is not None:
        T1[:3, :3] = rot @ T0[:3, :3]
    return T0, T1, plan_pose_trajectory(Line(T0[:3, 3], T1[:3, 3]), SlerpInterpolation(T0[:3, :3], T1[:3, :3]), LIM)


def test_puma_line_at_1ms_stays_on_the_line():
    """Issue 5: a puma560 straight line sampled at 1 ms deviates from the line by < 0.1 mm."""
    T0, T1, pt = line_move([0.1, 0.15, -0.1])
    res = follow(PUMA, pt, q0=Q_START)
    assert res.max_path_deviation < 1e-4
    p = PUMA.fk(res.samples.q)[:, :3, 3]
    d = T1[:3, 3] - T0[:3, 3]
    d /= np.linalg.norm(d)
    off_line = np.linalg.norm(np.cross(p - T0[:3, 3], d), axis=1)
    assert np.max(off_line) < 1e-4
    np.testing.assert_allclose(res.samples.q[0], Q_START, atol=1e-9)
    assert res.config == str(PUMA.configuration(Q_START))
    # joint velocities are continuous: no jump between consecutive 1 ms samples beyond a̅·dt
    dqd = np.abs(np.diff(res.samples.qd, axis=0))
    assert np.max(dqd) <= np.max(np.abs(res.samples.qdd)) * 1e-3 * 1.01 + 1e-12
    fractions = res.report.peak_fractions()
    assert fractions["velocity"].max() <= 1.0 and fractions["acceleration"].max() <= 1.0
    assert res.samples.t[1] - res.samples.t[0] == pytest.approx(1e-3)
    assert res.t_generator[1] == pytest.approx(1e-2)


def test_arc_is_followed_within_tolerance():
    T0 = PUMA.fk(Q_START)
    c = T0[:3, 3]
    arc = Arc.through(c, c + [0.08, 0.02, -0.04], c + [0.1, 0.15, -0.1])
    pt = plan_pose_trajectory(arc, SlerpInterpolation(T0[:3, :3], T0[:3, :3]), LIM)
    res = follow(PUMA, pt, q0=Q_START)
    assert res.max_path_deviation < 1e-4
    assert res.max_orientation_deviation < 1e-4


def test_path_through_the_wrist_singularity_raises_at_the_right_time():
    qa = np.array([0.2, -0.3, 0.2, 0.4, 0.3, 0.1])
    qb = qa.copy()
    qb[4] = -0.3  # q5 crosses 0: wrist axes 4 and 6 align half way
    Ta, Tb = PUMA.fk(qa), PUMA.fk(qb)
    pt = plan_pose_trajectory(Stationary(Ta[:3, 3]), SlerpInterpolation(Ta[:3, :3], Tb[:3, :3]), LIM)
    with pytest.raises(Singularity) as info:
        follow(PUMA, pt, q0=qa)
    msg = str(info.value)
    t_reported = float(msg.split("t = ")[1].split(" s")[0])
    assert t_reported == pytest.approx(pt.duration / 2, abs=0.011)  # one generator period
    assert "condition index" in msg


def test_joint_speed_limit_slows_the_motion_or_raises_when_strict():
    fast = CartesianLimits(linear_velocity=3.0, linear_acceleration=30.0, linear_jerk=300.0,
                           angular_velocity=6.0, angular_acceleration=30.0)
    T0 = PUMA.fk(Q_START)
    T1 = T0.copy()
    T1[:3, 3] += [0.0, 0.35, 0.0]
    pt = plan_pose_trajectory(Line(T0[:3, 3], T1[:3, 3]), SlerpInterpolation(T0[:3, :3], T1[:3, :3]), fast)
    res = follow(PUMA, pt, q0=Q_START)
    assert res.time_scale > 1 and res.warnings and isinstance(res.warnings, tuple)
    fractions = res.report.peak_fractions()
    assert fractions["velocity"].max() <= 1.0 + 1e-6
    assert fractions["acceleration"].max() <= 1.0 + 1e-6
    with pytest.raises(LimitViolation, match="what the limits allow"):
        follow(PUMA, pt, q0=Q_START, strict=True)


def test_unreachable_and_bad_arguments():
    T0 = PUMA.fk(Q_START)
    far = T0.copy()
    far[:3, 3] = [3.0, 0.0, 0.5]
    pt = plan_pose_trajectory(Line(far[:3, 3], far[:3, 3] + [0.1, 0, 0]), SlerpInterpolation(far[:3, :3], far[:3, :3]), LIM)
    with pytest.raises(Unreachable, match="outside the workspace"):
        follow(PUMA, pt)
    _, _, ok = line_move([0.05, 0, 0])
    with pytest.raises(InvalidInput, match="must not exceed the generator"):
        follow(PUMA, ok, period=0.001, micro_period=0.01)
    with pytest.raises(InvalidInput, match="`q0` expected 6 values"):
        follow(PUMA, ok, q0=[0.0, 0.0])


def test_micro_interpolation_passes_through_points_with_continuous_acceleration():
    t = np.arange(0, 0.11, 0.01)
    q = np.column_stack([np.sin(3 * t), t**2])
    mi = micro_interpolate(t, q, period=1e-3, v0=[3.0, 0.0], v1=[3 * np.cos(0.3), 0.2])
    spline, s = mi.trajectory, mi.samples
    np.testing.assert_allclose(spline.sample(t).q, q, atol=1e-12)
    assert len(s) == 101
    eps = 1e-9
    lo, hi = spline.sample(t[1:-1] - eps), spline.sample(t[1:-1] + eps)
    np.testing.assert_allclose(lo.qdd, hi.qdd, atol=1e-5)
    with pytest.raises(InvalidInput, match="must increase"):
        micro_interpolate([0.0, 0.0], [[0.0], [1.0]])


def test_cli_move_json_and_outputs(tmp_path):
    runner = CliRunner()
    out_csv, fig = tmp_path / "s.csv", tmp_path / "m.png"
    r = runner.invoke(app, ["move", "--robot", "puma560", "--from", "515.84,-99.05,834.7,-158.46,34.84,179.83",
                            "--to", "615,50,735,-158.46,34.84,179.83", "--mm", "--deg", "--speed", "250",
                            "--accel", "1000", "--jerk", "10000", "--json", "--out", str(out_csv), "--plot", str(fig)])
    assert r.exit_code == 0, r.output
    payload = json.loads(r.stdout)
    assert set(payload) == {"robot", "duration", "path_length", "peak_fractions", "binding", "max_path_deviation",
                            "joints", "warnings", "units"}
    assert payload["path_length"] == pytest.approx(np.linalg.norm([99.16, 149.05, -99.7]) / 1000, rel=1e-3)
    assert payload["max_path_deviation"] < 1e-4
    assert 0 < payload["peak_fractions"]["velocity"] <= 1
    b = payload["binding"]
    assert 1 <= b["joint"] <= 6 and b["joint_name"] == PUMA.joint_names[b["joint"] - 1] and 0 < b["fraction"] <= 1
    rows = np.loadtxt(out_csv, delimiter=",", skiprows=1)
    assert rows.shape[1] == 1 + 3 * 6 + 6       # t, q, qd, qdd per joint, TCP x, y, z, A, B, C
    assert rows[1, 0] - rows[0, 0] == pytest.approx(1e-3)
    assert fig.stat().st_size > 10_000


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--from", "1,2,3", "--to", "1,2,3,0,0,0"], "needs six values"),
        (["--from", "5000,0,0,0,0,0", "--to", "615,50,735,0,0,0"], "outside the workspace"),
        (["--from", "515,0,800,0,90,0", "--to", "600,0,800,0,90,0", "--circular"], "`--circular` needs `--via`"),
        (["--from", "515,0,800,0,90,0", "--to", "600,0,800,0,90,0", "--via", "550,0,800,0,90,0", "--circular"], "collinear"),
        (["--from", "515,0,800,0,90,0", "--to", "600,0,800,0,90,0", "--orientation", "matrix"], "unknown `orientation`"),
    ],
)
def test_cli_move_bad_input_exits_2(args, fragment, capsys):
    from motionstack.cli import main

    with pytest.raises(SystemExit) as info:
        main(["move", "--robot", "puma560", "--mm", "--deg", *args])
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert fragment in err and err.count("\n") == 1
