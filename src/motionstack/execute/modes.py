"""The choices of program execution, as ``Literal`` types: the controller law, what the
torque limits do, and how a joint-to-joint ``MOVEFLY`` is flown.

A module of its own, importing nothing heavy, so that the command line offers exactly
these words (``typing.get_args``) without loading the execution pipeline.
"""

from __future__ import annotations

from typing import Literal, get_args

__all__ = ["CONTROL_LAWS", "ControlLaw", "DYNAMICS_MODES", "DynamicsMode", "FLY_MODES", "FlyMode"]

#: The axis controllers' law (:class:`~motionstack.execute.ControllerGains`).
ControlLaw = Literal["computed_torque", "pid"]
CONTROL_LAWS: tuple[str, ...] = get_args(ControlLaw)

#: How program execution treats torque limits: retiming (default), a located error, or not at all.
DynamicsMode = Literal["retime", "check", "off"]
DYNAMICS_MODES: tuple[str, ...] = get_args(DynamicsMode)

#: ``fastest``: re-plan a joint→joint MOVEFLY from the moving state when that ends earlier
#: and holds the limits, else superpose; ``superpose``: always superpose.
FlyMode = Literal["fastest", "superpose"]
FLY_MODES: tuple[str, ...] = get_args(FlyMode)
