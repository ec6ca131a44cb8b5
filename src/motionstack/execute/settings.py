"""How the simulated controller runs programs: periods, default Cartesian limits, controller."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..budget import DEFAULT_MAX_SAMPLES
from ..errors import InvalidInput
from ..limits import CartesianLimits
from ..validation import as_positive_scalar, check_choice
from .controller import ControllerGains
from .modes import DYNAMICS_MODES, FLY_MODES, DynamicsMode, FlyMode

__all__ = ["DEFAULT_CARTESIAN_LIMITS", "ExecutionSettings"]

#: The default Cartesian limits of program motions — one set for ``motionstack run``
#: (programs) and ``motionstack move`` (single Cartesian motions): ``$LIN_SPD`` 0.5 m/s (a
#: moderate industrial tool speed), 2 m/s², 20 m/s³ (double-S timing), tool rotation π rad/s
#: and 4π rad/s².
DEFAULT_CARTESIAN_LIMITS = CartesianLimits(linear_velocity=0.5, linear_acceleration=2.0, linear_jerk=20.0,
                                           angular_velocity=math.pi, angular_acceleration=4 * math.pi)


@dataclass(frozen=True, slots=True, kw_only=True)
class ExecutionSettings:
    """How the simulated controller runs programs.

    Attributes
    ----------
    period, micro_period : float
        Generator and controller periods, s (10 ms and 1 ms; ``micro_period ≤ period``).
    cartesian : CartesianLimits
        The Cartesian limits of LINEAR and CIRCULAR motions
        (:data:`DEFAULT_CARTESIAN_LIMITS`, shared with ``move``): ``linear_velocity`` is
        the default ``$LIN_SPD`` (m/s); the linear acceleration and jerk (m/s², m/s³) and
        the tool rotation's velocity and acceleration (rad/s, rad/s²) are scaled by each
        motion's overrides. The linear jerk and the angular limits must be given (a
        program's motions are double-S and rotate the tool).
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
        A non-positive period or limit, ``micro_period > period``, Cartesian limits
        without a linear jerk or angular limits, a negative ``hand_time``,
        ``gains`` that is not a :class:`ControllerGains`, a sample count that is not
        a positive integer, or an unknown ``dynamics`` or ``fly_mode``.

    Examples
    --------
    >>> from dataclasses import replace
    >>> fast = ExecutionSettings(cartesian=replace(DEFAULT_CARTESIAN_LIMITS, linear_velocity=1.0))
    >>> fast.cartesian.linear_velocity, fast.period, fast.micro_period
    (1.0, 0.01, 0.001)
    """

    period: float = 0.01
    micro_period: float = 0.001
    cartesian: CartesianLimits = DEFAULT_CARTESIAN_LIMITS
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
        for name in ("period", "micro_period", "jerk_factor"):
            object.__setattr__(self, name, as_positive_scalar(name, getattr(self, name)))
        if self.micro_period > self.period:
            raise InvalidInput(f"`micro_period` = {self.micro_period!r} s must not exceed the generator "
                               f"`period` = {self.period!r} s")
        c = self.cartesian
        if not isinstance(c, CartesianLimits):
            raise InvalidInput(f"`cartesian` must be a CartesianLimits, got {type(c).__name__}")
        missing = [n for n in ("linear_jerk", "angular_velocity", "angular_acceleration") if getattr(c, n) is None]
        if missing:
            raise InvalidInput(f"`cartesian` needs {', '.join(f'`{n}`' for n in missing)}: program motions are "
                               "double-S and rotate the tool — give them, e.g. "
                               "dataclasses.replace(DEFAULT_CARTESIAN_LIMITS, linear_velocity=…)")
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
