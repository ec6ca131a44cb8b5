"""The robot pose ruled surface ([ZhaChen, §3]).

A pose is two points on the tool axis: the tool point ``P = r1(t)`` and a second point
``Q = r2(t)``; the orientation vector is ``Φ = r2 − r1``. As the pose moves, the segment
PQ sweeps the ruled surface ``r(t, λ) = r1(t) + λ Φ(t)``, λ ∈ [0, 1].

:class:`PoseRuledSurface` takes the two base curves from any Cartesian
:class:`~motionstack.cartesian.Path` (parameter ``u = s / length`` ∈ [0, 1]), any
:class:`~motionstack.cartesian.PoseTrajectory` (time, s) or any object with the
:class:`BaseCurve` protocol (e.g. the polynomial curves of :mod:`motionstack.optimize`).
It gives points, the area with an error bound, and the change ratios dA/dt, d²A/dt²,
and converts to and from pose trajectories.

Area element. The true area element is ``|∂r/∂t × ∂r/∂λ| = |(ṙ1 + λΦ̇) × Φ|``
(``form="geometric"``, the default); the source writes ``|ṙ1 + λΦ̇|·|Φ|`` (eq. 11,
``form="source"``). The two agree when the motion is perpendicular to the tool axis
(a planar strip, a helicoid, the source's planar example); the source form over-counts
otherwise. Both are integrated exactly in λ (the integrand is the square root of a
quadratic in λ) and adaptively in t (:func:`scipy.integrate.quad`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike
from scipy.integrate import quad
from scipy.spatial.transform import Rotation, Slerp

from ..errors import InvalidInput
from ..spatial import rotations_between
from ..validation import FloatArray, as_float_array, as_positive_scalar, as_times, check_choice
from .paths import Path
from .pose_trajectory import POSE_DOF, PoseSamples, PoseTrajectory

__all__ = ["AREA_FORMS", "BaseCurve", "PoseRuledSurface", "RuledPoseTrajectory", "SurfaceArea", "as_base_curve",
           "sqrt_quadratic_integral"]

AREA_FORMS = ("geometric", "source")
_GL_X, _GL_W = np.polynomial.legendre.leggauss(24)
_GL_X, _GL_W = (_GL_X + 1.0) / 2.0, _GL_W / 2.0   # on [0, 1]


@runtime_checkable
class BaseCurve(Protocol):
    """A base curve of a ruled surface: a parameter domain and values with two derivatives."""

    @property
    def domain(self) -> tuple[float, float]:
        """Parameter interval ``(t0, t1)`` (s for trajectories, dimensionless for paths)."""
        ...

    def evaluate(self, t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(r, ṙ, r̈)`` at parameters ``t`` (1-D), each of shape (N, 3)."""
        ...


class _PathCurve:
    """A geometric path on ``u = s / length`` ∈ [0, 1]."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.length = float(path.length)
        self.domain = (0.0, 1.0)

    def evaluate(self, t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        L = self.length
        p, dp, ddp = self.path.derivatives(np.clip(t, 0.0, 1.0) * L)
        return _pad3(p), _pad3(dp * L), _pad3(ddp * L * L)


class _TrajectoryPoint:
    """The tool point of a pose trajectory, or a point ``offset`` along a tool axis of it."""

    def __init__(self, traj: PoseTrajectory, offset: float = 0.0, axis: int = 2) -> None:
        self.traj, self.offset, self.axis = traj, float(offset), axis
        self.domain = (0.0, float(traj.duration))

    def evaluate(self, t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        s = self.traj.sample(t)
        p, v, a = _pad3(s.position), _pad3(s.velocity), _pad3(s.acceleration)
        if self.offset == 0.0:
            return p, v, a
        e = s.rotation[:, :, self.axis] * self.offset
        w, al = s.angular_velocity, s.angular_acceleration
        we = np.cross(w, e)
        return p + e, v + we, a + np.cross(al, e) + np.cross(w, we)


def _pad3(x: FloatArray) -> FloatArray:
    if x.shape[1] == 3:
        return x
    out = np.zeros((x.shape[0], 3))
    out[:, : x.shape[1]] = x
    return out


def as_base_curve(name: str, curve: object) -> BaseCurve:
    """``curve`` as a :class:`BaseCurve`: a Path, a PoseTrajectory (its tool point) or a BaseCurve."""
    if isinstance(curve, BaseCurve):
        return curve
    if isinstance(curve, PoseTrajectory):
        return _TrajectoryPoint(curve)
    if isinstance(curve, Path):
        return _PathCurve(curve)
    raise InvalidInput(f"`{name}` must be a Cartesian path, a pose trajectory or a base curve "
                       f"(domain, evaluate), got {type(curve).__name__}")


@dataclass(frozen=True, slots=True)
class SurfaceArea:
    """An area (m², or m·rad for a mixed orientation vector) and its absolute error bound."""

    value: float
    error: float
    form: str

    def __float__(self) -> float:
        return self.value


def sqrt_quadratic_integral(alpha: FloatArray, beta: FloatArray, gamma: FloatArray) -> FloatArray:
    """``∫₀¹ √(α + 2βλ + γλ²) dλ`` with α, γ ≥ 0 and β² ≤ αγ (the norm of a + λb), vectorised.

    Closed form (a shifted ``u√(u² + δ)`` antiderivative) where γ is not negligible;
    24-point Gauss–Legendre where it is (the integrand is then smooth in λ).
    """
    alpha, beta, gamma = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (alpha, beta, gamma)))
    out = np.empty(alpha.shape)
    scale = alpha + np.abs(beta) + gamma
    closed = gamma > 1e-6 * np.maximum(scale, 1e-300)
    if np.any(closed):
        g, b, a = gamma[closed], beta[closed], alpha[closed]
        c = b / g
        delta = np.maximum(a / g - c * c, 0.0)
        sd = np.sqrt(delta)

        def anti(u: FloatArray) -> FloatArray:
            r = np.sqrt(u * u + delta)
            with np.errstate(divide="ignore", invalid="ignore"):
                tail = np.where(delta > 0, delta * np.arcsinh(u / np.where(sd > 0, sd, 1.0)), 0.0)
            return 0.5 * (u * r + tail)

        out[closed] = np.sqrt(g) * (anti(1.0 + c) - anti(c))
    if np.any(~closed):
        lam = _GL_X[:, None]
        vals = np.sqrt(np.maximum(alpha[~closed] + 2 * beta[~closed] * lam + gamma[~closed] * lam * lam, 0.0))
        out[~closed] = _GL_W @ vals
    return out


class PoseRuledSurface:
    """The ruled surface swept by the tool axis segment PQ: ``r(t, λ) = r1(t) + λ (r2(t) − r1(t))``.

    Parameters
    ----------
    r1, r2 : Path, PoseTrajectory or BaseCurve
        The base curves ``P(t)`` (tool point) and ``Q(t)`` (second point on the tool axis), m.
        Both must have the same parameter domain (two paths share ``u ∈ [0, 1]``; two
        trajectories must have the same duration).

    Raises
    ------
    InvalidInput
        A base curve of the wrong kind, or domains that differ.

    Notes
    -----
    [ZhaChen, §3, eqs. 2–3, 10–13].

    Examples
    --------
    A planar strip 2 m long and 0.5 m wide:

    >>> from motionstack.cartesian import Line, PoseRuledSurface
    >>> s = PoseRuledSurface(Line([0, 0, 0], [2, 0, 0]), Line([0, 0.5, 0], [2, 0.5, 0]))
    >>> round(s.area().value, 12)
    1.0
    """

    def __init__(self, r1: object, r2: object) -> None:
        self.r1 = as_base_curve("r1", r1)
        self.r2 = as_base_curve("r2", r2)
        d1, d2 = (tuple(map(float, c.domain)) for c in (self.r1, self.r2))
        if not np.allclose(d1, d2, rtol=1e-12, atol=1e-12):
            raise InvalidInput(f"`r1` and `r2` must share one parameter domain, got {d1} and {d2} — "
                               "hint: time both curves with the same duration")
        if not d1[1] > d1[0]:
            raise InvalidInput(f"the base curves' domain {d1} is empty")
        self.domain: tuple[float, float] = d1

    @classmethod
    def from_pose_trajectory(cls, trajectory: PoseTrajectory, axis_length: float, *, axis: str = "z") -> PoseRuledSurface:
        """The surface of a pose trajectory: ``Q = P + axis_length · (tool axis)``.

        Parameters
        ----------
        trajectory : PoseTrajectory
            Timed poses, s and m.
        axis_length : float
            ``|Φ|``, the distance from P to Q along the tool axis, m (> 0).
        axis : {'x', 'y', 'z'}
            The tool axis (column of the rotation), default z (the approach axis).
        """
        if not isinstance(trajectory, PoseTrajectory):
            raise InvalidInput(f"`trajectory` must be a pose trajectory, got {type(trajectory).__name__}")
        d = as_positive_scalar("axis_length", axis_length)
        col = "xyz".index(check_choice("axis", axis, ("x", "y", "z")))
        return cls(_TrajectoryPoint(trajectory), _TrajectoryPoint(trajectory, d, col))

    def _t(self, t: ArrayLike) -> tuple[FloatArray, bool]:
        times, scalar = as_times("t", t)
        t0, t1 = self.domain
        span = max(abs(t0), abs(t1), 1.0) * 1e-9
        if np.any((times < t0 - span) | (times > t1 + span)):
            bad = times[(times < t0 - span) | (times > t1 + span)][0]
            raise InvalidInput(f"`t` = {bad!r} is outside the surface's domain [{t0:.6g}, {t1:.6g}]")
        return np.clip(times, t0, t1), scalar

    def base_points(self, t: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
        """``(r1, ṙ1, r̈1, Φ, Φ̇, Φ̈)`` at ``t``, each of shape (N, 3)."""
        times, _ = self._t(t)
        p, pd, pdd = self.r1.evaluate(times)
        q, qd, qdd = self.r2.evaluate(times)
        return p, pd, pdd, q - p, qd - pd, qdd - pdd

    def point(self, t: ArrayLike, lam: ArrayLike) -> FloatArray:
        """Surface points ``r(t, λ)``, shape ``t.shape + λ.shape + (3,)`` (t, λ scalars or 1-D)."""
        times, t_scalar = self._t(t)
        lam_arr, l_scalar = as_times("lam", lam)
        if np.any((lam_arr < 0) | (lam_arr > 1)):
            raise InvalidInput(f"`lam` must lie in [0, 1], got {lam_arr[(lam_arr < 0) | (lam_arr > 1)][0]!r}")
        p, _, _, phi, _, _ = self.base_points(times)
        r = p[:, None, :] + lam_arr[None, :, None] * phi[:, None, :]
        if l_scalar:
            r = r[:, 0]
        return r[0] if t_scalar else r

    def _coefficients(self, t: FloatArray, form: str) -> tuple[FloatArray, FloatArray, FloatArray, tuple[FloatArray, ...]]:
        p, pd, pdd, phi, phid, phidd = self.base_points(t)
        if form == "geometric":
            a, b = np.cross(pd, phi), np.cross(phid, phi)
            ad = np.cross(pdd, phi) + np.cross(pd, phid)
            bd = np.cross(phidd, phi)
            scale = np.ones(t.shape)
            scale_d = np.zeros(t.shape)
        else:
            a, b, ad, bd = pd, phid, pdd, phidd
            scale = np.linalg.norm(phi, axis=1)
            with np.errstate(divide="ignore", invalid="ignore"):
                scale_d = np.where(scale > 0, np.einsum("ij,ij->i", phi, phid) / np.where(scale > 0, scale, 1), 0.0)
        return a, b, scale, (ad, bd, scale_d)

    def dA_dt(self, t: ArrayLike, *, form: str = "geometric") -> FloatArray:
        """First change ratio ``dA/dt = ∫₀¹ |(ṙ1 + λΦ̇) × Φ| dλ`` ([ZhaChen, eq. 12]), shape (N,) or float.

        Exact in λ (closed form). Units: m² per unit of the curve parameter.
        """
        check_choice("form", form, AREA_FORMS)
        times, scalar = self._t(t)
        a, b, scale, _ = self._coefficients(times, form)
        val = scale * sqrt_quadratic_integral(np.einsum("ij,ij->i", a, a), np.einsum("ij,ij->i", a, b),
                                                np.einsum("ij,ij->i", b, b))
        return float(val[0]) if scalar else val

    def d2A_dt2(self, t: ArrayLike, *, form: str = "geometric") -> FloatArray:
        """Second change ratio ``d²A/dt²`` ([ZhaChen, eq. 13]), shape (N,) or float.

        ``∫₀¹ (a + λb)·(ȧ + λḃ) / |a + λb| dλ`` by 24-point Gauss–Legendre in λ (a, b the
        vectors of :meth:`dA_dt`), plus the ``d|Φ|/dt`` term of the source form; where
        ``a + λb`` vanishes the integrand is bounded and the rule stays accurate to ~1e-3.
        """
        check_choice("form", form, AREA_FORMS)
        times, scalar = self._t(t)
        a, b, scale, (ad, bd, scale_d) = self._coefficients(times, form)
        lam = _GL_X[:, None, None]
        v = a[None] + lam * b[None]
        vd = ad[None] + lam * bd[None]
        n = np.linalg.norm(v, axis=2)
        with np.errstate(divide="ignore", invalid="ignore"):
            integrand = np.where(n > 0, np.einsum("kij,kij->ki", v, vd) / np.where(n > 0, n, 1.0), 0.0)
        first = _GL_W @ integrand
        val = scale * first
        if form == "source":
            val = val + scale_d * (_GL_W @ n)
        return float(val[0]) if scalar else val

    def area(self, *, form: str = "geometric", t0: float | None = None, t1: float | None = None,
             epsabs: float = 1e-10, epsrel: float = 1e-10, limit: int = 200) -> SurfaceArea:
        """Area ``A = ∫∫ dA`` over ``t ∈ [t0, t1]`` (default the whole domain), λ ∈ [0, 1].

        The inner λ integral is exact; the t integral is adaptive (``scipy.integrate.quad``)
        and its error estimate is returned as :attr:`SurfaceArea.error`.

        Raises
        ------
        InvalidInput
            An unknown ``form`` or limits outside the domain.
        """
        check_choice("form", form, AREA_FORMS)
        lo = self.domain[0] if t0 is None else float(self._t(t0)[0][0])
        hi = self.domain[1] if t1 is None else float(self._t(t1)[0][0])
        value, err = quad(lambda s: float(self.dA_dt(s, form=form)), lo, hi, epsabs=epsabs, epsrel=epsrel,
                          limit=limit)
        if not np.isfinite(value):
            raise InvalidInput(f"the area integral of {self!r} is not finite")
        return SurfaceArea(float(value), float(err), form)

    def to_pose_trajectory(self, *, duration: float | None = None, reference: ArrayLike | None = None,
                           reference_times: ArrayLike | None = None) -> RuledPoseTrajectory:
        """The pose trajectory of this surface: tool point r1, tool z axis along Φ.

        See :class:`RuledPoseTrajectory` for the parameters.
        """
        return RuledPoseTrajectory(self, duration=duration, reference=reference, reference_times=reference_times)

    def __repr__(self) -> str:
        return f"PoseRuledSurface(domain=[{self.domain[0]:.6g}, {self.domain[1]:.6g}])"


class RuledPoseTrajectory:
    """A :class:`~motionstack.cartesian.PoseTrajectory` from a pose ruled surface.

    Position ``r1``; the tool z axis along ``Φ = r2 − r1``; the roll about that axis is
    taken from ``reference`` rotations (interpolated by SLERP at ``reference_times``): each
    rotation is the reference turned by the smallest rotation that carries its z axis onto
    Φ, so at a knot whose z axis is along Φ the pose is the knot pose exactly.

    Parameters
    ----------
    surface : PoseRuledSurface
    duration : float, optional
        Time to traverse the surface's domain, s (default: the domain's length).
    reference : array_like, shape (3, 3) or (M, 3, 3), optional
        Roll references (default identity).
    reference_times : array_like, shape (M,), optional
        Parameters of the references in the surface's domain (default evenly spread).

    Notes
    -----
    Angular velocity and acceleration, and the jerk, are central differences (of the
    rotations, steps 1e-5 and 1e-4 of the domain; of r̈1, step 1e-4): relative errors of
    order 1e-9 and 1e-7.
    """

    def __init__(self, surface: PoseRuledSurface, *, duration: float | None = None,
                 reference: ArrayLike | None = None, reference_times: ArrayLike | None = None) -> None:
        if not isinstance(surface, PoseRuledSurface):
            raise InvalidInput(f"`surface` must be a PoseRuledSurface, got {type(surface).__name__}")
        self.surface = surface
        t0, t1 = surface.domain
        self._span = t1 - t0
        self._duration = self._span if duration is None else as_positive_scalar("duration", duration)
        refs = np.eye(3)[None] if reference is None else as_float_array("reference", reference)
        if refs.ndim == 2:
            refs = refs[None]
        if refs.ndim != 3 or refs.shape[1:] != (3, 3):
            raise InvalidInput(f"`reference` must be rotations of shape (3, 3) or (M, 3, 3), got {refs.shape}")
        self._refs = Rotation.from_matrix(refs)
        if len(refs) == 1:
            self._slerp = None
        else:
            times = (np.linspace(t0, t1, len(refs)) if reference_times is None
                     else as_float_array("reference_times", reference_times, ndim=1))
            if times.shape[0] != len(refs) or np.any(np.diff(times) <= 0):
                raise InvalidInput("`reference_times` must be increasing, one per reference rotation")
            self._slerp = Slerp(times, self._refs)
            self._ref_range = (float(times[0]), float(times[-1]))

    #: A pose has 6 coordinates (3 of position, 3 of rotation): the `dof` of the trajectory protocol.
    dof = POSE_DOF

    @property
    def duration(self) -> float:
        """Total time, s."""
        return self._duration

    def _param(self, t: FloatArray) -> FloatArray:
        return self.surface.domain[0] + np.clip(t, 0.0, self._duration) / self._duration * self._span

    def _rotation(self, u: FloatArray) -> FloatArray:
        p, _, _, phi, _, _ = self.surface.base_points(u)
        n = np.linalg.norm(phi, axis=1, keepdims=True)
        if np.any(n <= 0):
            raise InvalidInput("the tool axis Φ = r2 − r1 vanishes: the pose has no orientation there")
        if self._slerp is None:
            R_ref = np.broadcast_to(self._refs.as_matrix(), (u.shape[0], 3, 3))
        else:
            R_ref = self._slerp(np.clip(u, *self._ref_range)).as_matrix()
        return rotations_between(R_ref[:, :, 2], phi / n) @ R_ref

    def sample(self, t: ArrayLike) -> PoseSamples:
        """Poses at times ``t`` (s, scalar or 1-D); see the class notes for ω and α."""
        times, _ = as_times("t", t)
        u = self._param(times)
        k = self._span / self._duration
        p, pd, pdd, _, _, _ = self.surface.base_points(u)
        R = self._rotation(u)
        h1, h2 = 1e-5 * self._span, 1e-4 * self._span
        lo, hi = self.surface.domain

        def omega(uu: FloatArray, h: float) -> FloatArray:
            a, b = np.clip(uu - h, lo, hi), np.clip(uu + h, lo, hi)
            dR = Rotation.from_matrix(self._rotation(b) @ np.swapaxes(self._rotation(a), 1, 2)).as_rotvec()
            return dR / np.maximum(b - a, 1e-300)[:, None] * k

        w = omega(u, h1)
        a_lo, a_hi = np.clip(u - h2, lo, hi), np.clip(u + h2, lo, hi)
        alpha = (omega(a_hi, h1) - omega(a_lo, h1)) / np.maximum(a_hi - a_lo, 1e-300)[:, None] * k
        j_lo, j_hi = np.clip(u - h2, lo, hi), np.clip(u + h2, lo, hi)
        jerk = (self.surface.r1.evaluate(j_hi)[2] - self.surface.r1.evaluate(j_lo)[2]) \
            / np.maximum(j_hi - j_lo, 1e-300)[:, None] * k**3
        speed = np.linalg.norm(pd, axis=1) * k
        s = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(times))]) if len(times) > 1 else np.zeros(1)
        return PoseSamples(times, p, R, pd * k, pdd * k * k, jerk, w, alpha, s, speed)

    def __repr__(self) -> str:
        return f"RuledPoseTrajectory(duration={self._duration:.6g} s, {self.surface!r})"
