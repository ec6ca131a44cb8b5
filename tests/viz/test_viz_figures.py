"""The figures, rendered headless (Agg) and checked on the matplotlib objects.

Each joint's limits: one dashed line per joint per panel, in the joint's colour, at the
limit's value in display units; units on every axis; legends outside every axes; velocity
axes not forced symmetric; events marked; the 3-D path with equal axis scales.
"""

import numpy as np
import pytest
from viz_inputs import LIMITS, move_samples, run_result

from motionstack import InvalidInput
from motionstack.cartesian import Arc, ConstantOrientation, plan_pose_trajectory
from motionstack.joint import interpolate
from motionstack.limits import CartesianLimits
from motionstack.trajectory import JointSamples
from motionstack.viz.cartesian_figure import cartesian_move_figure, plot_cartesian_move
from motionstack.viz.display_units import joint_display
from motionstack.viz.event_overlay import event_marks
from motionstack.viz.figure_output import pyplot
from motionstack.viz.interpolation_plot import interpolation_figure, plot_interpolation
from motionstack.viz.joint_panels import JOINT_LIMIT_PREFIX, limit_bounds
from motionstack.viz.motion_figure import motion_profile_figure, plot_motion_profile
from motionstack.viz.run_plot import plot_run, run_figure

DEG = 180.0 / np.pi
REVOLUTE_PRISMATIC = ("revolute", "prismatic")


def _curves(ax):
    return [ln for ln in ax.get_lines() if not ln.get_label().startswith("_")]


def _limit_lines(ax):
    return [ln for ln in ax.get_lines() if ln.get_label().startswith(JOINT_LIMIT_PREFIX)]


def _assert_limit_lines(ax, lo, hi):
    """One dashed limit line per joint, in the joint's curve colour, at (lo, hi) in display units."""
    curves, limits = _curves(ax), _limit_lines(ax)
    assert len(limits) == len(curves) == len(lo)
    for j, (curve, line) in enumerate(zip(curves, limits, strict=True)):
        assert line.get_label() == f"{JOINT_LIMIT_PREFIX}q{j + 1}"
        assert line.get_linestyle() == "--"
        assert line.get_color() == curve.get_color()
        y = np.asarray(line.get_ydata(), dtype=float)
        np.testing.assert_allclose(y[np.isfinite(y)], [lo[j], lo[j], hi[j], hi[j]], rtol=1e-12)
    assert len({c.get_color() for c in curves}) == len(curves)


def _assert_legend_outside(fig):
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    assert fig.legends, "the figure has no legend"
    for legend in fig.legends:
        box = legend.get_window_extent(renderer)
        for ax in fig.axes:
            assert not box.overlaps(ax.get_window_extent(renderer)), f"legend overlaps {ax.get_ylabel()!r}"
    for ax in fig.axes:
        assert ax.get_legend() is None


def test_motion_profile_limits_units_and_legend():
    s = move_samples()
    fig = motion_profile_figure(s, limits=LIMITS, joint_types=REVOLUTE_PRISMATIC, title="double_s: 0 → 57.3 deg")
    axes = fig.axes
    labels = [ax.get_ylabel() for ax in axes[:4]]
    assert labels == ["position [deg; q2: mm]", "velocity [deg/s; q2: mm/s]",
                      "acceleration [deg/s²; q2: mm/s²]", "jerk [deg/s³; q2: mm/s³]"]
    assert axes[3].get_xlabel() == "time [s]"
    scale = np.array([DEG, 1e3])
    _assert_limit_lines(axes[0], LIMITS.position_min * scale, LIMITS.position_max * scale)
    for ax, name in zip(axes[1:4], ("velocity", "acceleration", "jerk"), strict=True):
        v = getattr(LIMITS, name) * scale
        _assert_limit_lines(ax, -v, v)
    # curves in display units: revolute joint in deg, prismatic in mm
    q1, q2 = _curves(axes[0])
    np.testing.assert_allclose(q1.get_ydata(), s.q[:, 0] * DEG, rtol=1e-12)
    np.testing.assert_allclose(q2.get_ydata(), s.q[:, 1] * 1e3, rtol=1e-12)
    _assert_legend_outside(fig)
    pyplot().close(fig)


def test_velocity_axis_is_not_forced_symmetric():
    """q̇ ≥ 0 throughout: +v_max (reached) is in view, −v_max is not."""
    s = move_samples()
    fig = motion_profile_figure(s, limits=LIMITS, units="rad")
    lo, hi = fig.axes[1].get_ylim()
    assert hi >= LIMITS.velocity[0]          # the reached limit is visible
    assert lo > -0.2 * LIMITS.velocity[0]    # the side the motion never goes to is not drawn
    assert lo <= float(np.min(s.qd)) and hi >= float(np.max(s.qd))
    pyplot().close(fig)


def test_motion_profile_legacy_arguments(tmp_path):
    """The old call of `profile --plot`: a dict of limits, one unit and scale for all joints."""
    s = move_samples()
    out = tmp_path / "p.png"
    plot_motion_profile(s, out, title="t", unit="deg", scale=DEG,
                        limits={"velocity": [1.0, 0.2], "acceleration": [2.0, 1.0], "jerk": None})
    assert out.stat().st_size > 10_000
    fig = motion_profile_figure(s, unit="deg", scale=DEG, limits={"velocity": [1.0, 0.2]}, marks=[0.5])
    assert fig.axes[1].get_ylabel() == "velocity [deg/s]"
    _assert_limit_lines(fig.axes[1], -np.array([1.0, 0.2]) * DEG, np.array([1.0, 0.2]) * DEG)
    assert _limit_lines(fig.axes[2]) == []
    pyplot().close(fig)


def test_run_figure_panels_limits_and_event_marks(tmp_path):
    result = run_result()
    fig = run_figure(result, limits=LIMITS, joint_types=REVOLUTE_PRISMATIC, title="pack")
    panels = [ax for ax in fig.axes if ax.get_ylabel()]
    assert [ax.get_ylabel().split(" [")[0] for ax in panels] == [
        "position", "velocity", "acceleration", "jerk", "torque", "tracking error"]
    assert panels[4].get_ylabel() == "torque [N·m; q2: N]"
    assert panels[5].get_ylabel() == "tracking error [mrad; q2: mm]"
    _assert_limit_lines(panels[4], -LIMITS.torque, LIMITS.torque)
    v = LIMITS.velocity * [DEG, 1e3]
    _assert_limit_lines(panels[1], -v, v)
    assert _limit_lines(panels[5]) == []
    # the fly-by window is shaded on every panel, 0.2 s wide around the fly event
    T = result.duration
    for ax in panels:
        spans = [p for p in ax.patches if abs(p.get_facecolor()[3] - 0.18) < 1e-9]
        assert len(spans) == 1
        x0, width = spans[0].get_x(), spans[0].get_width()
        assert (x0, x0 + width) == pytest.approx((0.75 * T - 0.1, 0.75 * T + 0.1), abs=1e-12)
    # targets and cycles named above the first panel, with the program lines
    (top,) = panels[0].child_axes
    names = [t.get_text() for t in top.get_xticklabels()]
    assert names == ["feeder L8", "~table L12", "table L14", "cycle 1", "cycle 2"]
    _assert_legend_outside(fig)
    pyplot().close(fig)
    out = tmp_path / "run.png"
    plot_run(result, out, title="pack")                  # the CLI's current call still works
    assert out.stat().st_size > 10_000


def test_event_marks_cycle_starts_follow_the_cycle_times():
    marks = event_marks([{"t": 1.0, "line": 3, "kind": "move_start", "target": "a"},
                         {"t": 2.0, "line": 3, "kind": "move_end"}], cycle_times=[1.5, 2.0, 2.5], duration=7.0)
    assert marks.cycle_starts == pytest.approx((1.0, 2.5, 4.5))
    assert marks.targets == ((2.0, "a", 3),)
    assert event_marks([], cycle_times=[3.0], duration=3.0).cycle_starts == ()


def _arc():
    lim = CartesianLimits(linear_velocity=0.2, linear_acceleration=1.0)
    tr = plan_pose_trajectory(Arc.through([0.5, 0.0, 0.3], [0.6, 0.1, 0.3], [0.7, 0.0, 0.3]),
                              ConstantOrientation(np.eye(3)), lim)
    return tr.sample(np.linspace(0.0, tr.duration, 600)), lim


def test_cartesian_figure_equal_aspect_markers_and_tcp_against_limit(tmp_path):
    ps, lim = _arc()
    s = move_samples()
    joints = JointSamples(ps.t, *(np.interp(ps.t, s.t * ps.t[-1] / s.t[-1], s.q[:, j])[:, None] * np.ones((1, 2))
                             for j in (0, 0, 0, 0)))
    fig = cartesian_move_figure(ps.position, ps.rotation, joints, via=[[0.6, 0.1, 0.3]], times=ps.t,
                                tcp_limits=lim, joint_limits=LIMITS, units="deg")
    ax3 = fig.axes[0]
    assert ax3.name == "3d" and ax3.get_aspect() == "equal"
    spans = [np.ptp(ax3.get_xlim()), np.ptp(ax3.get_ylim()), np.ptp(ax3.get_zlim())]
    assert spans == pytest.approx([spans[0]] * 3, rel=1e-9)
    assert [ax3.get_xlabel(), ax3.get_ylabel(), ax3.get_zlabel()] == ["x [m]", "y [m]", "z [m]"]
    marker_labels = {c.get_label() for c in ax3.collections}
    assert {"start", "via", "end"} <= marker_labels
    speed_ax = next(ax for ax in fig.axes if ax.get_ylabel() == "TCP speed [m/s]")
    acc_ax = next(ax for ax in fig.axes if ax.get_ylabel().startswith("TCP acceleration"))
    (limit,) = [ln for ln in speed_ax.get_lines() if ln.get_label() == "_limit TCP speed"]
    assert limit.get_ydata()[0] == pytest.approx(0.2)
    assert len([ln for ln in acc_ax.get_lines() if ln.get_label() == "_limit TCP acceleration"]) == 2
    # the finite-difference speed agrees with the trajectory's analytic |ṗ|
    speed = speed_ax.get_lines()[0].get_ydata()
    np.testing.assert_allclose(speed, np.linalg.norm(ps.velocity, axis=1), atol=2e-3)
    assert np.max(speed) <= 0.2 * (1 + 1e-3)
    _assert_limit_lines(fig.axes[1], LIMITS.position_min * DEG, LIMITS.position_max * DEG)
    _assert_legend_outside(fig)
    pyplot().close(fig)
    out = tmp_path / "c.png"
    plot_cartesian_move(ps.position, ps.rotation, joints, out, title="arc", joint_scale=DEG, joint_unit="deg")
    assert out.stat().st_size > 10_000


def test_interpolation_figure_knots_and_limits(tmp_path):
    traj = interpolate([[0.0, 0.0], [0.5, 0.05], [1.0, 0.1]], method="spline", times=[0.0, 1.0, 2.5])
    fig = interpolation_figure(traj, limits=LIMITS, joint_types=REVOLUTE_PRISMATIC)
    assert [ax.get_ylabel() for ax in fig.axes] == [
        "position [deg; q2: mm]", "velocity [deg/s; q2: mm/s]", "acceleration [deg/s²; q2: mm/s²]"]
    v = LIMITS.velocity * [DEG, 1e3]
    _assert_limit_lines(fig.axes[1], -v, v)
    knots = [ln for ln in fig.axes[0].get_lines() if ln.get_label() == "_knots"]
    np.testing.assert_allclose(knots[1].get_ydata(), [0.0, 50.0, 100.0])
    _assert_legend_outside(fig)
    pyplot().close(fig)
    plot_interpolation(traj, tmp_path / "i.svg", unit="deg", scale=DEG)
    assert (tmp_path / "i.svg").read_text().lstrip().startswith("<?xml")


@pytest.mark.parametrize(
    ("call", "fragment"),
    [(lambda: joint_display(2, joint_types=("revolute", "ball")), "joint 2: unknown joint type 'ball'"),
     (lambda: joint_display(2, units=["deg"]), "`units` needs one entry per joint (2), got 1"),
     (lambda: joint_display(1, units="furlong"), "joint 1: unknown unit 'furlong'"),
     (lambda: joint_display(1, scale=[0.0]), "`scale` of joint 1 must be finite and > 0"),
     (lambda: limit_bounds({"velocity": [1.0, 2.0, 3.0]}, "velocity", 2), "one value per joint (2), got 3"),
     (lambda: limit_bounds({"velocity": [1.0, -2.0]}, "velocity", 2), "velocity limit of joint 2 must be > 0"),
     (lambda: event_marks([{"line": 1, "kind": "fly"}]), "needs a finite time"),
     (lambda: event_marks([], cycle_times=[1.0, -1.0], duration=1.0), "`cycle_times` must be finite"),
     (lambda: cartesian_move_figure(np.zeros((5, 2)), np.zeros((5, 3, 3)), move_samples()), "`positions` must have shape"),
     (lambda: cartesian_move_figure(np.zeros((5, 3)), np.zeros((5, 3, 3)), move_samples(), times=np.zeros(5)),
      "strictly increasing"),
     (lambda: cartesian_move_figure(np.zeros((5, 3)), np.zeros((5, 3, 3)), move_samples(), frames=1), "`frames` must be ≥ 2"),
     (lambda: run_figure(run_result(), units=["deg"]), "`units` needs one entry per joint (2)")],
)
def test_bad_figure_inputs(call, fragment):
    with pytest.raises(InvalidInput, match=fragment.replace("(", r"\(").replace(")", r"\)")):
        call()
