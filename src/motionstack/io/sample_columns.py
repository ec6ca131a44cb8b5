"""The one column schema of exported samples: names that carry their unit.

Every tabular sample file motionstack writes (CSV, JSON, NPZ, Parquet) uses these column
names, in this order; joints are numbered from 1 and each column states its own unit:

==========================  ==========================================================
``t_s``                     time, s
``q<j>_<u>``                position of joint j: ``rad``/``deg`` (revolute), ``m``/``mm`` (prismatic)
``qd<j>_<u>_per_s``         velocity of joint j
``qdd<j>_<u>_per_s2``       acceleration of joint j
``tau<j>_Nm`` / ``tau<j>_N``  optional: torque (revolute, N·m) or force (prismatic, N)
``x_<l> y_<l> z_<l>``       optional: TCP position, ``m`` or ``mm``
``A_<a> B_<a> C_<a>``       optional: TCP orientation as ZYZ Euler angles ``R = Rz(A)·Ry(B)·Rz(C)``
                            (:func:`motionstack.spatial.pose_to_position`), ``rad`` or ``deg``
==========================  ==========================================================

Velocities and accelerations are optional as a whole (every joint or none), so a file
with ``t_s`` and positions only is valid. Readers accept the columns in any order.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import InvalidInput
from ..quoting import short_repr

__all__ = ["ANGLE_UNITS", "LENGTH_UNITS", "ColumnLayout", "column_names", "column_units", "parse_columns"]

ANGLE_UNITS = {"rad": 1.0, "deg": math.pi / 180.0}   # unit → factor to SI
LENGTH_UNITS = {"m": 1.0, "mm": 1e-3}
_JOINT = re.compile(r"^(q|qd|qdd)([1-9][0-9]*)_(rad|deg|m|mm)(_per_s|_per_s2)?$")
_TORQUE = re.compile(r"^tau([1-9][0-9]*)_(Nm|N)$")
_TCP = re.compile(r"^([xyzABC])_(m|mm|rad|deg)$")
_SUFFIX = {"q": None, "qd": "_per_s", "qdd": "_per_s2"}
_KINDS = ("q", "qd", "qdd", "tau")
TCP_NAMES = ("x", "y", "z", "A", "B", "C")
_EXPECTED = "expected t_s, q<j>_<rad|deg|m|mm>, qd<j>_<unit>_per_s, qdd<j>_<unit>_per_s2, tau<j>_<Nm|N>, x_m … C_deg"


def _check_units(angle_unit: str, length_unit: str) -> None:
    if angle_unit not in ANGLE_UNITS:
        raise InvalidInput(f"`angle_unit` must be 'rad' or 'deg', got {short_repr(angle_unit)}")
    if length_unit not in LENGTH_UNITS:
        raise InvalidInput(f"`length_unit` must be 'm' or 'mm', got {short_repr(length_unit)}")


def column_names(joint_types: Sequence[str], *, torque: bool = False, tcp: bool = False,
                 velocity: bool = True, acceleration: bool = True,
                 angle_unit: str = "rad", length_unit: str = "m") -> list[str]:
    """The column names of a sample table, in file order.

    Parameters
    ----------
    joint_types : sequence of {'revolute', 'prismatic'}
        One per joint.
    torque, tcp, velocity, acceleration : bool
        Whether those columns are present.
    angle_unit : {'rad', 'deg'}
        Unit of revolute joints and of the TCP angles A, B, C.
    length_unit : {'m', 'mm'}
        Unit of prismatic joints and of the TCP position x, y, z.

    Examples
    --------
    >>> column_names(("revolute", "prismatic"), angle_unit="deg", length_unit="mm", torque=True)
    ['t_s', 'q1_deg', 'q2_mm', 'qd1_deg_per_s', 'qd2_mm_per_s', 'qdd1_deg_per_s2', 'qdd2_mm_per_s2', 'tau1_Nm', 'tau2_N']
    """
    _check_units(angle_unit, length_unit)
    units = []
    for j, kind in enumerate(joint_types, 1):
        if kind not in ("revolute", "prismatic"):
            raise InvalidInput(f"joint {j}: unknown joint type {short_repr(kind)}; choose 'revolute' or 'prismatic'")
        units.append(angle_unit if kind == "revolute" else length_unit)
    names = ["t_s"] + [f"q{j}_{u}" for j, u in enumerate(units, 1)]
    if velocity:
        names += [f"qd{j}_{u}_per_s" for j, u in enumerate(units, 1)]
    if acceleration:
        names += [f"qdd{j}_{u}_per_s2" for j, u in enumerate(units, 1)]
    if torque:
        names += [f"tau{j}_{'Nm' if k == 'revolute' else 'N'}" for j, k in enumerate(joint_types, 1)]
    if tcp:
        names += [f"{c}_{length_unit}" for c in "xyz"] + [f"{c}_{angle_unit}" for c in "ABC"]
    return names


def column_units(names: Sequence[str]) -> dict[str, str]:
    """Each column's unit as plain text (``'deg/s'``, ``'N*m'``), for a JSON ``units`` object.

    Examples
    --------
    >>> column_units(["t_s", "q1_deg", "qd1_deg_per_s", "qdd1_deg_per_s2", "tau1_Nm", "x_mm"])
    {'t_s': 's', 'q1_deg': 'deg', 'qd1_deg_per_s': 'deg/s', 'qdd1_deg_per_s2': 'deg/s^2', 'tau1_Nm': 'N*m', 'x_mm': 'mm'}
    """
    out = {}
    for name in names:
        unit = name.split("_", 1)[1].replace("_per_s2", "/s^2").replace("_per_s", "/s")
        out[name] = "N*m" if unit == "Nm" else unit
    return out


@dataclass(frozen=True, slots=True)
class ColumnLayout:
    """Where each quantity is in a table and the factor that turns it into SI.

    Attributes
    ----------
    time : int
        Column index of ``t_s``.
    joint_types : tuple of str
        One per joint, from the units (rad/deg → revolute, m/mm → prismatic).
    index : dict
        ``'q'``, ``'qd'``, ``'qdd'``, ``'tau'`` → column indices per joint, and ``'tcp'`` →
        the indices of x, y, z, A, B, C; a missing quantity is absent.
    scale : dict
        Same keys → factors to SI (arrays of the same length).
    """

    time: int
    joint_types: tuple[str, ...]
    index: dict[str, np.ndarray]
    scale: dict[str, np.ndarray]


def parse_columns(names: Sequence[str], origin: str, *, where: str = "column") -> ColumnLayout:
    """Read a header: which column holds what, in which unit.

    Parameters
    ----------
    names : sequence of str
        The column names, in file order.
    origin : str
        The file, for messages (``"samples file 'a.csv'"``).
    where : str
        How a column is located in messages: ``'column'`` gives ``"row 1, column 3"``
        (CSV); anything else gives ``"<where> 'q1_deg'"``.

    Raises
    ------
    InvalidInput
        An unknown or repeated name, no ``t_s``, joints not numbered 1…n without gaps, a
        quantity given for some joints only, units that disagree on a joint's type, or an
        incomplete TCP pose — one line naming the column.
    """
    def at(i: int) -> str:
        return f"{origin}, row 1, column {i + 1}" if where == "column" else f"{origin}, {where} {short_repr(names[i])}"

    time = None
    found: dict[str, dict[int, tuple[int, float, str]]] = {k: {} for k in _KINDS}
    tcp: dict[str, tuple[int, float]] = {}
    seen: dict[str, int] = {}
    for i, raw in enumerate(names):
        name = str(raw).strip()
        if name in seen:
            raise InvalidInput(f"{at(i)}: column {short_repr(name)} appears twice (first at column {seen[name] + 1})")
        seen[name] = i
        if name == "t_s":
            time = i
            continue
        if m := _JOINT.match(name):
            kind, j, unit, suffix = m.group(1), int(m.group(2)), m.group(3), m.group(4)
            if suffix != _SUFFIX[kind]:
                raise InvalidInput(f"{at(i)}: column {short_repr(name)} has the wrong unit suffix — "
                                   f"{kind}<j>_<unit>{_SUFFIX[kind] or ''} is expected")
            joint_type = "revolute" if unit in ANGLE_UNITS else "prismatic"
            factor = ANGLE_UNITS.get(unit) or LENGTH_UNITS[unit]
            found[kind][j] = (i, factor, joint_type)
        elif m := _TORQUE.match(name):
            found["tau"][int(m.group(1))] = (i, 1.0, "revolute" if m.group(2) == "Nm" else "prismatic")
        elif m := _TCP.match(name):
            axis, unit = m.group(1), m.group(2)
            if (axis in "xyz") != (unit in LENGTH_UNITS):
                raise InvalidInput(f"{at(i)}: column {short_repr(name)}: "
                                   f"{'x, y, z are lengths (m, mm)' if axis in 'xyz' else 'A, B, C are angles (rad, deg)'}")
            tcp[axis] = (i, ANGLE_UNITS.get(unit) or LENGTH_UNITS[unit])
        else:
            raise InvalidInput(f"{at(i)}: unknown column {short_repr(name)} — {_EXPECTED}")
    if time is None:
        raise InvalidInput(f"{origin}: no time column `t_s` — the first column should be t_s (seconds)")
    if not found["q"]:
        raise InvalidInput(f"{origin}: no joint position columns (q1_rad, q1_deg, q1_m or q1_mm …)")
    dof = max(found["q"])
    missing = sorted(set(range(1, dof + 1)) - set(found["q"]))
    if missing:
        raise InvalidInput(f"{origin}: no position column for joint {missing[0]} (joints are numbered 1…{dof} without gaps)")
    types = tuple(found["q"][j][2] for j in range(1, dof + 1))
    index: dict[str, np.ndarray] = {}
    scale: dict[str, np.ndarray] = {}
    for kind in _KINDS:
        cols = found[kind]
        if not cols:
            continue
        extra = sorted(set(cols) - set(range(1, dof + 1)))
        if extra:
            raise InvalidInput(f"{at(cols[extra[0]][0])}: joint {extra[0]} has no position column (there are {dof} joints)")
        absent = sorted(set(range(1, dof + 1)) - set(cols))
        if absent:
            raise InvalidInput(f"{origin}: `{kind}` columns are given for some joints but not joint {absent[0]} — "
                               "give them for every joint or for none")
        for j in range(1, dof + 1):
            if cols[j][2] != types[j - 1]:
                raise InvalidInput(f"{at(cols[j][0])}: the unit of {short_repr(names[cols[j][0]])} says joint {j} is "
                                   f"{cols[j][2]}, its position column says {types[j - 1]}")
        index[kind] = np.array([cols[j][0] for j in range(1, dof + 1)], dtype=np.intp)
        scale[kind] = np.array([cols[j][1] for j in range(1, dof + 1)])
    if tcp:
        absent_axes = [a for a in TCP_NAMES if a not in tcp]
        if absent_axes:
            raise InvalidInput(f"{origin}: the TCP pose needs all of x, y, z, A, B, C; {absent_axes[0]} is missing")
        index["tcp"] = np.array([tcp[a][0] for a in TCP_NAMES], dtype=np.intp)
        scale["tcp"] = np.array([tcp[a][1] for a in TCP_NAMES])
    return ColumnLayout(time, types, index, scale)
