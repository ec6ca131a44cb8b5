"""Denavit–Hartenberg tables (standard and modified) and their conversion to a chain.

Standard DH (Denavit & Hartenberg 1955; Spong et al. 2006 §3.2): link ``i`` is
``Rz(θ_i) · Tz(d_i) · Tx(a_i) · Rx(α_i)``. Modified DH (Craig 2005 §3.4): link ``i`` is
``Rx(α_{i-1}) · Tx(a_{i-1}) · Rz(θ_i) · Tz(d_i)``, each row holding ``α_{i-1}, a_{i-1}``.
The joint variable ``q_i`` adds to ``θ_i`` (revolute) or ``d_i`` (prismatic); the
row's own ``theta``/``d`` is then the constant offset. Lengths in metres, angles in radians.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from ..errors import InvalidInput
from ..validation import check_choice
from .chain import JOINT_TYPES, KinematicChain

__all__ = ["DH_CONVENTIONS", "DHConvention", "DHRow", "chain_from_dh"]

DHConvention = Literal["standard", "modified"]
DH_CONVENTIONS: tuple[str, ...] = ("standard", "modified")
_FIELDS = ("a", "alpha", "d", "theta")


@dataclass(frozen=True, slots=True)
class DHRow:
    """One row of a DH table.

    Parameters
    ----------
    a : float
        Link length, m.
    alpha : float
        Link twist, rad.
    d : float
        Link offset, m (constant part for a prismatic joint).
    theta : float
        Joint angle offset, rad (the constant angle for a prismatic joint).
    joint : {'revolute', 'prismatic'}
        Which of ``theta`` / ``d`` the joint variable adds to.
    name : str, optional
        Joint name (default ``joint{i+1}``).
    """

    a: float = 0.0
    alpha: float = 0.0
    d: float = 0.0
    theta: float = 0.0
    joint: str = "revolute"
    name: str | None = None


def _row(index: int, row: Any) -> DHRow:
    """Row ``index`` (from 1, as the joints are numbered) of a DH table, validated."""
    if isinstance(row, DHRow):
        values = {f: getattr(row, f) for f in _FIELDS}
        joint, name = row.joint, row.name
    elif isinstance(row, Mapping):
        unknown = sorted(set(row) - {*_FIELDS, "joint", "name"})
        if unknown:
            raise InvalidInput(
                f"DH row {index}: unknown key(s) {', '.join(map(repr, unknown))}; valid keys: "
                "a, alpha, d, theta, joint, name"
            )
        values = {f: row.get(f, 0.0) for f in _FIELDS}
        joint, name = row.get("joint", "revolute"), row.get("name")
    else:
        raise InvalidInput(
            f"DH row {index} must be a DHRow or a mapping with keys a, alpha, d, theta, joint, "
            f"got {type(row).__name__} {row!r} — hint: DHRow(a=0.4318, alpha=0.0)"
        )
    out: dict[str, float] = {}
    for f, v in values.items():
        try:
            x = float(v)
        except (TypeError, ValueError) as exc:
            raise InvalidInput(f"DH row {index}: `{f}` must be a number, got {v!r}") from exc
        if not np.isfinite(x):
            raise InvalidInput(f"DH row {index}: `{f}` must be finite, got {x!r}")
        out[f] = x
    if joint not in JOINT_TYPES:
        raise InvalidInput(
            f"DH row {index}: unknown `joint` {joint!r}; choose one of: {', '.join(JOINT_TYPES)}"
        )
    if name is not None and not isinstance(name, str):
        raise InvalidInput(f"DH row {index}: `name` must be a string, got {name!r}")
    return DHRow(**out, joint=joint, name=name)


def _rx(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def _rz(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _tx(x: float) -> np.ndarray:
    T = np.eye(4)
    T[0, 3] = x
    return T


def _tz(z: float) -> np.ndarray:
    T = np.eye(4)
    T[2, 3] = z
    return T


def parse_rows(rows: Sequence[Any]) -> tuple[DHRow, ...]:
    """Validate a DH table (a sequence of :class:`DHRow` or mappings)."""
    if isinstance(rows, (str, bytes)) or not isinstance(rows, Sequence):
        raise InvalidInput(f"`rows` must be a sequence of DH rows, got {type(rows).__name__}")
    if len(rows) == 0:
        raise InvalidInput("`rows` must hold at least one DH row, got an empty table")
    return tuple(_row(i, r) for i, r in enumerate(rows, start=1))


def chain_from_dh(rows: Sequence[Any], *, convention: str = "standard") -> KinematicChain:
    """Normal-form chain of a DH table.

    Parameters
    ----------
    rows : sequence of DHRow or mapping
        One row per joint, base to tip.
    convention : {'standard', 'modified'}

    Raises
    ------
    InvalidInput
        A row is malformed (the message names the row, from 1, and the field), or the
        convention is unknown.
    """
    check_choice("convention", convention, DH_CONVENTIONS)
    table = parse_rows(rows)
    n = len(table)
    pre, post = [], []  # transform before / after each joint's motion (about local z)
    for r in table:
        rev = r.joint == "revolute"
        if convention == "standard":
            # Rz(θ + q) Tz(d) Tx(a) Rx(α)  |  Rz(θ) Tz(d + q) Tx(a) Rx(α)
            pre.append(np.eye(4) if rev else _rz(r.theta))
            post.append((_rz(r.theta) @ _tz(r.d) if rev else _tz(r.d)) @ _tx(r.a) @ _rx(r.alpha))
        else:
            # Rx(α) Tx(a) Rz(θ + q) Tz(d)  |  Rx(α) Tx(a) Rz(θ) Tz(d + q)
            pre.append(_rx(r.alpha) @ _tx(r.a) @ _rz(r.theta) @ (np.eye(4) if rev else _tz(r.d)))
            post.append(_tz(r.d) if rev else np.eye(4))
    between = np.empty((n + 1, 4, 4))
    between[0] = pre[0]
    for i in range(1, n):
        between[i] = post[i - 1] @ pre[i]
    between[n] = post[n - 1]
    names = tuple(r.name or f"joint{i + 1}" for i, r in enumerate(table))
    return KinematicChain(between, np.array(post), tuple(r.joint for r in table), names)
