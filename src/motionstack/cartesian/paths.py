"""Geometric Cartesian paths with arc-length parameterisation ([Rocco, pp. 83–90]).

A path is geometry without time: ``p(s)`` for ``s ∈ [0, length]`` (m), with its first and
second derivatives with respect to ``s`` (``p′`` is the unit tangent, ``p″ = κ·n``) and its
frame (tangent, normal, binormal). All evaluations are vectorised over arrays of ``s``;
values outside ``[0, length]`` clamp to the ends.

* :class:`Line` — ``p(s) = pi + s·(pf − pi)/‖pf − pi‖``;
* :class:`Arc` / :class:`Circle` — ``p(s) = c + R(cos(s/R)·u + sin(s/R)·w)``, and
  :meth:`Arc.through` three points (PDL2 ``MOVE CIRCULAR TO p VIA v``);
* :class:`QuadraticBlend` — the geometric trace of a constant-acceleration over-fly
  (a quadratic Bézier whose control point is the corner);
* :class:`CompositePath` and :func:`polyline` — segments joined end to end, corners
  over-flown with quadratic blends.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Sequence
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import FloatArray, as_float_array, as_positive_scalar

__all__ = ["Path", "Stationary", "Line", "Arc", "Circle", "QuadraticBlend", "CompositePath", "Polyline", "polyline", "as_point"]

_LENGTH_EPS = 1e-9  # m: shorter lines are "zero length"
#: Largest accepted coordinate or radius, m: far beyond any workspace, and small enough that
#: lengths, speeds and times computed from it never overflow to infinity.
MAX_COORDINATE = 1e9


def _within_reach(name: str, p: FloatArray) -> FloatArray:
    big = np.flatnonzero(np.abs(p).reshape(-1) > MAX_COORDINATE)
    if big.size:
        i = int(big[0])
        idx = np.unravel_index(i, p.shape) if p.ndim else ()
        where = f"[{', '.join(map(str, idx))}]" if idx else ""
        raise InvalidInput(f"`{name}{where}` = {float(p.reshape(-1)[i]):.6g} m is beyond ±{MAX_COORDINATE:.0e} m "
                           "— coordinates are in metres")
    return p
_COLLINEAR_EPS = 1e-9  # relative: three points closer to a line than this are collinear
_CORNER_EPS = 1e-6  # rad: tangent directions differing by more than this make a sharp corner
_GL_X, _GL_W = np.polynomial.legendre.leggauss(24)


def as_point(name: str, value: ArrayLike, *, dim: int | None = 3) -> FloatArray:
    """A finite point (or vector) of ``dim`` coordinates (2 or 3 when ``dim`` is None)."""
    p = as_float_array(name, value)
    if p.ndim != 1 or (dim is not None and p.shape[0] != dim) or (dim is None and p.shape[0] not in (2, 3)):
        want = f"{dim}" if dim is not None else "2 or 3"
        raise InvalidInput(f"`{name}` must be a point with {want} coordinates, got shape {p.shape}")
    return _within_reach(name, p)


@runtime_checkable
class Path(Protocol):
    """Geometry without time, parameterised by arc length ``s`` (m)."""

    @property
    def length(self) -> float:
        """Arc length, m."""
        ...

    def point(self, s: ArrayLike) -> FloatArray:
        """Points ``p(s)``, shape (N, dim), m."""
        ...

    def derivatives(self, s: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(p, p′, p″)`` at arc lengths ``s``, each (N, dim)."""
        ...

    def third_derivative(self, s: ArrayLike) -> FloatArray:
        """``p‴`` at arc lengths ``s``, (N, dim), 1/m²."""
        ...


def _as_s(s: ArrayLike, length: float) -> FloatArray:
    arr = np.atleast_1d(as_float_array("s", s))
    if arr.ndim != 1:
        raise InvalidInput(f"`s` must be a scalar or 1-D, got shape {arr.shape}")
    return np.clip(arr, 0.0, length)


class _PathBase(ABC):
    """Shared helpers: ``point``, ``tangent``, ``curvature`` and ``frame`` from ``derivatives``."""

    length: float

    @abstractmethod
    def derivatives(self, s: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(p, p′, p″)`` at arc lengths ``s`` (m), each of shape (N, dim)."""

    @abstractmethod
    def third_derivative(self, s: ArrayLike) -> FloatArray:
        """``p‴ = d³p/ds³`` at arc lengths ``s`` (m), shape (N, dim), 1/m² (the TCP jerk needs it)."""

    def point(self, s: ArrayLike) -> FloatArray:
        """Points ``p(s)``, shape (N, dim)."""
        return self.derivatives(s)[0]

    def tangent(self, s: ArrayLike) -> FloatArray:
        """Unit tangents ``dp/ds``, shape (N, dim)."""
        return self.derivatives(s)[1]

    def curvature(self, s: ArrayLike) -> FloatArray:
        """Curvature ``κ = ‖d²p/ds²‖``, 1/m, shape (N,)."""
        return np.linalg.norm(self.derivatives(s)[2], axis=-1)

    def frame(self, s: ArrayLike) -> FloatArray:
        """Frenet frames as rotation matrices with columns (t, n, b), shape (N, 3, 3).

        Where the curvature vanishes (lines) the normal is any fixed unit vector
        perpendicular to the tangent, chosen consistently along the path.
        """
        _, t, k = self.derivatives(s)
        if t.shape[1] != 3:
            raise InvalidInput("`frame` needs a 3-D path")
        kn = np.linalg.norm(k, axis=1)
        n = np.empty_like(t)
        curved = kn > 1e-12
        n[curved] = k[curved] / kn[curved, None]
        if np.any(~curved):
            ref = np.where(np.abs(t[~curved, 2:3]) < 0.9, np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0]))
            m = np.cross(np.cross(t[~curved], ref), t[~curved])
            n[~curved] = m / np.linalg.norm(m, axis=1, keepdims=True)
        b = np.cross(t, n)
        return np.stack([t, n, b], axis=-1)


class Stationary(_PathBase):
    """A path of zero length: the tool point stays at ``point`` (pure reorientation)."""

    length = 0.0

    def __init__(self, point: ArrayLike) -> None:
        self.p = as_point("point", point, dim=None)

    def derivatives(self, s: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(p, 0, 0)`` for every ``s``."""
        n = np.atleast_1d(np.asarray(s, dtype=float)).shape[0]
        p = np.broadcast_to(self.p, (n, self.p.shape[0])).copy()
        return p, np.zeros_like(p), np.zeros_like(p)

    def third_derivative(self, s: ArrayLike) -> FloatArray:
        """Zero for every ``s``."""
        return np.zeros((np.atleast_1d(np.asarray(s, dtype=float)).shape[0], self.p.shape[0]))


class Line(_PathBase):
    """The segment from ``p0`` to ``p1`` (2-D or 3-D), parameterised by arc length."""

    def __init__(self, p0: ArrayLike, p1: ArrayLike) -> None:
        self.p0 = as_point("p0", p0, dim=None)
        self.p1 = as_point("p1", p1, dim=self.p0.shape[0])
        d = self.p1 - self.p0
        self.length = float(np.linalg.norm(d))
        if self.length < _LENGTH_EPS:
            raise InvalidInput(
                f"zero-length line: `p0` and `p1` coincide ({self.p0.tolist()}) — give two distinct points"
            )
        self.direction = d / self.length

    def derivatives(self, s: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(p, p′, p″)`` at ``s``, each shape (N, dim)."""
        s = _as_s(s, self.length)
        p = self.p0 + s[:, None] * self.direction
        return p, np.broadcast_to(self.direction, p.shape).copy(), np.zeros_like(p)

    def third_derivative(self, s: ArrayLike) -> FloatArray:
        """Zero: a line has no curvature."""
        return np.zeros((_as_s(s, self.length).shape[0], self.p0.shape[0]))

    def __repr__(self) -> str:
        return f"Line({self.p0.tolist()} → {self.p1.tolist()}, length={self.length:.6g} m)"


class Arc(_PathBase):
    """A circular arc: centre, unit axis, radius, start direction ``u`` and signed sweep.

    ``p(s) = c + R·(cos(s/R)·u + sin(s/R)·w)`` with ``w = axis × u``; the sweep (rad) is
    positive (counter-clockwise about ``axis``); length ``R·sweep``.
    """

    def __init__(self, center: ArrayLike, axis: ArrayLike, radius: float, start_direction: ArrayLike, sweep: float) -> None:
        self.center = as_point("center", center)
        a = as_point("axis", axis)
        na = float(np.linalg.norm(a))
        if na < 1e-12:
            raise InvalidInput("`axis` must be a non-zero vector")
        self.axis = a / na
        self.radius = float(_within_reach("radius", np.asarray(as_positive_scalar("radius", radius))))
        u = as_point("start_direction", start_direction)
        u = u - np.dot(u, self.axis) * self.axis
        nu = float(np.linalg.norm(u))
        if nu < 1e-12:
            raise InvalidInput("`start_direction` must not be parallel to `axis`")
        self.u = u / nu
        self.w = np.cross(self.axis, self.u)
        self.sweep = as_positive_scalar("sweep", sweep)
        if self.sweep > 2 * math.pi * (1 + 1e-12):
            raise InvalidInput(f"`sweep` must be at most 2π, got {self.sweep!r}")
        self.length = self.radius * self.sweep

    @classmethod
    def through(cls, p0: ArrayLike, p_via: ArrayLike, p1: ArrayLike) -> Arc:
        """The arc from ``p0`` through ``p_via`` to ``p1`` (``MOVE CIRCULAR TO p1 VIA p_via``).

        Raises
        ------
        InvalidInput
            Coincident or collinear points (no unique circle).
        """
        a, b, c = (as_point(n, p) for n, p in (("p0", p0), ("p_via", p_via), ("p1", p1)))
        for (na, pa), (nb, pb) in ((("p0", a), ("p_via", b)), (("p_via", b), ("p1", c)), (("p0", a), ("p1", c))):
            if np.linalg.norm(pa - pb) < _LENGTH_EPS:
                raise InvalidInput(f"`{na}` and `{nb}` coincide ({pa.tolist()}): a circle needs three distinct points")
        ab, ac = b - a, c - a
        n = np.cross(ab, ac)
        nn = float(np.linalg.norm(n))
        if nn < _COLLINEAR_EPS * float(np.linalg.norm(ab)) * float(np.linalg.norm(ac)):
            raise InvalidInput(
                f"`p0`, `p_via` and `p1` are collinear ({a.tolist()}, {b.tolist()}, {c.tolist()}): "
                "no circle passes through them — move the via point off the line or use a linear move"
            )
        axis = n / nn
        # circumcentre: a + (|ac|²(ab × n) ... ) / (2|n|²) in vector form
        center = a + (np.dot(ac, ac) * np.cross(n, ab) + np.dot(ab, ab) * np.cross(ac, n)) / (2.0 * nn * nn)
        radius = float(np.linalg.norm(a - center))
        u = (a - center) / radius
        w = np.cross(axis, u)
        rc = c - center
        sweep = math.atan2(float(np.dot(rc, w)), float(np.dot(rc, u))) % (2 * math.pi)
        return cls(center, axis, radius, u, sweep if sweep > 0 else 2 * math.pi)

    def derivatives(self, s: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(p, p′, p″)`` at ``s``, each shape (N, 3)."""
        s = _as_s(s, self.length)
        phi = s / self.radius
        c, sn = np.cos(phi)[:, None], np.sin(phi)[:, None]
        radial = c * self.u + sn * self.w
        p = self.center + self.radius * radial
        t = -sn * self.u + c * self.w
        return p, t, -radial / self.radius

    def third_derivative(self, s: ArrayLike) -> FloatArray:
        """``p‴ = −t/R²`` (the tangent turned back, scaled by the squared curvature)."""
        s = _as_s(s, self.length)
        phi = s / self.radius
        t = -np.sin(phi)[:, None] * self.u + np.cos(phi)[:, None] * self.w
        return -t / self.radius**2

    def __repr__(self) -> str:
        return f"Arc(center={self.center.round(6).tolist()}, radius={self.radius:.6g} m, sweep={self.sweep:.6g} rad)"


class Circle(Arc):
    """A full circle about ``axis`` through ``center``; starts at ``start`` (a point on it) if given."""

    def __init__(self, center: ArrayLike, axis: ArrayLike, radius: float, start: ArrayLike | None = None) -> None:
        c = as_point("center", center)
        a = as_point("axis", axis)
        if start is None:
            ref = np.array([1.0, 0.0, 0.0]) if abs(a[0]) < 0.9 * np.linalg.norm(a) else np.array([0.0, 1.0, 0.0])
            direction = np.cross(np.cross(a, ref), a)
        else:
            direction = as_point("start", start) - c
        super().__init__(c, a, radius, direction, 2 * math.pi)


class QuadraticBlend(_PathBase):
    """Quadratic Bézier ``P0 → (control P1) → P2`` by arc length: the over-fly corner trace.

    With ``P1`` the corner B, ``P0`` the departure A′ and ``P2`` the landing C′, this is the
    path of the constant-acceleration transition of [Niku, §5.6]. Arc length by 24-point
    Gauss–Legendre quadrature and its inverse by Newton's method (both vectorised).
    """

    def __init__(self, p0: ArrayLike, control: ArrayLike, p2: ArrayLike) -> None:
        self.p0 = as_point("p0", p0, dim=None)
        dim = self.p0.shape[0]
        self.control = as_point("control", control, dim=dim)
        self.p2 = as_point("p2", p2, dim=dim)
        self._a = self.control - self.p0
        self._b = self.p2 - 2.0 * self.control + self.p0
        if np.linalg.norm(self._a) < _LENGTH_EPS or np.linalg.norm(self.p2 - self.control) < _LENGTH_EPS:
            raise InvalidInput("a quadratic blend needs distinct departure, corner and landing points")
        self.length = float(self._arc(np.array([1.0]))[0])

    def _speed(self, u: FloatArray) -> FloatArray:
        return 2.0 * np.linalg.norm(self._a + u[..., None] * self._b, axis=-1)

    def _arc(self, u: FloatArray) -> FloatArray:
        nodes = 0.5 * (u[:, None] * (_GL_X[None, :] + 1.0))
        return 0.5 * u * (self._speed(nodes) @ _GL_W)

    def _u_of_s(self, s: FloatArray) -> FloatArray:
        table_u = np.linspace(0.0, 1.0, 65)
        table_s = self._arc(table_u)
        u = np.interp(s, table_s, table_u)
        for _ in range(4):
            u = np.clip(u - (self._arc(u) - s) / self._speed(u), 0.0, 1.0)
        return u

    def derivatives(self, s: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(p, p′, p″)`` at ``s``, each shape (N, dim)."""
        s = _as_s(s, self.length)
        u = self._u_of_s(s)[:, None]
        p = self.p0 + 2.0 * u * self._a + u * u * self._b
        d1 = 2.0 * (self._a + u * self._b)  # dB/du
        d2 = 2.0 * self._b  # d²B/du²
        sp = np.linalg.norm(d1, axis=1, keepdims=True)
        t = d1 / sp
        k = (d2 - np.sum(t * d2, axis=1, keepdims=True) * t) / (sp * sp)
        return p, t, k

    def third_derivative(self, s: ArrayLike) -> FloatArray:
        """``p‴ = −((|B″|² − q²)·t + 3q·(B″ − q·t)) / σ⁴`` with ``σ = |B′|``, ``q = t·B″``
        (differentiating ``p″ = (B″ − q·t)/σ²`` once more by ``d/ds = (1/σ)·d/du``)."""
        s = _as_s(s, self.length)
        u = self._u_of_s(s)[:, None]
        d1 = 2.0 * (self._a + u * self._b)
        d2 = 2.0 * self._b
        sp = np.linalg.norm(d1, axis=1, keepdims=True)
        t = d1 / sp
        q = np.sum(t * d2, axis=1, keepdims=True)
        return -((np.dot(d2, d2) - q * q) * t + 3.0 * q * (d2 - q * t)) / sp**4


class CompositePath(_PathBase):
    """Segments joined end to end (each segment's start must be the previous one's end)."""

    def __init__(self, segments: Sequence[_PathBase]) -> None:
        if len(segments) == 0:
            raise InvalidInput("a composite path needs at least one segment")
        for i in range(1, len(segments)):
            gap = np.linalg.norm(segments[i].point(0.0)[0] - segments[i - 1].point(segments[i - 1].length)[0])
            if gap > 1e-9:
                raise InvalidInput(f"segment {i} starts {gap:.3g} m away from where segment {i - 1} ends")
        self.segments = tuple(segments)
        self.offsets = np.concatenate([[0.0], np.cumsum([seg.length for seg in segments])])
        self.length = float(self.offsets[-1])
        # sharp corners: (arc length, angle between the tangents, rad)
        corners = []
        for i in range(1, len(segments)):
            t_in = segments[i - 1].tangent(segments[i - 1].length)[0]
            t_out = segments[i].tangent(0.0)[0]
            angle = float(np.arccos(np.clip(np.dot(t_in, t_out), -1.0, 1.0)))
            if angle > _CORNER_EPS:
                corners.append((float(self.offsets[i]), angle))
        self.corners = tuple(corners)

    def derivatives(self, s: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(p, p′, p″)`` at ``s``, each shape (N, dim); segment by segment (not per sample)."""
        s = _as_s(s, self.length)
        idx = np.clip(np.searchsorted(self.offsets, s, side="right") - 1, 0, len(self.segments) - 1)
        dim = self.segments[0].point(0.0).shape[1]
        out = [np.empty((s.shape[0], dim)) for _ in range(3)]
        for k, seg in enumerate(self.segments):
            m = idx == k
            if np.any(m):
                for o, val in zip(out, seg.derivatives(s[m] - self.offsets[k]), strict=True):
                    o[m] = val
        return out[0], out[1], out[2]

    def third_derivative(self, s: ArrayLike) -> FloatArray:
        """``p‴`` at ``s``, shape (N, dim); segment by segment (not per sample)."""
        s = _as_s(s, self.length)
        idx = np.clip(np.searchsorted(self.offsets, s, side="right") - 1, 0, len(self.segments) - 1)
        out = np.empty((s.shape[0], self.segments[0].point(0.0).shape[1]))
        for k, seg in enumerate(self.segments):
            m = idx == k
            if np.any(m):
                out[m] = seg.third_derivative(s[m] - self.offsets[k])
        return out

    def __repr__(self) -> str:
        return f"CompositePath({len(self.segments)} segments, length={self.length:.6g} m)"


class Polyline(CompositePath):
    """Straight segments through ``points`` with the interior corners over-flown.

    ``Polyline(points, blend=d)`` is the class form of :func:`polyline` (same arguments):
    each corner is replaced by the quadratic trace of the constant-acceleration over-fly,
    departing ``d`` before and landing ``d`` after it.
    """

    def __init__(self, points: ArrayLike, *, blend: float | Sequence[float] = 0.0) -> None:
        self.points = as_float_array("points", points, ndim=2)
        super().__init__(polyline(points, blend=blend).segments)


def polyline(points: ArrayLike, *, blend: float | Sequence[float] = 0.0) -> CompositePath:
    """Straight segments through ``points`` with each interior corner over-flown.

    Parameters
    ----------
    points : array_like, shape (n, 3) or (n, 2)
        Corner points, m; consecutive points distinct.
    blend : float or sequence of float
        Departure distance before each interior corner (m), equal to the landing distance
        after it (0 = stop-and-go corner, no blend). At most half of each adjacent segment.
    """
    pts = _within_reach("points", as_float_array("points", points, ndim=2))
    n = pts.shape[0]
    if n < 2:
        raise InvalidInput(f"a polyline needs at least two points, got {n}")
    d = np.broadcast_to(np.asarray(blend, dtype=float), (max(n - 2, 0),)) if n > 2 else np.zeros(0)
    if np.any(~np.isfinite(d)) or np.any(d < 0):
        raise InvalidInput(f"`blend` distances must be finite and ≥ 0, got {np.asarray(blend).tolist()}")
    lengths = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    for i, L in enumerate(lengths):
        if L < _LENGTH_EPS:
            raise InvalidInput(f"points {i} and {i + 1} coincide: zero-length segment")
    for k, dk in enumerate(d):  # corner k+1 between segments k and k+1
        room = 0.5 * min(lengths[k], lengths[k + 1])
        if dk > room * (1 + 1e-12):
            raise InvalidInput(
                f"`blend` {dk:.6g} m at corner {k + 1} is longer than the segments allow "
                f"(at most {room:.6g} m, half the shorter adjacent segment)"
            )
    segments: list[_PathBase] = []
    start = pts[0]
    for k in range(n - 1):
        direction = (pts[k + 1] - pts[k]) / lengths[k]
        end = pts[k + 1] - (d[k] * direction if k < n - 2 else 0.0)
        if np.linalg.norm(end - start) > _LENGTH_EPS:
            segments.append(Line(start, end))
        if k < n - 2 and d[k] > 0:
            nxt = (pts[k + 2] - pts[k + 1]) / lengths[k + 1]
            land = pts[k + 1] + d[k] * nxt
            cross = np.linalg.norm(np.cross(direction, nxt)) if pts.shape[1] == 3 else abs(direction[0] * nxt[1] - direction[1] * nxt[0])
            if cross < 1e-12 and np.dot(direction, nxt) > 0:
                segments.append(Line(end, land))  # straight-through corner
            else:
                segments.append(QuadraticBlend(end, pts[k + 1], land))
            start = land
        else:
            start = end
    return CompositePath(segments)
