"""Motion instructions: what the interpreters emit and the executor runs.

Programs are data. A PDL2 or AL program is parsed to an AST and interpreted against the
positions file and the simulated I/O into a stream of the instructions below, each
carrying the source line and column it came from. Units are SI (m, rad, s) — the
interpreters convert the programs' mm and degrees at the boundary.

Targets that depend on where the robot is (relative moves, ``NEAR``, ``AWAY``, ``BY``,
``FOR``) stay symbolic here; the executor resolves them against the robot state, since
only it knows the pose reached by the previous motion.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Literal

from ..errors import ProgramLocation
from ..validation import FloatArray

__all__ = [
    "SourceRef",
    "JointTarget",
    "PoseTarget",
    "JointDelta",
    "RelativeTarget",
    "RotateTarget",
    "NearTarget",
    "AwayTarget",
    "PartialTarget",
    "Target",
    "Move",
    "Hand",
    "Delay",
    "WaitFor",
    "SetOutput",
    "SetFrame",
    "SetPayload",
    "CycleStart",
    "Instruction",
    "MoveKind",
    "Frame",
]

MoveKind = Literal["joint", "linear", "circular"]
_NO_LIMITS: Mapping[str, float] = MappingProxyType({})
Frame = Literal["tool", "base"]


@dataclass(frozen=True, slots=True)
class SourceRef:
    """Where an instruction came from: 1-based ``line`` and ``column``, and the line's text."""

    line: int
    column: int = 1
    text: str = ""
    filename: str | None = None

    @property
    def location(self) -> ProgramLocation:
        """The :class:`~motionstack.ProgramLocation` of an error here (the text with a caret under the column)."""
        context = f"{self.text}\n{' ' * max(self.column - 1, 0)}^" if self.text else None
        return ProgramLocation(self.line, self.column, context, self.filename)


@dataclass(frozen=True, slots=True, eq=False)
class JointTarget:
    """An absolute joint configuration (JOINTPOS), rad (m for prismatic joints)."""

    q: FloatArray
    name: str | None = None


@dataclass(frozen=True, slots=True, eq=False)
class PoseTarget:
    """An absolute TCP pose (POSITION) in the world frame, 4×4 (m), with optional PDL2
    configuration string (e.g. ``'S E W'``, or the words ``'left up noflip'``)."""

    T: FloatArray
    config: str | None = None
    name: str | None = None


@dataclass(frozen=True, slots=True, eq=False)
class JointDelta:
    """``MOVE BY {d1, …, dn}``: joint increments from the current configuration, rad."""

    dq: FloatArray


@dataclass(frozen=True, slots=True, eq=False)
class RelativeTarget:
    """``MOVE RELATIVE VEC(x, y, z) IN TOOL|BASE``: translate the TCP by ``offset`` (m)."""

    offset: FloatArray
    frame: Frame


@dataclass(frozen=True, slots=True, eq=False)
class RotateTarget:
    """``MOVE ABOUT VEC(x, y, z) BY angle IN TOOL|BASE``: rotate the tool about the axis
    ``axis`` (a direction, any length > 0) through the TCP by ``angle`` (rad)."""

    axis: FloatArray
    angle: float
    frame: Frame


@dataclass(frozen=True, slots=True, eq=False)
class NearTarget:
    """``MOVE NEAR p BY d``: the pose ``d`` (m) back from ``target`` along its tool
    approach vector (the tool z axis): ``T · Trans(0, 0, −d)``."""

    target: PoseTarget | JointTarget
    distance: float


@dataclass(frozen=True, slots=True, eq=False)
class AwayTarget:
    """``MOVE AWAY d``: from the current pose, ``d`` (m) back along the tool approach vector."""

    distance: float


@dataclass(frozen=True, slots=True, eq=False)
class PartialTarget:
    """``MOVE FOR d TO p``: travel ``distance`` (m) of the way toward ``target``, the
    orientation changing in proportion (a negative distance is measured from ``target``)."""

    distance: float
    target: PoseTarget | JointTarget


Target = JointTarget | PoseTarget | JointDelta | RelativeTarget | RotateTarget | NearTarget | AwayTarget | PartialTarget


@dataclass(frozen=True, slots=True, eq=False)
class Move:
    """One motion statement.

    Attributes
    ----------
    kind : {"joint", "linear", "circular"}
        Interpolation: joint space (default in PDL2 and AL), straight line or arc.
    target : Target
        Destination.
    vias : tuple of Target
        ``CIRCULAR … VIA v`` (exactly one) or AL ``via B, A, D`` (joint-space via points).
    fly : bool
        ``MOVEFLY``: blend into the next motion without stopping at ``target``.
    advance : bool
        ``ADVANCE``: the next statement is interpreted as soon as this motion starts.
    speed_override, acc_override, dec_override : float
        ``$PROG_SPD_OVR`` etc. as fractions (0.5 for 50 %); 1.0 when not given.
    cartesian : mapping of str to float
        The Cartesian limits this motion sets, by the field names of
        :class:`motionstack.limits.CartesianLimits` (SI): ``$LIN_SPD`` for a linear or
        circular motion is ``{"linear_velocity": v}`` (m/s). The executor puts them in
        place of those fields of the run's Cartesian limits; empty (the default): the
        run's limits. Read-only.
    duration : float or None
        AL ``with duration = …``: total duration, s (split between the via segments).
    first_duration : float or None
        AL ``where duration = …``: the first segment's duration, s.
    source : SourceRef
    """

    kind: MoveKind
    target: Target
    source: SourceRef
    vias: tuple[Target, ...] = ()
    fly: bool = False
    advance: bool = False
    speed_override: float = 1.0
    acc_override: float = 1.0
    dec_override: float = 1.0
    cartesian: Mapping[str, float] = field(default_factory=lambda: _NO_LIMITS)
    duration: float | None = None
    first_duration: float | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.cartesian, MappingProxyType):
            object.__setattr__(self, "cartesian", MappingProxyType(dict(self.cartesian)))


@dataclass(frozen=True, slots=True)
class Hand:
    """``OPEN HAND n`` / ``CLOSE HAND n``."""

    hand: int
    action: Literal["open", "close"]
    source: SourceRef


@dataclass(frozen=True, slots=True)
class Delay:
    """``DELAY ms``: hold still for ``seconds``."""

    seconds: float
    source: SourceRef


@dataclass(frozen=True, slots=True)
class WaitFor:
    """``WAIT FOR $DIN[n] = ON|OFF``: hold still until digital input ``input`` reads ``value``.

    The executor asks the simulated I/O when that happens (``SimulatedIO.wait_until``);
    a wait that cannot end within ``timeout`` seconds is a ProgramError naming the line.
    """

    input: int
    value: bool
    source: SourceRef
    timeout: float = 60.0


@dataclass(frozen=True, slots=True)
class SetOutput:
    """``$DOUT[n] := ON|OFF``."""

    output: int
    value: bool
    source: SourceRef


@dataclass(frozen=True, slots=True, eq=False)
class SetFrame:
    """``$BASE := …`` (robot base in the world) or ``$TOOL := …`` (TCP on the flange), 4×4, m."""

    frame: Literal["base", "tool"]
    T: FloatArray
    source: SourceRef


@dataclass(frozen=True, slots=True, eq=False)
class SetPayload:
    """``$TOOL_MASS := …`` (kg) or ``$TOOL_CNTR := …`` (centre of mass in the TCP frame, m).

    The load the tool carries from the next motion on; the field not assigned (``None``)
    keeps its value.
    """

    mass: float | None
    com: FloatArray | None
    source: SourceRef


@dataclass(frozen=True, slots=True)
class CycleStart:
    """Start of cycle ``index`` (0-based) of a ``BEGIN CYCLE`` body (or of the program)."""

    index: int
    source: SourceRef = field(default_factory=lambda: SourceRef(1))


Instruction = Move | Hand | Delay | WaitFor | SetOutput | SetFrame | SetPayload | CycleStart


