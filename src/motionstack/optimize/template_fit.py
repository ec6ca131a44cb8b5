"""Optimal template fitting of a 2-D section ([ZhaChen, §7.1, eq. 32]).

A rigid template profile (design section) is carried onto measurement points by an
x-shift, a y-shift and a rotation about a centre c:

    measured ≈ R(θ)·(template − c) + c + (dx, dy)

minimising ``d_sum = w_h·h² + Σ wᵢ·dᵢ²`` where dᵢ is the distance from measurement i to
the transformed profile and h the distance from a given height point to it (optional).
Missing measurements (NaN rows) are dropped with their weights. Noisy points and
outliers: the minimisation uses a Cauchy loss on √wᵢ·dᵢ (quadratic below ``f_scale``,
logarithmic beyond), started from a coarse rotation scan, then the reported ``d_sum`` is the
plain weighted sum of squares at the optimum. The template is a polyline densified by a
chord-length cubic spline (closed when its first and last points coincide).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import CubicSpline
from scipy.optimize import least_squares

from ..errors import InvalidInput
from ..validation import FloatArray, as_float_array, as_positive_scalar

__all__ = ["TemplateFit", "fit_template", "profile_distances"]


def _densify(template: FloatArray, per_segment: int = 16) -> FloatArray:
    closed = template.shape[0] > 3 and np.allclose(template[0], template[-1])
    pts = template
    chord = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    keep = np.concatenate([[True], chord > 1e-12])
    pts = pts[keep]
    if pts.shape[0] < 2:
        raise InvalidInput("`template` needs at least two distinct points")
    if pts.shape[0] < 4:
        return pts
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    spl = CubicSpline(s, pts, bc_type="periodic" if closed and np.allclose(pts[0], pts[-1]) else "not-a-knot")
    frac = np.arange(per_segment) / per_segment      # every knot kept, each interval split evenly
    dense = (s[:-1, None] + np.diff(s)[:, None] * frac[None]).ravel()
    return spl(np.concatenate([dense, s[-1:]]))


def profile_distances(points: FloatArray, profile: FloatArray) -> FloatArray:
    """Distance from each point (N, 2) to the polyline ``profile`` (M, 2), vectorised, shape (N,)."""
    a, b = profile[:-1], profile[1:]
    ab = b - a
    L2 = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300)
    ap = points[:, None, :] - a[None]
    u = np.clip(np.einsum("nmj,mj->nm", ap, ab) / L2, 0.0, 1.0)
    d = ap - u[..., None] * ab[None]
    return np.sqrt(np.min(np.einsum("nmj,nmj->nm", d, d), axis=1))


def _rot(theta: float) -> FloatArray:
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s], [s, c]])


@dataclass(frozen=True, slots=True, eq=False)
class TemplateFit:
    """The rigid motion carrying the template onto the measurements.

    Attributes
    ----------
    dx, dy : float
        Shift, in the units of the input (mm at the CLI).
    rotation : float
        θ, rad (counter-clockwise) about ``center``.
    center : ndarray, shape (2,)
    d_sum : float
        ``w_h·h² + Σ wᵢ·dᵢ²`` at the optimum.
    residuals : ndarray, shape (N,)
        dᵢ per measurement row (NaN for a missing row).
    h : float or None
        Distance of the height point to the fitted profile.
    used : int
        Measurements used (not missing).
    """

    dx: float
    dy: float
    rotation: float
    center: FloatArray
    d_sum: float
    residuals: FloatArray
    h: float | None
    used: int

    def transform(self, xy: ArrayLike) -> FloatArray:
        """Template points carried onto the measurements: ``R(θ)(p − c) + c + (dx, dy)``."""
        p = as_float_array("xy", xy, ndim=2)
        return (p - self.center) @ _rot(self.rotation).T + self.center + np.array([self.dx, self.dy])

    def as_dict(self) -> dict[str, object]:
        """JSON-ready: dx, dy, rotation_deg, d_sum, residuals (None for missing rows), center, h."""
        return {"dx": self.dx, "dy": self.dy, "rotation_deg": float(np.degrees(self.rotation)), "d_sum": self.d_sum,
                "residuals": [None if not np.isfinite(r) else float(r) for r in self.residuals],
                "center": self.center.tolist(), "h": self.h, "used": self.used}


def fit_template(template: ArrayLike, measurements: ArrayLike, *, weights: ArrayLike | None = None,
                 height: ArrayLike | None = None, height_weight: float = 10.0, center: ArrayLike | None = None,
                 f_scale: float | None = None, max_rotation: float = np.radians(20.0)) -> TemplateFit:
    """Fit the template to the measurements (see the module notes).

    Parameters
    ----------
    template : array_like, shape (M, 2)
        Design section, ordered along the profile.
    measurements : array_like, shape (N, 2)
        Measured points; rows with NaN are missing.
    weights : array_like, shape (N,), optional
        wᵢ ≥ 0 (default 1); e.g. a row of ``motionstack.optimize.examples.TABLE3_WEIGHTS`` ([ZhaChen, Table 3]).
    height : array_like, shape (2,), optional
        The given height point; adds ``w_h·h²``.
    height_weight : float
        w_h (Table 3: 10).
    center : array_like, shape (2,), optional
        Rotation centre c (default the template's centroid: the mean of its points, the
        closing point of a closed template counted once).
    f_scale : float, optional
        Cauchy-loss scale: residuals √wᵢ·dᵢ above it count logarithmically (default: 3 × the median
        residual after a plain least-squares pass, at least 1e-9 × the template's size).
    max_rotation : float
        Half-width of the initial rotation scan, rad.

    Returns
    -------
    TemplateFit

    Raises
    ------
    InvalidInput
        Bad shapes, negative weights, or fewer than three usable measurements.

    Examples
    --------
    >>> import numpy as np
    >>> th = np.linspace(0, np.pi, 60)
    >>> tpl = np.c_[40 * np.cos(th), 10 * np.sin(th)]
    >>> meas = (tpl[::6] - tpl.mean(0)) @ np.array([[np.cos(.05), -np.sin(.05)], [np.sin(.05), np.cos(.05)]]).T
    >>> fit = fit_template(tpl, meas + tpl.mean(0) + [1.5, -0.7])
    >>> round(fit.dx, 6), round(fit.dy, 6), round(float(np.degrees(fit.rotation)), 4)
    (1.5, -0.7, 2.8648)
    """
    tpl = as_float_array("template", template, ndim=2)
    if tpl.shape[1] != 2:
        raise InvalidInput(f"`template` must have shape (M, 2), got {tpl.shape}")
    meas = np.asarray(measurements, dtype=float)
    if meas.ndim != 2 or meas.shape[1] != 2:
        raise InvalidInput(f"`measurements` must have shape (N, 2), got {meas.shape}")
    if np.any(np.isinf(meas)):
        raise InvalidInput("`measurements` must be finite (use NaN for a missing point)")
    w = np.ones(meas.shape[0]) if weights is None else as_float_array("weights", weights, ndim=1)
    if w.shape[0] != meas.shape[0]:
        raise InvalidInput(f"wrong argument size: `weights` expected {meas.shape[0]} values (one per measurement), got {w.shape[0]}")
    if np.any(w < 0):
        raise InvalidInput(f"`weights[{int(np.argmax(w < 0))}]` must be ≥ 0, got {float(w[w < 0][0])!r}")
    present = np.all(np.isfinite(meas), axis=1) & (w > 0)
    if present.sum() < 3:
        raise InvalidInput(f"need at least three measurements with weight > 0, got {int(present.sum())}")
    closed = tpl.shape[0] > 3 and np.allclose(tpl[0], tpl[-1])
    c = (tpl[:-1] if closed else tpl).mean(axis=0) if center is None else as_float_array("center", center, ndim=1)
    if c.shape != (2,):
        raise InvalidInput(f"`center` must be two values X,Y, got {c.shape}")
    H = None if height is None else as_float_array("height", height, ndim=1)
    if H is not None and H.shape != (2,):
        raise InvalidInput(f"`height` must be a point X,Y, got shape {H.shape}")
    wh = as_positive_scalar("height_weight", height_weight)
    prof = _densify(tpl)
    size = float(np.ptp(prof, axis=0).max()) or 1.0
    P, sw = meas[present], np.sqrt(w[present])

    def residual(x: FloatArray) -> FloatArray:
        # distances are rigid-invariant: bring the points back onto the fixed template
        back = (P - c - x[:2]) @ _rot(x[2]) + c
        r = sw * profile_distances(back, prof)
        if H is not None:
            hb = (H[None] - c - x[:2]) @ _rot(x[2]) + c
            r = np.concatenate([r, np.sqrt(wh) * profile_distances(hb, prof)])
        return r

    shift0 = np.zeros(2)
    starts = [np.array([*shift0, th]) for th in np.linspace(-max_rotation, max_rotation, 9)]
    x_sm = min((least_squares(residual, s, x_scale=[size * 0.01, size * 0.01, 0.01], xtol=1e-12, ftol=1e-12, gtol=1e-12) for s in starts),
               key=lambda r: r.cost).x
    r0 = residual(x_sm)
    scale = f_scale if f_scale is not None else max(3.0 * float(np.median(np.abs(r0))), 1e-9 * size)
    fit = least_squares(residual, x_sm, loss="cauchy", f_scale=scale, x_scale=[size * 0.01, size * 0.01, 0.01], xtol=1e-12, ftol=1e-12, gtol=1e-12)
    x = fit.x
    back = (P - c - x[:2]) @ _rot(x[2]) + c
    d = profile_distances(back, prof)
    res = np.full(meas.shape[0], np.nan)
    res[present] = d
    h = None
    d_sum = float(np.sum(w[present] * d * d))
    if H is not None:
        h = float(profile_distances(((H[None] - c - x[:2]) @ _rot(x[2])) + c, prof)[0])
        d_sum += wh * h * h
    return TemplateFit(float(x[0]), float(x[1]), float(x[2]), c, d_sum, res, h, int(present.sum()))
