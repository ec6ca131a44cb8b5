"""Tool (TCP) constraints on pose samples, and user-supplied constraints.

Part of the constraint layer (:mod:`motionstack.limits`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import as_positive_scalar, as_positive_vector
from .constraint import Constraint, Evaluation, PathForm, path_field

__all__ = ["TcpConstraint", "UserConstraint", "tcp_constraints"]


class TcpConstraint(Constraint):
    """A bound on the norm of a tool (TCP) quantity of pose samples.

    Parameters
    ----------
    quantity : {'TCP speed', 'TCP acceleration', 'TCP angular speed', 'TCP angular acceleration'}
    limit : float
        m/s, m/s², rad/s or rad/s².
    """

    _FIELDS = {
        "TCP speed": ("velocity", 1, "m/s"),
        "TCP acceleration": ("acceleration", 2, "m/s²"),
        "TCP angular speed": ("angular_velocity", 1, "rad/s"),
        "TCP angular acceleration": ("angular_acceleration", 2, "rad/s²"),
    }

    def __init__(self, quantity: str, limit: float) -> None:
        if quantity not in self._FIELDS:
            raise InvalidInput(f"`quantity` must be one of {', '.join(map(repr, self._FIELDS))}, got {quantity!r}")
        self.quantity = quantity
        self.field, self.order, self.unit = self._FIELDS[quantity]
        self.limit = as_positive_scalar(quantity, limit)

    def __repr__(self) -> str:
        return f"TcpConstraint({self.quantity!r}, limit={self.limit!r})"

    def limit_of(self, component: int) -> float:
        return self.limit

    def joint_number(self, component: int) -> int | None:
        return None

    def scale_for_ratio(self, ratio: float) -> float:
        return max(1.0, float(ratio) ** (1.0 / self.order))

    def path_form(self, geometry: Any) -> PathForm:
        """TCP speed along a path: ``|p'(s)|²·ṡ² ≤ v²`` (``power = 2``).

        Only ``'TCP speed'`` and ``'TCP angular speed'`` have this form; the TCP
        accelerations are norms of ``p'·s̈ + p''·ṡ²``, not linear in ``(s̈, ṡ²)``.

        Parameters
        ----------
        geometry : object
            With ``tcp_velocity`` (or ``tcp_angular_velocity``), shape (N, 3): the TCP's
            linear (angular) velocity per unit path speed, ``dp/ds``.
        """
        if self.order != 1:
            raise InvalidInput(
                f"{self.quantity!r} has no path form linear in (s̈, ṡ²) — hint: bound the joint "
                "accelerations, or check it afterwards with `evaluate`")
        name = "tcp_velocity" if self.field == "velocity" else "tcp_angular_velocity"
        dp = path_field(geometry, name, f"the {self.quantity} constraint")
        n2 = np.sum(dp * dp, axis=1)[:, None]
        zero = np.zeros_like(n2)
        return PathForm(self, "second-order", zero, n2, zero, np.full(n2.shape, -np.inf),
                        np.full(n2.shape, self.limit ** 2), 2)

    def evaluate(self, samples: Any) -> Evaluation:
        norm = np.linalg.norm(getattr(samples, self.field), axis=1)[:, None]
        ratio = norm / self.limit
        worst = float(np.max(ratio)) if ratio.size else 0.0
        return Evaluation(self, samples.t, norm, ratio, self.scale_for_ratio(worst))


class UserConstraint(Constraint):
    """A user-supplied bound ``|f(samples)| ≤ limit``.

    Parameters
    ----------
    quantity : str
        Name used in messages.
    function : callable
        ``function(samples) -> array (N, m)`` of the constrained value (SI).
    limit : float or array_like, shape (m,)
        Positive limit(s).
    order : int, optional
        How the value scales with a uniform stretch ``k`` (as ``1/kᵒʳᵈᵉʳ``); ``None`` if a
        stretch does not help.
    per_joint : bool
        Whether column ``i`` is joint ``i + 1`` (else the message names the component).
    """

    def __init__(self, quantity: str, function: Callable[[Any], ArrayLike], limit: ArrayLike, *,
                 order: int | None = None, unit: str = "", per_joint: bool = True) -> None:
        if not callable(function):
            raise InvalidInput(f"`function` must be callable, got {function!r}")
        if order is not None and (isinstance(order, bool) or not isinstance(order, int) or order < 1):
            raise InvalidInput(f"`order` must be a positive integer or None, got {order!r}")
        self.quantity = str(quantity)
        self.function = function
        self.limit = as_positive_vector("limit", np.atleast_1d(limit))
        self.order = order
        self.unit = unit
        self.per_joint = per_joint

    def __repr__(self) -> str:
        return f"UserConstraint({self.quantity!r}, limit={self.limit!r}, order={self.order!r})"

    def limit_of(self, component: int) -> float:
        return float(self.limit[component if self.limit.shape[0] > 1 else 0])

    def joint_number(self, component: int) -> int | None:
        return component + 1 if self.per_joint else None

    def scale_for_ratio(self, ratio: float) -> float:
        if self.order is None:
            return super().scale_for_ratio(ratio)
        return max(1.0, float(ratio) ** (1.0 / self.order))

    def evaluate(self, samples: Any) -> Evaluation:
        values = np.asarray(self.function(samples), dtype=float)
        if values.ndim == 1:
            values = values[:, None]
        if values.ndim != 2 or values.shape[0] != len(samples.t):
            raise InvalidInput(
                f"constraint {self.quantity!r}: `function` must return shape (N, m) for N = {len(samples.t)} "
                f"samples, got {values.shape}")
        if not np.all(np.isfinite(values)):
            raise InvalidInput(f"constraint {self.quantity!r}: `function` returned NaN or inf")
        ratio = np.abs(values) / self.limit
        worst = float(np.max(ratio)) if ratio.size else 0.0
        return Evaluation(self, samples.t, values, ratio, self.scale_for_ratio(worst))


def tcp_constraints(limits: Any) -> tuple[Constraint, ...]:
    """The tool constraints of a :class:`~motionstack.limits.CartesianLimits` (speed, and the
    acceleration and angular bounds that are given)."""
    out: list[Constraint] = [TcpConstraint("TCP speed", limits.linear_velocity)]
    if limits.linear_acceleration is not None:
        out.append(TcpConstraint("TCP acceleration", limits.linear_acceleration))
    if limits.angular_velocity is not None:
        out.append(TcpConstraint("TCP angular speed", limits.angular_velocity))
    if limits.angular_acceleration is not None:
        out.append(TcpConstraint("TCP angular acceleration", limits.angular_acceleration))
    return tuple(out)
