"""Cartesian limits: bounds on the tool's linear and angular motion."""

from __future__ import annotations

from dataclasses import dataclass

from ..validation import as_positive_scalar

__all__ = ["CartesianLimits"]


@dataclass(frozen=True, slots=True, kw_only=True)
class CartesianLimits:
    """Bounds on a Cartesian motion (a tool's, or a mobile base's), validated once.

    Units: m/s, m/s², m/s³ (linear, along the path) and rad/s, rad/s², rad/s³ (angular).
    ``None`` = unlimited, except that the linear speed is required. What a motion needs
    beyond it is checked where it is timed: a tool's motion
    (:func:`motionstack.cartesian.plan_pose_trajectory`) needs ``linear_acceleration``, and
    both angular bounds or neither; a mobile base (:mod:`motionstack.mobile`) may bound its
    velocities alone (its yaw rate is ``angular_velocity``).
    When an angular jerk is needed (double-S) but not given, the angular profile takes the
    linear profile's shape: ``angular_jerk = angular_acceleration · linear_jerk / linear_acceleration``.
    """

    linear_velocity: float
    linear_acceleration: float | None = None
    linear_jerk: float | None = None
    angular_velocity: float | None = None
    angular_acceleration: float | None = None
    angular_jerk: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "linear_velocity", as_positive_scalar("linear_velocity", self.linear_velocity))
        for name in ("linear_acceleration", "linear_jerk", "angular_velocity", "angular_acceleration", "angular_jerk"):
            value = getattr(self, name)
            if value is not None:
                object.__setattr__(self, name, as_positive_scalar(name, value))

    @property
    def effective_angular_jerk(self) -> float | None:
        """The angular jerk bound used for double-S timing (see the class notes)."""
        if self.angular_jerk is not None:
            return self.angular_jerk
        if (self.angular_acceleration is not None and self.linear_jerk is not None
                and self.linear_acceleration is not None):
            return self.angular_acceleration * self.linear_jerk / self.linear_acceleration
        return None
