"""The binding limit: which quantity of which joint sets a duration or is closest to its limit.

Part of the constraint layer (:mod:`motionstack.limits`). Joints are numbered from 1, as
in every text a user reads.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Binding"]


@dataclass(frozen=True, slots=True)
class Binding:
    """The limit that binds a motion.

    Attributes
    ----------
    quantity : str
        What is limited: ``"velocity"``, ``"acceleration"``, ``"jerk"``, ``"torque"``,
        ``"position"``, a TCP quantity (``"tcp_speed"``, …) or a user constraint's name.
    joint : int or None
        The joint, numbered from 1 (``None`` for a quantity of the tool or the whole motion).
    fraction : float
        Peak over limit (1.0 when the limit sets the duration; ``≤ 1`` when it holds).

    Examples
    --------
    >>> Binding("velocity", 2, 1.0).describe()
    'joint 2 velocity (100 % of its limit)'
    >>> Binding("TCP speed", None, 0.5).label
    'TCP speed'
    """

    quantity: str
    joint: int | None
    fraction: float = 1.0

    @property
    def label(self) -> str:
        """What binds, without the fraction: ``"joint 2 velocity"`` or ``"TCP speed"``."""
        return f"joint {self.joint} {self.quantity}" if self.joint is not None else self.quantity

    def describe(self) -> str:
        """One phrase: ``"joint 2 velocity (100 % of its limit)"``."""
        return f"{self.label} ({100.0 * self.fraction:.3g} % of its limit)"
