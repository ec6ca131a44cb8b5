"""Figures, animations and the HTML report (matplotlib and plotly, imported lazily inside each function).

Each ``plot_*`` writes a file; each ``*_figure`` returns the matplotlib ``Figure`` for a
caller (or a test) to inspect or save.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

_EXPORTS = {
    "AnimationInfo": "animation",
    "EventMarks": "event_overlay",
    "JointDisplay": "display_units",
    "animate": "animation",
    "animation_frames": "animation",
    "cartesian_move_figure": "cartesian_figure",
    "check_figure_path": "figure_output",
    "event_marks": "event_overlay",
    "interpolation_figure": "interpolation_plot",
    "joint_display": "display_units",
    "motion_profile_figure": "motion_figure",
    "plot_cartesian_move": "cartesian_figure",
    "plot_interpolation": "interpolation_plot",
    "plot_mobile_plan": "mobile_figure",
    "plot_motion_profile": "motion_figure",
    "plot_plan": "plan_figure",
    "plot_planar_example": "optimize_figure",
    "plot_pose_optimization": "optimize_figure",
    "plot_run": "run_plot",
    "plot_template_fit": "optimize_figure",
    "plot_tracking": "mobile_figure",
    "run_figure": "run_plot",
    "save_retime_figure": "retime_figure",
    "write_report": "report",
}

__all__ = [
    "AnimationInfo",
    "EventMarks",
    "JointDisplay",
    "animate",
    "animation_frames",
    "cartesian_move_figure",
    "check_figure_path",
    "event_marks",
    "interpolation_figure",
    "joint_display",
    "motion_profile_figure",
    "plot_cartesian_move",
    "plot_interpolation",
    "plot_mobile_plan",
    "plot_motion_profile",
    "plot_plan",
    "plot_planar_example",
    "plot_pose_optimization",
    "plot_run",
    "plot_template_fit",
    "plot_tracking",
    "run_figure",
    "save_retime_figure",
    "write_report",
]

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

if TYPE_CHECKING:  # the names as static analysers and the API docs see them
    from .animation import AnimationInfo, animate, animation_frames
    from .cartesian_figure import cartesian_move_figure, plot_cartesian_move
    from .display_units import JointDisplay, joint_display
    from .event_overlay import EventMarks, event_marks
    from .figure_output import check_figure_path
    from .interpolation_plot import interpolation_figure, plot_interpolation
    from .mobile_figure import plot_mobile_plan, plot_tracking
    from .motion_figure import motion_profile_figure, plot_motion_profile
    from .optimize_figure import plot_planar_example, plot_pose_optimization, plot_template_fit
    from .plan_figure import plot_plan
    from .report import write_report
    from .retime_figure import save_retime_figure
    from .run_plot import plot_run, run_figure
