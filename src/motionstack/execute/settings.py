"""How the simulated controller runs programs: periods, default Cartesian limits, controller."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..budget import DEFAULT_MAX_SAMPLES
from ..errors import InvalidInput
from ..validation import as_positive_scalar, check_choice
from .controller import ControllerGains
from .fly_replan import FLY_MODES, FlyMode
from .torque_retiming import DYNAMICS_MODES, DynamicsMode

__all__ = [
    "DEFAULT_ANGULAR_ACCELERATION",
    "DEFAULT_ANGULAR_SPEED",
    "DEFAULT_LINEAR_ACCELERATION",
    "DEFAULT_LINEAR_JERK",
    "DEFAULT_LINEAR_SPEED",
    "ExecutionSettings",
]

#: Default ``$LIN_SPD``, m/s — one value for ``motionstack run`` (programs) and
#: ``motionstack move`` (single Cartesian motions): a moderate industrial tool speed.
DEFAULT_LINEAR_SPEED = 0.5
#: Default linear acceleration of Cartesian motions, m/s² (``run`` and ``move``).
DEFAULT_LINEAR_ACCELERATION = 2.0
#: Default linear jerk of Cartesian motions in programs, m/s³ (double-S timing).
DEFAULT_LINEAR_JERK = 20.0
#: Default tool rotation speed and acceleration, rad/s and rad/s².
DEFAULT_ANGULAR_SPEED = math.pi
DEFAULT_ANGULAR_ACCELERATION = 4 * math.pi


@dataclass(frozen=True, slots=True, kw_only=True)
class ExecutionSettings:
    """How the simulated controller runs programs.

    Attributes
    ----------
    rate, micro : float
        Generator and controller periods, s (10 ms and 1 ms; ``micro ≤ rate``).
    linear_speed : float
        Default ``$LIN_SPD``, m/s (:data:`DEFAULT_LINEAR_SPEED`, shared with ``move``).
    linear_acceleration, linear_jerk : float
        Cartesian acceleration and jerk limits, m/s², m/s³.
    angular_speed, angular_acceleration : float
        Tool rotation limits for Cartesian motions, rad/s, rad/s².
    jerk_factor : float
        Joint jerk limit ``= jerk_factor · acceleration`` when the robot gives none, 1/s
        (10 gives 0.1 s jerk phases: double-S joint moves).
    hand_time : float
        Time an OPEN/CLOSE HAND holds the robot still, s (≥ 0).
    simulate : bool
        Run the axis-controller simulation (needs a model with dynamics).
    gains : ControllerGains
        Control law, bandwidth and the divergence bound of the simulation.
    max_samples : int
        The sample budget (:data:`motionstack.budget.DEFAULT_MAX_SAMPLES`): the most
        controller samples held in memory. A run without a sink holds all of them, so
        its total (cycles × samples, estimated after the first cycle and before any
        sampling) is refused beyond it; a streamed run holds one chunk, so only its
        single instructions are checked against it (a ``DELAY``, a wait, a motion or
        an AL ``with duration`` longer than ``max_samples`` periods is refused either way).
    max_total_samples : int or None
        Cap on the total samples of a streamed run (``None``: no cap — the run is then
        bounded by time only, by the cycles asked for). A run without a sink is capped
        by the smaller of the two.
    chunk_samples : int
        Samples per chunk: the run is sampled, verified, simulated and handed to the
        sink a chunk at a time (memory bounded by about ``chunk_samples × dof × 80`` bytes).
    dynamics : {'retime', 'check', 'off'}
        What the torque limits do (:mod:`motionstack.execute.torque_retiming`):
        ``'retime'`` (default) slows a joint or Cartesian motion down where its torques
        would exceed the limits, before it is placed on the program clock (variable
        dynamic scaling along the motion's own path; a ``retime`` event names the line,
        the factor and the seconds added); ``'check'`` raises a located
        :class:`~motionstack.ProgramError` at the first torque over its limit; ``'off'``
        checks no torques (they are still computed for the outputs). A robot without a
        dynamic model or torque limits has no torques to retime for: ``'retime'`` then
        acts as ``'check'``.
    fly_mode : {'fastest', 'superpose'}
        A ``MOVEFLY`` joint motion followed by a joint motion (:mod:`motionstack.execute.fly_replan`):
        ``'fastest'`` (default) re-plans the second motion, where the over-fly would
        start, from the first one's moving state (jerk-limited, state to state) when that
        ends earlier and holds the limits, else superposes the two; ``'superpose'``
        always superposes (the displacements add up during the overlap). The ``fly``
        event's ``method`` says which was used.

    Raises
    ------
    InvalidInput
        A non-positive period or limit, ``micro > rate``, a negative ``hand_time``,
        ``gains`` that is not a :class:`ControllerGains`, a sample count that is not
        a positive integer, or an unknown ``dynamics`` or ``fly_mode``.

    Examples
    --------
    >>> ExecutionSettings(linear_speed=0.25, gains=ControllerGains(law="computed_torque")).gains.law
    'computed_torque'
    """

    rate: float = 0.01
    micro: float = 0.001
    linear_speed: float = DEFAULT_LINEAR_SPEED
    linear_acceleration: float = DEFAULT_LINEAR_ACCELERATION
    linear_jerk: float = DEFAULT_LINEAR_JERK
    angular_speed: float = DEFAULT_ANGULAR_SPEED
    angular_acceleration: float = DEFAULT_ANGULAR_ACCELERATION
    jerk_factor: float = 10.0
    hand_time: float = 0.2
    simulate: bool = True
    gains: ControllerGains = field(default_factory=ControllerGains)
    max_samples: int = DEFAULT_MAX_SAMPLES
    max_total_samples: int | None = None
    chunk_samples: int = 20_000
    dynamics: DynamicsMode = "retime"
    fly_mode: FlyMode = "fastest"

    def __post_init__(self) -> None:
        for name in ("rate", "micro", "linear_speed", "linear_acceleration", "linear_jerk", "angular_speed",
                     "angular_acceleration", "jerk_factor"):
            object.__setattr__(self, name, as_positive_scalar(name, getattr(self, name)))
        if self.micro > self.rate:
            raise InvalidInput(f"`micro` = {self.micro!r} s must not exceed the generator `rate` = {self.rate!r} s")
        if not (isinstance(self.hand_time, (int, float)) and math.isfinite(self.hand_time) and self.hand_time >= 0):
            raise InvalidInput(f"`hand_time` must be a finite time ≥ 0 s, got {self.hand_time!r}")
        if not isinstance(self.simulate, bool):
            raise InvalidInput(f"`simulate` must be True or False, got {self.simulate!r}")
        for name in ("max_samples", "max_total_samples", "chunk_samples"):
            value = getattr(self, name)
            if value is None and name == "max_total_samples":
                continue
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise InvalidInput(f"`{name}` must be a positive integer (samples), got {value!r}")
        check_choice("dynamics", self.dynamics, DYNAMICS_MODES)
        check_choice("fly_mode", self.fly_mode, FLY_MODES)
        if not isinstance(self.gains, ControllerGains):
            raise InvalidInput(f"`gains` must be a ControllerGains, got {type(self.gains).__name__}")
