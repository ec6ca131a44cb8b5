"""Piecewise-polynomial joint trajectories with per-joint breakpoints.

The common representation behind the trapezoidal and double-S profiles (piecewise
constant jerk: cubic pieces) and the multi-point interpolators (cubic, quintic, ...).
Each joint ``j`` has its own breakpoints ``breaks[j]`` (all joints start at 0 and end at
``duration``) and, on piece ``k``, a polynomial in the local time ``dt = t - breaks[j, k]``
with ascending coefficients ``coeffs[j, k, :]``.

Sampling is vectorised over joints and times at once: for sorted times (the usual case,
a whole time grid) piece indices come from one ``searchsorted`` of the breakpoints into
the times and a ``repeat`` — no per-sample search and no Python loop per sample or joint.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..trajectory import JointSamples
from ..validation import FloatArray, as_float_array, as_times
from .polynomial_extrema import Extrema, derivative_coeffs, piece_extrema

if TYPE_CHECKING:
    from scipy.interpolate import PPoly

__all__ = ["PiecewisePolynomial"]

_ORDERS = {"velocity": 1, "acceleration": 2, "jerk": 3}

_BREAK_TOL = 1e-12  # s, allowed disagreement of the joints' end times


class PiecewisePolynomial:
    """A joint trajectory made of polynomial pieces.

    Parameters
    ----------
    breaks : array_like, shape (dof, K + 1) or (K + 1,)
        Piece boundaries per joint, s, non-decreasing, starting at 0; every joint ends at
        the same time (the duration). A 1-D array is shared by all joints.
    coeffs : array_like, shape (dof, K, d + 1)
        Ascending coefficients in local time of each piece: on piece ``k`` of joint ``j``,
        ``q(t) = Σ_i coeffs[j, k, i] · (t − breaks[j, k])**i``.

    Notes
    -----
    Times outside ``[0, duration]`` clamp to the end states.
    """

    __slots__ = ("_breaks", "_coeffs", "_table", "_slices", "_duration", "_dof", "_rows")

    def __init__(self, breaks: ArrayLike, coeffs: ArrayLike) -> None:
        coeffs = as_float_array("coeffs", coeffs, ndim=3)
        dof, k, width = coeffs.shape
        if k < 1 or width < 1:
            raise InvalidInput(f"`coeffs` must have at least one piece and one coefficient, got shape {coeffs.shape}")
        breaks = as_float_array("breaks", breaks)
        if breaks.ndim == 1:
            breaks = np.broadcast_to(breaks, (dof, breaks.shape[0]))
        if breaks.shape != (dof, k + 1):
            raise InvalidInput(
                f"wrong argument size: `breaks` expected shape ({dof}, {k + 1}) for `coeffs` of "
                f"shape {coeffs.shape}, got {breaks.shape}"
            )
        if np.any(np.diff(breaks, axis=1) < 0.0):
            j, i = np.argwhere(np.diff(breaks, axis=1) < 0.0)[0]
            raise InvalidInput(f"`breaks[{j}]` must be non-decreasing, but piece {i} ends before it starts")
        if np.any(np.abs(breaks[:, 0]) > _BREAK_TOL):
            raise InvalidInput("`breaks` must start at 0 for every joint")
        duration = float(np.max(breaks[:, -1]))
        if np.any(np.abs(breaks[:, -1] - duration) > _BREAK_TOL * max(1.0, duration)):
            raise InvalidInput("`breaks` must end at the same time (the duration) for every joint")
        breaks = np.array(breaks, dtype=np.float64)
        breaks[:, 0] = 0.0
        breaks[:, -1] = duration
        self._breaks = breaks
        self._coeffs = coeffs
        self._duration = duration
        self._dof = int(dof)
        self._rows: FloatArray | None = None  # one-joint cubic fast path, built on first use
        self._table: FloatArray | None = None  # sampling table, built on first use
        self._slices: tuple[tuple[int, int], ...] = ()

    def _sampling_table(self) -> FloatArray:
        """Rows (piece start, then the coefficients of q, q̇, q̈, q⃛), shape (rows, dof*K), so
        a single ``repeat`` spreads everything to the samples. Built once, on first use."""
        if self._table is not None:
            return self._table
        dof, k, width = self._coeffs.shape
        rows = [self._breaks[:, :-1].reshape(1, dof * k)]
        slices = []
        c = self._coeffs.reshape(dof * k, width)
        start = 1
        for _ in range(4):
            rows.append(c.T)
            slices.append((start, start + c.shape[1]))
            start += c.shape[1]
            n = c.shape[1]
            c = c[:, 1:] * np.arange(1, n) if n > 1 else np.zeros_like(c[:, :1])
        self._table = np.ascontiguousarray(np.concatenate(rows, axis=0))
        self._slices = tuple(slices)
        return self._table

    # -- protocol ---------------------------------------------------------------------
    @property
    def duration(self) -> float:
        """Total time, s."""
        return self._duration

    @property
    def dof(self) -> int:
        """Number of joints."""
        return self._dof

    @property
    def breaks(self) -> FloatArray:
        """Piece boundaries, shape (dof, K + 1), s (a copy)."""
        return self._breaks.copy()

    @property
    def coeffs(self) -> FloatArray:
        """Ascending local coefficients, shape (dof, K, d + 1) (a copy)."""
        return self._coeffs.copy()

    def sample(self, t: ArrayLike) -> JointSamples:
        """States at times ``t`` (s, scalar or 1-D); arrays of shape (N, dof)."""
        times, _ = as_times("t", t)
        tc = np.clip(times, 0.0, self._duration)
        n = tc.shape[0]
        dof, k = self._dof, self._coeffs.shape[1]
        if n == 0:
            empty = np.zeros((0, dof))
            return JointSamples(times, empty, empty.copy(), empty.copy(), empty.copy())
        if dof == 1 and self._coeffs.shape[2] == 4:
            return self._sample_one_cubic(times, tc)
        if n < 2 or np.all(tc[1:] >= tc[:-1]):
            # Sorted times (a time grid): count the samples in each piece and repeat each
            # piece's table column that many times — memcpy-like, far cheaper than a
            # search per sample.
            if k > 1:
                inner = np.searchsorted(tc, self._breaks[:, 1:-1], side="left")
                edges = np.concatenate([np.zeros((dof, 1), np.intp), inner, np.full((dof, 1), n, np.intp)], axis=1)
                counts = np.diff(edges, axis=1).ravel()
            else:
                counts = np.full(dof, n, dtype=np.intp)
            rep = np.repeat(self._sampling_table(), counts, axis=1).reshape(-1, dof, n)
        else:
            seg = np.empty((dof, n), dtype=np.intp)
            for j in range(dof):  # loop over joints only, never over samples
                seg[j] = np.searchsorted(self._breaks[j, 1:-1], tc, side="right") + j * k
            rep = self._sampling_table()[:, seg]
        dt = np.subtract(tc, rep[0])
        out = []
        for lo, hi in self._slices:
            acc = rep[hi - 1].copy()
            for i in range(hi - 2, lo - 1, -1):
                acc *= dt
                acc += rep[i]
            out.append(acc.T)
        return JointSamples(times, out[0], out[1], out[2], out[3])

    def _sample_one_cubic(self, times: FloatArray, tc: FloatArray) -> JointSamples:
        """One joint of cubic pieces (the normalised profile of phase-synchronised motion).

        Sorted times: count the samples per piece with one reverse search and spread the
        piece rows (start, c0..c3 and the derivative coefficients) with one ``repeat`` —
        a row gather by piece index is ~10x slower in numpy.
        """
        b = self._breaks[0]
        n = tc.shape[0]
        if n > 1 and np.all(tc[1:] >= tc[:-1]):
            edges = np.empty(b.shape[0], dtype=np.intp)
            edges[0], edges[-1] = 0, n
            edges[1:-1] = np.searchsorted(tc, b[1:-1], side="left")
            rows = np.repeat(self._cubic_rows(), np.diff(edges), axis=1)
        else:
            rows = self._cubic_rows()[:, np.searchsorted(b[1:-1], tc, side="right")]
        start, c0, c1, c2, c3, d2, d3, j = rows
        dt = tc - start
        q = ((c3 * dt + c2) * dt + c1) * dt + c0
        qd = (d3 * dt + d2) * dt + c1
        qdd = j * dt + d2
        return JointSamples(times, q[:, None], qd[:, None], qdd[:, None], j[:, None])

    def _cubic_rows(self) -> FloatArray:
        if self._rows is not None:
            return self._rows
        c = self._coeffs[0]
        self._rows = np.stack([self._breaks[0, :-1], c[:, 0], c[:, 1], c[:, 2], c[:, 3], 2.0 * c[:, 2], 3.0 * c[:, 3], 6.0 * c[:, 3]])
        return self._rows

    # -- analysis and conversion --------------------------------------------------------
    def derivative(self, *, order: int = 1) -> PiecewisePolynomial:
        """The ``order``-th time derivative, on the same breakpoints.

        Parameters
        ----------
        order : int
            ≥ 0 (0 returns a copy); units gain ``/s`` per order.

        Returns
        -------
        PiecewisePolynomial
            Coefficients one degree lower per order (at least one coefficient).

        Raises
        ------
        InvalidInput
            ``order`` is not a non-negative integer.

        Examples
        --------
        >>> pp = PiecewisePolynomial([0.0, 2.0], [[[1.0, 0.0, 3.0]]])  # 1 + 3t²
        >>> pp.derivative().coeffs.tolist()
        [[[0.0, 6.0]]]
        """
        if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or order < 0:
            raise InvalidInput(f"`order` must be an integer >= 0, got {order!r}")
        dof, k, w = self._coeffs.shape
        c = derivative_coeffs(self._coeffs.reshape(dof * k, w), int(order))
        return PiecewisePolynomial(self._breaks, c.reshape(dof, k, c.shape[1]))

    def extrema(self, order: int) -> Extrema:
        """Exact signed minimum and maximum per joint of the ``order``-th derivative.

        Parameters
        ----------
        order : int
            0 position (rad), 1 velocity (rad/s), 2 acceleration (rad/s²), 3 jerk (rad/s³), …

        Returns
        -------
        Extrema
            ``low``, ``high``, shape (dof,), and the times ``t_low``, ``t_high`` (s).

        Raises
        ------
        InvalidInput
            ``order`` is not a non-negative integer.
        """
        return piece_extrema(self._breaks, self._coeffs, order)

    @property
    def peak(self) -> dict[str, FloatArray]:
        """Exact largest ``|q̇|``, ``|q̈|``, ``|q⃛|`` per joint, keys ``velocity``, ``acceleration``, ``jerk``."""
        return {name: self.extrema(order).peak for name, order in _ORDERS.items()}

    def to_ppoly(self) -> PPoly:
        """The same trajectory as a :class:`scipy.interpolate.PPoly` (``extrapolate=False``).

        Joints with different breakpoints are re-expanded on the union of all breaks
        (zero-length pieces dropped), so one PPoly holds every joint: ``c`` has shape
        ``(d + 1, M, dof)`` in scipy's descending order and ``ppoly(t)`` returns (N, dof).
        Outside ``[0, duration]`` scipy gives NaN, where :meth:`sample` clamps.

        Returns
        -------
        scipy.interpolate.PPoly

        Examples
        --------
        >>> pp = PiecewisePolynomial([0.0, 1.0, 2.0], [[[0.0, 1.0], [1.0, 2.0]]])
        >>> pp.to_ppoly()(1.5).tolist()
        [2.0]
        """
        from scipy.interpolate import PPoly  # on use: keeps scipy.interpolate out of start-up

        x = np.unique(self._breaks)
        dof, k, w = self._coeffs.shape
        if x.shape[0] < 2:  # zero duration: one degenerate piece
            x = np.array([0.0, 0.0])
        start = x[:-1]
        piece = np.empty((dof, start.shape[0]), dtype=np.intp)
        for j in range(dof):  # a loop over joints, never over samples
            piece[j] = np.clip(np.searchsorted(self._breaks[j], start, side="right") - 1, 0, k - 1)
        c = self._coeffs[np.arange(dof)[:, None], piece]  # (dof, M, w) about the old piece starts
        delta = start[None, :] - self._breaks[np.arange(dof)[:, None], piece]  # new start − old start
        # Taylor shift: c'_n = Σ_{i≥n} C(i, n) δ^{i−n} c_i
        i = np.arange(w)
        binom = np.array([[math.comb(int(a), int(b)) if a >= b else 0 for a in i] for b in i], dtype=np.float64)
        powers = delta[:, :, None, None] ** np.clip(i[None, :] - i[:, None], 0, None)  # (dof, M, n, i)
        shifted = np.einsum("dmni,ni,dmi->dmn", powers, binom, c)  # binom is 0 where i < n
        return PPoly(np.ascontiguousarray(shifted[:, :, ::-1].transpose(2, 1, 0)), x, extrapolate=False)

    @classmethod
    def from_ppoly(cls, ppoly: PPoly) -> PiecewisePolynomial:
        """A :class:`PiecewisePolynomial` from a :class:`scipy.interpolate.PPoly`.

        Time is shifted so that it starts at 0 (``breaks = ppoly.x − ppoly.x[0]``);
        ``ppoly.c`` of shape ``(d + 1, K)`` is one joint, ``(d + 1, K, dof)`` several.

        Parameters
        ----------
        ppoly : scipy.interpolate.PPoly
            With increasing, finite breakpoints and finite coefficients.

        Returns
        -------
        PiecewisePolynomial

        Raises
        ------
        InvalidInput
            Not a PPoly, decreasing breakpoints, more than one trailing dimension, or
            non-finite values.

        Examples
        --------
        >>> from scipy.interpolate import CubicSpline
        >>> pp = PiecewisePolynomial.from_ppoly(CubicSpline([1.0, 2.0, 4.0], [0.0, 1.0, 0.0]))
        >>> pp.duration, pp.dof
        (3.0, 1)
        """
        from scipy.interpolate import PPoly  # on use: keeps scipy.interpolate out of start-up

        if not isinstance(ppoly, PPoly):
            raise InvalidInput(f"`ppoly` must be a scipy.interpolate.PPoly, got {type(ppoly).__name__}")
        x = as_float_array("ppoly.x", ppoly.x, ndim=1)
        c = as_float_array("ppoly.c", ppoly.c)
        if x.shape[0] >= 2 and x[-1] < x[0]:
            raise InvalidInput("`ppoly.x` must be increasing (a decreasing PPoly has no time direction here)")
        if c.ndim == 2:
            c = c[:, :, None]
        if c.ndim != 3:
            raise InvalidInput(f"`ppoly.c` must have shape (d + 1, K) or (d + 1, K, dof), got {c.shape}")
        coeffs = c[::-1].transpose(2, 1, 0)  # (dof, K, d + 1), ascending
        return cls(x - x[0], np.ascontiguousarray(coeffs))

    def __repr__(self) -> str:
        return f"PiecewisePolynomial(dof={self._dof}, pieces={self._coeffs.shape[1]}, duration={self._duration:.6g})"
