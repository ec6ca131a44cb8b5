"""The output options every motion command shares: ``--out``, ``--plot``, ``--report``, ``--animate``.

``--out FILE``
    The sampled motion (1 ms unless the command says otherwise) in the format of the
    extension (:func:`motionstack.io.write_samples`): ``.csv``, ``.json``, ``.npz``,
    ``.parquet`` or ``.yaml`` (ROS ``trajectory_msgs/JointTrajectory``, SI). Column units
    follow the joint types: rad (deg with ``--deg``) for revolute joints, m (mm with
    ``--mm``) for prismatic ones, stated in every column name. With a robot the TCP pose
    columns ``x, y, z, A, B, C`` (ZYZ) follow (not in ROS YAML).
``--plot FILE``
    A matplotlib figure (PNG, SVG, PDF … by suffix).
``--report FILE.html``
    One self-contained HTML file (plotly inline, opens offline): summary, peaks against the
    limits, warnings, interactive joint plots and, with a robot, the 3-D stick-model view.
``--animate FILE.gif``
    The arm following the motion as a stick model (``Robot.joint_origins``), GIF or MP4
    (MP4 needs ffmpeg); ``--animate-frames N`` caps the frame count.

Every path is checked before any work is done (format, folder, directory, one output per
file, no output is an input), and all outputs are written into staging files and renamed
together only when every one of them was written (:class:`motionstack.io.OutputSet`).
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Iterable, Mapping, Sequence
from types import SimpleNamespace
from typing import TYPE_CHECKING, Annotated, Any

import typer

from ..budget import check_sample_budget, sample_count
from ..errors import InvalidInput

if TYPE_CHECKING:
    from ..io import OutputSet
    from ..robot import Robot
    from ..trajectory import JointSamples

# numpy, `motionstack.io` and `motionstack.viz` (matplotlib, plotly) are imported inside the
# functions that use them: start-up cost (a command's --help does not wait for them).

__all__ = ["AnimateFramesOpt", "AnimateOpt", "OutOpt", "PlotOpt", "ReportOpt", "check_animation_path",
           "check_report_path", "dumps", "joint_units", "motion_outputs", "sample_every", "write_animation",
           "write_motion_report", "write_table"]

OutOpt = Annotated[str | None, typer.Option(
    "--out", help="write the samples: .csv, .json, .npz, .parquet or .yaml (ROS JointTrajectory, SI); "
                  "joint units from the joint types (rad/m; deg/mm with --deg/--mm)", show_default=False)]
PlotOpt = Annotated[str | None, typer.Option("--plot", help="write a figure (PNG/SVG/PDF …)", show_default=False)]
ReportOpt = Annotated[str | None, typer.Option(
    "--report", help="write a self-contained HTML report (plotly inline; opens offline)", show_default=False)]
AnimateOpt = Annotated[str | None, typer.Option(
    "--animate", help="write the arm following the motion as a stick model: .gif (or .mp4 with ffmpeg)",
    show_default=False)]
AnimateFramesOpt = Annotated[int, typer.Option(
    "--animate-frames", help="most frames in --animate and in the report's 3-D view")]


def check_report_path(path: str, *, option: str = "--report") -> None:
    """``--report`` must name an ``.html``/``.htm`` file (folder and directory checks: :class:`OutputSet`)."""
    if not str(path).lower().endswith((".html", ".htm")):
        raise InvalidInput(f"`{option}` {path!r}: the report is an HTML file — give a name ending in .html")


def check_animation_path(path: str, *, option: str = "--animate") -> str:
    """``--animate`` must name a ``.gif`` or an ``.mp4`` file (MP4 only with ffmpeg on the PATH)."""
    name = os.path.basename(str(path))
    fmt = name.rsplit(".", 1)[-1].lower() if "." in name else ""
    if fmt not in ("gif", "mp4"):
        raise InvalidInput(f"`{option}` {path!r}: cannot write an animation as {fmt or 'a file without suffix'!r} — "
                           "use a .gif or .mp4 file name")
    if fmt == "mp4":
        from matplotlib.animation import FFMpegWriter

        if not FFMpegWriter.isAvailable():
            raise InvalidInput(f"`{option}` {path!r}: MP4 needs ffmpeg on the PATH and none was found — "
                               "install ffmpeg or write a .gif")
    return fmt


def motion_outputs(*, out: str | None = None, plot: str | None = None, report: str | None = None,
                   animate: str | None = None, animate_frames: int = 120, more: Mapping[str, str | None] | None = None,
                   inputs: Iterable[str | os.PathLike[str] | None] = ()) -> OutputSet:
    """Check every output path before any work and return the :class:`~motionstack.io.OutputSet` to write them.

    Parameters
    ----------
    out, plot, report, animate : str or None
        ``--out`` (sample format by extension), ``--plot`` (figure format by suffix),
        ``--report`` (.html) and ``--animate`` (.gif/.mp4).
    animate_frames : int
        ``--animate-frames``: at least 2.
    more : mapping, optional
        Further outputs of the command (option → path), checked for clashes only.
    inputs : iterable of paths
        The command's input files: no output may overwrite one.

    Raises
    ------
    InvalidInput
        An unknown format, a missing folder, a directory, two outputs on one file, an output
        that is an input.
    """
    from ..io import OutputSet, check_samples_path

    if plot is not None:
        from ..viz import check_figure_path

        try:
            check_figure_path(plot)
        except InvalidInput as exc:
            raise InvalidInput(f"`--plot`: {exc}") from None
    if out is not None:
        check_samples_path(out)
    if report is not None:
        check_report_path(report)
    if animate is not None:
        check_animation_path(animate)
    if isinstance(animate_frames, bool) or int(animate_frames) < 2:
        raise InvalidInput(f"`--animate-frames` must be ≥ 2, got {animate_frames!r}")
    roles = {"--out": out, "--plot": plot, "--report": report, "--animate": animate, **(more or {})}
    return OutputSet(roles, inputs=[p for p in inputs if p is not None])


def sample_every(trajectory: Any, period: float = 1e-3, *, what: str = "the motion") -> JointSamples:
    """``trajectory`` sampled every ``period`` s from 0, and at its end (the last step may be shorter).

    Raises
    ------
    InvalidInput
        More samples than the budget (:func:`motionstack.budget.check_sample_budget`).
    """
    import numpy as np
    duration = float(trajectory.duration)
    check_sample_budget(sample_count(duration, period), dof=int(trajectory.dof),
                        what=f"{what} ({duration:.6g} s every {period * 1e3:g} ms)")
    count = int(math.floor(duration / period + 1e-9))
    t = np.arange(count + 1) * period
    if duration - t[-1] > 1e-12:
        t = np.append(t, duration)
    elif t.size > 1:
        t[-1] = duration
    return trajectory.sample(t)


def joint_units(joint_types: Sequence[str], *, deg: bool = False, mm: bool = False) -> list[str]:
    """Display unit of each joint: rad/deg for revolute joints, m/mm for prismatic ones."""
    return [("deg" if deg else "rad") if k == "revolute" else ("mm" if mm else "m") for k in joint_types]


def write_table(path: os.PathLike[str] | str, samples: JointSamples, *, joint_types: Sequence[str] | None = None,
                joint_names: Sequence[str] | None = None, deg: bool = False, mm: bool = False,
                tcp: Any = None, torque: Any = None) -> None:
    """Write ``samples`` (SI) through :func:`motionstack.io.write_samples`, units by ``--deg``/``--mm``."""
    from ..io import SampleTable, write_samples

    table = SampleTable.from_samples(samples, joint_types=joint_types, joint_names=joint_names, tcp=tcp, torque=torque)
    write_samples(path, table, angle_unit="deg" if deg else "rad", length_unit="mm" if mm else "m")


def write_motion_report(path: os.PathLike[str] | str, samples: JointSamples, *, title: str, robot: Robot | None = None,
                        limits: Any = None, joint_types: Sequence[str] | None = None,
                        units: Sequence[str] | str | None = None, joint_labels: Sequence[str] | None = None,
                        peak_fractions: Mapping[str, float | None] | None = None, warnings: Sequence[str] = (),
                        summary: Mapping[str, Any] | None = None, torque: Any = None, max_frames: int = 120,
                        obstacles: tuple[Any, Any] = (None, None)) -> None:
    """The HTML report of one sampled motion (:func:`motionstack.viz.write_report`); the 3-D view with a robot.

    ``obstacles`` are (boxes (k, 2, 3), spheres (k, 4)) in metres, drawn in the 3-D view.
    """
    from ..viz import write_report

    result = SimpleNamespace(samples=samples, peak_fractions=dict(peak_fractions or {}), warnings=list(warnings), torque=torque)
    write_report(path, result, title=title, limits=limits,
                 joint_types=joint_types if joint_types is not None else (robot.joint_types if robot else None),
                 units=units, joint_labels=joint_labels,
                 joint_origins=None if robot is None else robot.joint_origins,
                 boxes=obstacles[0], spheres=obstacles[1], summary=summary, max_frames=max_frames)


def write_animation(path: os.PathLike[str] | str, samples: JointSamples, robot: Robot, *, title: str,
                    max_frames: int = 120, obstacles: tuple[Any, Any] = (None, None)) -> int:
    """The stick-model animation of ``samples`` on ``robot`` (:func:`motionstack.viz.animate`); the frame count."""
    from ..viz import animate

    return animate(samples.t, samples.q, robot.joint_origins, path, max_frames=max_frames, title=title,
                   boxes=obstacles[0], spheres=obstacles[1]).frames


def _clean(value: Any) -> Any:
    import numpy as np
    if isinstance(value, Mapping):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    if isinstance(value, np.ndarray):
        return _clean(value.tolist())
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        x = float(value)
        return x if math.isfinite(x) else None
    return value


def dumps(payload: Mapping[str, Any]) -> str:
    """Strict JSON: numpy values made Python, undefined (NaN/inf) values ``null``, never a bare ``NaN``."""
    return json.dumps(_clean(payload), allow_nan=False)
