"""Example 2 of [ZhaChen, §5.2]: a PUMA 560 arc-welding pose path through knot poses.

[ZhaChen, §5.2] tabulates optimised coefficients (Table 2) but not its knot poses, robot frame or
torch, so the example is rebuilt on our PUMA 560 model: three knot poses along a weld
seam in front of the robot (the forward kinematics of three wrist-bent configurations,
condition index ≥ 0.07), a torch axis 0.15 m long, 6 s of motion. The pose trajectory
is optimised for F = ∫∫ (1/W) dA under the robot's joint position, velocity,
acceleration and torque limits and CI ≥ 0.001, and compared with the reference through
the same knots (least-curvature polynomial, SLERP orientation — the straight line for two
knots).
"""

from __future__ import annotations

import numpy as np

from ...robot import load_robot
from ...validation import FloatArray
from ..pose_optimization import optimize_pose_trajectory
from ..results import OptimizationResult
from ..solver import ProgressCallback

__all__ = ["WELD_CONFIGURATIONS", "puma_welding_example", "welding_knots"]

#: Joint configurations (rad) whose TCP poses are the weld knots.
WELD_CONFIGURATIONS = np.array([
    [-0.45, -0.55, -2.35, 0.3, -0.9, 0.2],
    [0.0, -0.35, -2.6, 0.0, -0.75, 0.0],
    [0.45, -0.55, -2.35, -0.3, -0.9, -0.2],
])
WELD_DURATION = 6.0
TORCH_LENGTH = 0.15


def welding_knots() -> FloatArray:
    """The three knot poses (3, 4, 4), m."""
    return load_robot("puma560").fk(WELD_CONFIGURATIONS)


def puma_welding_example(*, order: int = 5, free: str = "position", method: str = "slsqp", starts: int = 4,
                         seed: int = 0, maxiter: int = 60, progress: ProgressCallback | None = None) -> OptimizationResult:
    """Optimise the weld path (see the module notes); ``baseline`` is the reference's F.

    ``free='position'`` (default) optimises the tool point and keeps the SLERP torch axis
    of the reference, so the comparison isolates the path; ``'pose'`` frees the axis too.
    """
    robot = load_robot("puma560")
    return optimize_pose_trajectory(
        robot, welding_knots(), duration=WELD_DURATION, order=order, objective="surface", free=free,
        axis_length=TORCH_LENGTH, constraints=("position", "velocity", "acceleration", "torque", "singularity"),
        method=method, starts=starts, seed=seed, maxiter=maxiter, q_seed=WELD_CONFIGURATIONS[0], progress=progress,
    )
