"""The names of the built-in robots (importing nothing heavy: the command line's help lists them)."""

from __future__ import annotations

__all__ = ["ROBOT_NAMES"]

#: Every built-in robot name :func:`~motionstack.robot.load_robot` accepts: the DH models
#: and the bundled URDF arm ``arm7``.
ROBOT_NAMES: tuple[str, ...] = ("puma560", "ur5", "planar2r", "planar3r", "scara", "arm7")
