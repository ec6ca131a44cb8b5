"""Joint samples as one table in SI, the unit every sample file is written from and read into.

A :class:`SampleTable` holds time, positions and (optionally) velocities, accelerations,
torques and the TCP pose of a sampled joint motion, in SI units (s, rad or m, N·m or N),
with each joint's name and type. Writers turn it into a file (the unit of each column is
chosen at writing and stated in the column name); readers return it, back in SI.

:meth:`SampleTable.trajectory` makes the samples a joint :class:`~motionstack.Trajectory`
again: a :class:`~motionstack.timing.PiecewisePolynomial` through every stored sample —
quintic Hermite pieces when positions, velocities and accelerations are stored (exact in
all three at the stored times, C² between them), cubic Hermite with positions and
velocities (C¹), linear pieces with positions only.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..quoting import short_repr
from ..spatial import pose_to_position
from ..timing import PiecewisePolynomial
from ..trajectory import JointSamples
from ..validation import FloatArray
from .sample_columns import ANGLE_UNITS, LENGTH_UNITS, ColumnLayout, column_names

__all__ = ["SampleTable"]


def _sample_label(i: int) -> str:
    return f"sample {i + 1}"


def _matrix(name: str, value: ArrayLike | None, n: int, width: int, label: Callable[[int], str]) -> FloatArray | None:
    if value is None:
        return None
    try:
        arr = np.array(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise InvalidInput(f"`{name}` must be numeric, got {short_repr(value)}") from None
    if arr.ndim == 1 and width == 1:
        arr = arr[:, None]
    if arr.shape != (n, width):
        raise InvalidInput(f"wrong argument size: `{name}` expected shape ({n}, {width}), got {arr.shape}")
    bad = ~np.isfinite(arr)
    if bad.any():
        i, j = (int(v) for v in np.argwhere(bad)[0])
        part = f"{'xyzABC'[j]}" if name == "tcp" else f"joint {j + 1}"
        raise InvalidInput(f"`{name}` at {label(i)}, {part} must be finite, got {arr[i, j]!r}")
    return arr


@dataclass(frozen=True, slots=True, eq=False)
class SampleTable:
    """Sampled joint states in SI, with the joints' names and types.

    Parameters
    ----------
    t : array_like, shape (N,)
        Times, s, strictly increasing, N ≥ 1.
    q : array_like, shape (N, dof)
        Positions, rad (m for prismatic joints).
    qd, qdd : array_like, shape (N, dof), optional
        Velocities (/s) and accelerations (/s²).
    torque : array_like, shape (N, dof), optional
        Joint torques, N·m (forces, N, for prismatic joints).
    tcp : array_like, shape (N, 6) or (N, 4, 4), optional
        TCP pose per sample: ``x, y, z`` (m), ``A, B, C`` (rad, ZYZ) or 4×4 transforms.
    joint_types : sequence of {'revolute', 'prismatic'}, optional
        One per joint; default all revolute.
    joint_names : sequence of str, optional
        One per joint; default ``joint1 … jointn``.

    Raises
    ------
    InvalidInput
        Wrong shapes, non-finite values, times not strictly increasing, unknown joint
        types, or names not one per joint (joints and samples numbered from 1).

    Examples
    --------
    >>> import numpy as np
    >>> table = SampleTable(t=[0.0, 1.0], q=[[0.0], [1.0]], qd=[[0.0], [0.0]], qdd=[[0.0], [0.0]])
    >>> float(table.trajectory().sample(0.5).q[0, 0])     # the quintic rest-to-rest midpoint
    0.5
    """

    t: FloatArray
    q: FloatArray
    qd: FloatArray | None = None
    qdd: FloatArray | None = None
    torque: FloatArray | None = None
    tcp: FloatArray | None = None
    joint_types: tuple[str, ...] = ()
    joint_names: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        self._validate(_sample_label)

    def _validate(self, label: Callable[[int], str]) -> None:
        t = np.array(self.t, dtype=np.float64) if not isinstance(self.t, np.ndarray) else self.t.astype(np.float64)
        if t.ndim != 1 or t.shape[0] < 1:
            raise InvalidInput(f"`t` must be a 1-D array of at least one time, got shape {t.shape}")
        if not np.all(np.isfinite(t)):
            i = int(np.flatnonzero(~np.isfinite(t))[0])
            raise InvalidInput(f"`t` at {label(i)} must be finite, got {t[i]!r}")
        step = np.diff(t)
        if np.any(step <= 0.0):
            i = int(np.flatnonzero(step <= 0.0)[0]) + 1
            raise InvalidInput(f"`t` must increase strictly, but {label(i)} (t = {t[i]:.9g} s) does not come after "
                               f"{label(i - 1)} (t = {t[i - 1]:.9g} s)")
        n = t.shape[0]
        try:
            q = None if self.q is None else np.array(self.q, dtype=np.float64)
        except (TypeError, ValueError):
            raise InvalidInput(f"`q` must be numeric, got {short_repr(self.q)}") from None
        if q is None or q.ndim != 2 or q.shape[0] != n or q.shape[1] < 1:
            raise InvalidInput(f"wrong argument size: `q` expected shape ({n}, dof) with dof ≥ 1, "
                               f"got {None if q is None else q.shape}")
        dof = q.shape[1]
        q = _matrix("q", q, n, dof, label)
        tcp = self.tcp
        if tcp is not None:
            try:
                tcp = np.array(tcp, dtype=np.float64)
            except (TypeError, ValueError):
                raise InvalidInput(f"`tcp` must be numeric, got {short_repr(self.tcp)}") from None
            if tcp.ndim == 3 and tcp.shape[1:] == (4, 4):
                if tcp.shape[0] != n:
                    raise InvalidInput(f"wrong argument size: `tcp` expected {n} poses, got {tcp.shape[0]}")
                tcp = pose_to_position(tcp)
            tcp = _matrix("tcp", tcp, n, 6, label)
        types = tuple(self.joint_types) if self.joint_types else ("revolute",) * dof
        if len(types) != dof:
            raise InvalidInput(f"wrong argument size: `joint_types` expected {dof} (one per joint), got {len(types)}")
        for j, kind in enumerate(types, 1):
            if kind not in ("revolute", "prismatic"):
                raise InvalidInput(f"joint {j}: unknown joint type {short_repr(kind)}; choose 'revolute' or 'prismatic'")
        names = tuple(str(s) for s in self.joint_names) if self.joint_names else tuple(f"joint{j}" for j in range(1, dof + 1))
        if len(names) != dof:
            raise InvalidInput(f"wrong argument size: `joint_names` expected {dof} (one per joint), got {len(names)}")
        if len(set(names)) != dof:
            raise InvalidInput(f"`joint_names` must be distinct, got {short_repr(list(names))}")
        values = {"t": t, "q": q, "qd": _matrix("qd", self.qd, n, dof, label),
                  "qdd": _matrix("qdd", self.qdd, n, dof, label), "torque": _matrix("torque", self.torque, n, dof, label),
                  "tcp": tcp, "joint_types": types, "joint_names": names}
        for key, value in values.items():
            if isinstance(value, np.ndarray):
                value.setflags(write=False)
            object.__setattr__(self, key, value)

    # -- construction --------------------------------------------------------------------
    @classmethod
    def from_samples(cls, samples: JointSamples, *, joint_types: Sequence[str] | None = None,
                     joint_names: Sequence[str] | None = None, torque: ArrayLike | None = None,
                     tcp: ArrayLike | None = None) -> SampleTable:
        """A table of ``samples`` (positions, velocities, accelerations) plus optional torque and TCP pose.

        Raises
        ------
        InvalidInput
            ``samples`` is not a :class:`~motionstack.trajectory.Samples`, or as the constructor.
        """
        if not isinstance(samples, JointSamples):
            raise InvalidInput(f"`samples` must be a JointSamples, got {type(samples).__name__}")
        return cls(t=samples.t, q=samples.q, qd=samples.qd, qdd=samples.qdd, torque=torque, tcp=tcp,
                   joint_types=tuple(joint_types or ()), joint_names=tuple(joint_names or ()))

    @classmethod
    def from_matrix(cls, data: FloatArray, layout: ColumnLayout, *, joint_names: Sequence[str] | None = None,
                    label: Callable[[int], str] = _sample_label) -> SampleTable:
        """A table from the columns of ``data`` (shape (N, columns), file units) as ``layout`` says.

        ``label(i)`` names sample ``i`` in messages (``"row 5"`` for a CSV).
        """
        def get(key: str) -> FloatArray | None:
            return data[:, layout.index[key]] * layout.scale[key] if key in layout.index else None

        table = object.__new__(cls)
        for key, value in (("t", data[:, layout.time]), ("q", get("q")), ("qd", get("qd")), ("qdd", get("qdd")),
                           ("torque", get("tau")), ("tcp", get("tcp")), ("joint_types", layout.joint_types),
                           ("joint_names", tuple(joint_names or ()))):
            object.__setattr__(table, key, value)
        table._validate(label)
        return table

    # -- views ---------------------------------------------------------------------------
    @property
    def dof(self) -> int:
        """Number of joints."""
        return int(self.q.shape[1])

    def __len__(self) -> int:
        return int(self.t.shape[0])

    def columns(self, *, angle_unit: str = "rad", length_unit: str = "m") -> tuple[list[str], FloatArray]:
        """Column names (:mod:`~motionstack.io.sample_columns`) and the values in those units, shape (N, columns)."""
        names = column_names(self.joint_types, torque=self.torque is not None, tcp=self.tcp is not None,
                             velocity=self.qd is not None, acceleration=self.qdd is not None,
                             angle_unit=angle_unit, length_unit=length_unit)
        rev = np.array([k == "revolute" for k in self.joint_types])
        joint = np.where(rev, 1.0 / ANGLE_UNITS[angle_unit], 1.0 / LENGTH_UNITS[length_unit])
        parts = [self.t[:, None], self.q * joint]
        parts += [a * joint for a in (self.qd, self.qdd) if a is not None]
        if self.torque is not None:
            parts.append(self.torque)
        if self.tcp is not None:
            parts.append(self.tcp * np.repeat([1.0 / LENGTH_UNITS[length_unit], 1.0 / ANGLE_UNITS[angle_unit]], 3))
        return names, np.hstack(parts)

    def trajectory(self) -> PiecewisePolynomial:
        """The joint trajectory through the samples, time shifted to start at 0.

        Quintic Hermite pieces with positions, velocities and accelerations stored; cubic
        Hermite with positions and velocities; linear with positions only. Sampling it at
        ``t - t[0]`` returns the stored values (to rounding).

        Examples
        --------
        >>> import numpy as np
        >>> t = np.linspace(0.0, 1.0, 11)
        >>> table = SampleTable(t=t, q=(t**3)[:, None], qd=(3 * t**2)[:, None], qdd=(6 * t)[:, None])
        >>> traj = table.trajectory()
        >>> bool(abs(traj.sample(0.55).q[0, 0] - 0.55**3) < 1e-12)   # a cubic is reproduced exactly
        True
        """
        t = self.t - self.t[0]
        dof, n = self.dof, len(self)
        if n == 1:
            return PiecewisePolynomial(np.zeros(2), self.q.T[:, None, :1].copy())
        h = np.diff(t)[:, None]
        p0, p1 = self.q[:-1], self.q[1:]
        if self.qd is None:
            coeffs = np.stack([p0, (p1 - p0) / h], axis=-1)
        elif self.qdd is None:
            v0, v1 = self.qd[:-1], self.qd[1:]
            d, dv = p1 - p0 - v0 * h, v1 - v0
            coeffs = np.stack([p0, v0, (3.0 * d - dv * h) / h**2, (dv * h - 2.0 * d) / h**3], axis=-1)
        else:
            v0, v1, a0, a1 = self.qd[:-1], self.qd[1:], self.qdd[:-1], self.qdd[1:]
            d = p1 - p0 - v0 * h - 0.5 * a0 * h**2
            dv = v1 - v0 - a0 * h
            da = (a1 - a0) * h**2
            coeffs = np.stack([p0, v0, 0.5 * a0, (10.0 * d - 4.0 * dv * h + 0.5 * da) / h**3,
                               (-15.0 * d + 7.0 * dv * h - da) / h**4, (6.0 * d - 3.0 * dv * h + 0.5 * da) / h**5],
                              axis=-1)
        return PiecewisePolynomial(t, np.ascontiguousarray(coeffs.transpose(1, 0, 2)).reshape(dof, n - 1, -1))

    def samples(self) -> JointSamples:
        """The stored samples as :class:`~motionstack.trajectory.Samples` at the stored times.

        Velocities, accelerations and jerks that are not stored come from :meth:`trajectory`.
        """
        s = self.trajectory().sample(self.t - self.t[0])
        return JointSamples(self.t.copy(), self.q.copy(), s.qd if self.qd is None else self.qd.copy(),
                       s.qdd if self.qdd is None else self.qdd.copy(), s.qddd)

    def __repr__(self) -> str:
        parts = [p for p, a in (("qd", self.qd), ("qdd", self.qdd), ("torque", self.torque), ("tcp", self.tcp))
                 if a is not None]
        return (f"SampleTable(samples={len(self)}, dof={self.dof}, t=[{self.t[0]:.6g}, {self.t[-1]:.6g}] s"
                f"{', with ' + ', '.join(parts) if parts else ''})")
