"""One panel of per-joint curves with each joint's limits dashed in the joint's colour.

Shared by every figure that shows joints against time (profiles, runs, Cartesian moves,
interpolation). Rules:

* joint ``j`` has the ``j``-th colour of the cycle, its limit line the same colour, dashed;
  one limit artist per joint per panel (the lower and upper bounds are one line broken by
  a NaN), labelled ``_limit qJ`` so legends skip it and tests can find it;
* the y-range follows the data, not the limits: a bound enters the view only where the
  joint's own motion comes within half its travel (its own max − min) of it, so a velocity axis is not forced
  symmetric by a ``-v_max`` the motion never approaches;
* legends sit outside the axes (right of the figure), so they never hide a curve.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..errors import InvalidInput
from ..validation import FloatArray
from .display_units import JointDisplay

__all__ = ["JOINT_LIMIT_PREFIX", "draw_joint_panel", "finish_figure", "joint_colors", "limit_bounds",
           "place_legend"]

JOINT_LIMIT_PREFIX = "_limit "
_QUANTITY_FIELDS = {
    "position": ("position_min", "position_max"),
    "velocity": ("velocity",),
    "acceleration": ("acceleration",),
    "jerk": ("jerk",),
    "torque": ("torque",),
}
_MARGIN = 0.05  # fraction of the span added above and below the view
_NEAR = 0.5  # a bound enters the view when the joint comes within this fraction of its own travel of it


def joint_colors(dof: int) -> list[str]:
    """The colour of each joint: matplotlib's default cycle (tab10), repeated past ten."""
    from matplotlib import rcParams

    cycle = rcParams["axes.prop_cycle"].by_key()["color"]
    return [cycle[j % len(cycle)] for j in range(dof)]


def limit_bounds(limits: Any, quantity: str, dof: int) -> tuple[FloatArray, FloatArray] | None:
    """Lower and upper bound per joint (SI; NaN where unbounded) of ``quantity``, or None.

    ``limits`` is a :class:`~motionstack.limits.JointLimits` (or anything with its field
    names: ``position_min``, ``position_max``, ``velocity``, ``acceleration``, ``jerk``,
    ``torque``) or a mapping ``{"velocity": [...], ...}`` of symmetric bounds (a
    ``"position"`` entry is a pair ``(min, max)``). Derivative bounds are symmetric, ±value.

    Raises
    ------
    InvalidInput
        A bound of the wrong length or a non-finite / non-positive symmetric bound.
    """
    if limits is None:
        return None
    if isinstance(limits, Mapping):
        raw = limits.get(quantity)
        if raw is None:
            return None
        if quantity == "position":
            lo, hi = (np.broadcast_to(np.asarray(v, dtype=float), (dof,)).copy() for v in raw)
        else:
            hi = _symmetric(quantity, raw, dof)
            lo = -hi
    else:
        names = _QUANTITY_FIELDS.get(quantity, ())
        values = [getattr(limits, n, None) for n in names]
        if not names or all(v is None for v in values):
            return None
        if quantity == "position":
            lo, hi = (np.full(dof, np.nan) if v is None else _sized(n, v, dof) for n, v in zip(names, values, strict=True))
        else:
            hi = _symmetric(quantity, values[0], dof)
            lo = -hi
    return lo, hi


def _sized(name: str, value: Any, dof: int) -> FloatArray:
    arr = np.asarray(value, dtype=float).reshape(-1)
    if arr.size == 1:
        arr = np.full(dof, arr[0])
    if arr.size != dof:
        raise InvalidInput(f"the {name} limits need one value per joint ({dof}), got {arr.size}")
    return arr


def _symmetric(quantity: str, value: Any, dof: int) -> FloatArray:
    arr = _sized(quantity, value, dof)
    bad = np.flatnonzero(~(arr > 0))  # NaN fails too
    if bad.size:
        raise InvalidInput(f"the {quantity} limit of joint {bad[0] + 1} must be > 0, got {arr[bad[0]]!r}")
    return np.where(np.isfinite(arr), arr, np.nan)


def draw_joint_panel(
    ax: Any,
    t: FloatArray,
    values: FloatArray,
    display: JointDisplay,
    quantity: str,
    *,
    bounds: tuple[FloatArray, FloatArray] | None = None,
    colors: Sequence[str] | None = None,
    unit_label: str | None = None,
) -> list[Any]:
    """Draw ``values`` (N, dof; SI) against ``t`` with ``bounds`` (SI) dashed per joint.

    Returns the curve artists (one per joint, labelled with the joint's label). The y-label
    is ``display.axis_label(quantity)`` unless ``unit_label`` gives one.
    """
    dof = values.shape[1]
    colors = list(colors) if colors is not None else joint_colors(dof)
    shown = values * display.scale
    curves = []
    for j in range(dof):
        label = f"{display.labels[j]} [{display.units[j]}]" if display.mixed else display.labels[j]
        (line,) = ax.plot(t, shown[:, j], color=colors[j], lw=1.2, label=label)
        curves.append(line)
    lo_view, hi_view = _data_range(shown)
    if bounds is not None and t.size:
        lo = bounds[0] * display.scale
        hi = bounds[1] * display.scale
        span = np.ptp(shown, axis=0) if shown.shape[0] else np.zeros(dof)
        t_ends = [float(t[0]), float(t[-1])]
        for j in range(dof):
            if np.isnan(lo[j]) and np.isnan(hi[j]):
                continue
            ax.plot(t_ends + [np.nan] + t_ends, [lo[j]] * 2 + [np.nan] + [hi[j]] * 2, color=colors[j],
                    ls="--", lw=0.9, alpha=0.9, label=f"{JOINT_LIMIT_PREFIX}{display.labels[j]}")
            jmin, jmax = float(np.min(shown[:, j])), float(np.max(shown[:, j]))
            if np.isfinite(hi[j]) and hi[j] - jmax <= _NEAR * span[j]:
                hi_view = max(hi_view, float(hi[j]))
            if np.isfinite(lo[j]) and jmin - lo[j] <= _NEAR * span[j]:
                lo_view = min(lo_view, float(lo[j]))
    pad = _MARGIN * (hi_view - lo_view) or 0.5 * max(abs(hi_view), 1.0)
    ax.set_ylim(lo_view - pad, hi_view + pad)
    ax.set_ylabel(unit_label or display.axis_label(quantity))
    ax.grid(True, alpha=0.3)
    return curves


def _data_range(values: FloatArray) -> tuple[float, float]:
    if values.size == 0:
        return -1.0, 1.0
    return float(np.min(values)), float(np.max(values))


def place_legend(fig: Any, handles: Sequence[Any], *, title: str | None = None) -> Any:
    """One legend for the figure, outside every axes (right side, constrained layout)."""
    labels = [h.get_label() for h in handles]
    return fig.legend(handles, labels, loc="outside right upper", fontsize="small", title=title)


def finish_figure(fig: Any, handles: Sequence[Any], *, limit_label: str | None = None, title: str = "") -> Any:
    """The figure's one legend — with a dashed ``limit_label`` entry for the limit lines when
    there are any (drawn in each joint's colour) — and its title; returns ``fig``."""
    handles = list(handles)
    if limit_label is not None:
        from matplotlib.lines import Line2D

        handles.append(Line2D([], [], color="0.3", ls="--", lw=0.9, label=limit_label))
    place_legend(fig, handles)
    if title:
        fig.suptitle(title)
    return fig
