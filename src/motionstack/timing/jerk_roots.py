"""Real roots of quadratics and quartics on an interval, compiled (numba) — for profile case analysis.

The jerk-limited state-to-state profiles (:mod:`.state_profiles`) reduce, case by case, to
one unknown that solves a polynomial of degree 2 or 4 (a duration, or a plateau length).

- :func:`quadratic_roots_in`: the stable closed form, one Newton polish per root.
- :func:`quartic_roots_in`: first a Budan–Fourier count (a few multiply-adds) that proves
  most intervals root-free, then *derivative isolation*: the roots of ``p′`` (a cubic, in
  closed form) split the interval into pieces where ``p`` is monotone, and each piece with
  a sign change holds exactly one root, found by Newton steps safeguarded by bisection. No
  root is missed between two distinct ones (unlike a sampling scan), and each converges to
  a few ulps.

Coefficients are scalars and roots come back as tuples: these run millions of times in a
batch, and numba array views (slices of a scratch array) each cost a reference count.
The functions are plain Python that numba compiles (``cache=True``); each ``.py_func`` is
the readable reference the tests compare the kernel against.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["quadratic_roots_in", "quartic_roots_in"]

_ITER = 80
_RTOL = 1e-15  # roots of p itself: to rounding


@njit(cache=True, error_model="numpy")
def _p(c0: float, c1: float, c2: float, c3: float, c4: float, x: float) -> float:
    return (((c4 * x + c3) * x + c2) * x + c1) * x + c0


@njit(cache=True, error_model="numpy")
def _dp(c1: float, c2: float, c3: float, c4: float, x: float) -> float:
    return ((4.0 * c4 * x + 3.0 * c3) * x + 2.0 * c2) * x + c1


@njit(cache=True, error_model="numpy")
def _root_between(c0: float, c1: float, c2: float, c3: float, c4: float, a: float, b: float, fa: float,
                  fb: float) -> float:
    """The one root of the monotone ``p`` in ``[a, b]`` where ``fa·fb ≤ 0``.

    Newton from the end nearer the root (by linear interpolation), kept inside the
    shrinking bracket; stops when a step is below ``_RTOL`` times the bracket's magnitude.
    """
    if fa == 0.0:
        return a
    if fb == 0.0:
        return b
    tol = _RTOL * max(abs(a), abs(b))
    x = a - fa * (b - a) / (fb - fa)
    for _ in range(_ITER):
        fx = _p(c0, c1, c2, c3, c4, x)
        if fx == 0.0:
            return x
        if (fx < 0.0) == (fa < 0.0):
            a, fa = x, fx
        else:
            b, fb = x, fx
        dx = _dp(c1, c2, c3, c4, x)
        xn = x - fx / dx if dx != 0.0 else 0.5 * (a + b)
        if abs(xn - x) <= tol or b - a <= tol:
            return min(max(xn, a), b)
        if not (a < xn < b):
            xn = 0.5 * (a + b)
        x = xn
    return x


@njit(cache=True, error_model="numpy")
def _cubic_roots(c3: float, c2: float, c1: float, c0: float) -> tuple[int, float, float, float]:
    """Real roots of ``c3 x³ + c2 x² + c1 x + c0``, ascending: ``(count, x0, x1, x2)``
    (closed form; used to split an interval, not as final roots)."""
    if c3 == 0.0:
        if c2 == 0.0:
            if c1 == 0.0:
                return 0, 0.0, 0.0, 0.0
            return 1, -c0 / c1, 0.0, 0.0
        disc = c1 * c1 - 4.0 * c2 * c0
        if disc < 0.0:
            return 0, 0.0, 0.0, 0.0
        q = -0.5 * (c1 + math.copysign(math.sqrt(disc), c1))
        r1 = q / c2
        r2 = c0 / q if q != 0.0 else r1
        return 2, min(r1, r2), max(r1, r2), 0.0
    a = c2 / c3
    b = c1 / c3
    c = c0 / c3
    p = b - a * a / 3.0
    q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + c
    shift = -a / 3.0
    disc = 0.25 * q * q + p * p * p / 27.0
    if disc > 0.0:
        sq = math.sqrt(disc)
        return 1, np.cbrt(-0.5 * q + sq) + np.cbrt(-0.5 * q - sq) + shift, 0.0, 0.0
    if p == 0.0:
        return 1, shift, 0.0, 0.0
    r = 2.0 * math.sqrt(-p / 3.0)
    arg = min(max(1.5 * q / p * math.sqrt(-3.0 / p), -1.0), 1.0)
    phi = math.acos(arg) / 3.0
    x0 = r * math.cos(phi) + shift
    x1 = r * math.cos(phi - 2.0 * math.pi / 3.0) + shift
    x2 = r * math.cos(phi - 4.0 * math.pi / 3.0) + shift
    lo = min(x0, min(x1, x2))
    hi = max(x0, max(x1, x2))
    return 3, lo, x0 + x1 + x2 - lo - hi, hi


@njit(cache=True, error_model="numpy")
def _sign_changes(c0: float, c1: float, c2: float, c3: float, c4: float, x: float) -> int:
    """Sign changes of the Taylor coefficients ``p(x), p′(x), p″(x)/2, p‴(x)/6, c₄`` of a
    quartic at ``x`` (synthetic division); −1 if one of them is 0."""
    b3 = c3 + x * c4                         # p = (((c4 x + c3) x + c2) x + c1) x + c0
    b2 = c2 + x * b3
    b1 = c1 + x * b2
    t0 = c0 + x * b1                         # p(x)
    e2 = b3 + x * c4
    e1 = b2 + x * e2
    t1 = b1 + x * e1                         # p′(x)
    f1 = e2 + x * c4
    t2 = e1 + x * f1                         # p″(x)/2
    t3 = f1 + x * c4                         # p‴(x)/6
    if t0 == 0.0 or t1 == 0.0 or t2 == 0.0 or t3 == 0.0 or c4 == 0.0:
        return -1
    return (int((t0 > 0.0) != (t1 > 0.0)) + int((t1 > 0.0) != (t2 > 0.0)) + int((t2 > 0.0) != (t3 > 0.0))
            + int((t3 > 0.0) != (c4 > 0.0)))


@njit(cache=True, error_model="numpy")
def _has_no_root(c0: float, c1: float, c2: float, c3: float, c4: float, lo: float, hi: float) -> bool:
    """True when Budan–Fourier proves the quartic has no root in ``[lo, hi]``.

    The number of roots in ``(lo, hi]`` is at most ``V(lo) − V(hi)`` (sign changes of the
    Taylor coefficients); equal counts with ``p(lo) ≠ 0`` mean none. A zero coefficient
    proves nothing (then the full isolation runs).
    """
    v_lo = _sign_changes(c0, c1, c2, c3, c4, lo)
    if v_lo < 0:
        return False
    v_hi = _sign_changes(c0, c1, c2, c3, c4, hi)
    return v_hi >= 0 and v_lo == v_hi


@njit(cache=True, error_model="numpy")
def quadratic_roots_in(c2: float, c1: float, c0: float, lo: float, hi: float) -> tuple[int, float, float]:
    """Real roots of ``c2 x² + c1 x + c0`` in ``[lo, hi]``, ascending: ``(count, r0, r1)``.

    The stable closed form (no cancellation), each root polished by one Newton step.
    """
    if not hi > lo:
        return 0, 0.0, 0.0
    if c2 == 0.0:
        if c1 == 0.0:
            return 0, 0.0, 0.0
        r = -c0 / c1
        return (1, r, 0.0) if lo <= r <= hi else (0, 0.0, 0.0)
    disc = c1 * c1 - 4.0 * c2 * c0
    if disc < 0.0:
        return 0, 0.0, 0.0
    q = -0.5 * (c1 + math.copysign(math.sqrt(disc), c1))
    r1 = q / c2
    r2 = c0 / q if q != 0.0 else r1
    if r2 < r1:
        r1, r2 = r2, r1
    m = 0
    out0 = 0.0
    out1 = 0.0
    for k in range(2):
        r = r1 if k == 0 else r2
        if k == 1 and r2 == r1:
            break
        dp = 2.0 * c2 * r + c1
        if dp != 0.0:
            r -= ((c2 * r + c1) * r + c0) / dp
        if lo <= r <= hi:
            if m == 0:
                out0 = r
            else:
                out1 = r
            m += 1
    return m, out0, out1


@njit(cache=True, error_model="numpy")
def quartic_roots_in(c0: float, c1: float, c2: float, c3: float, c4: float, lo: float,
                     hi: float) -> tuple[int, float, float, float, float]:
    """Real roots of ``c4 x⁴ + c3 x³ + c2 x² + c1 x + c0`` in ``[lo, hi]``, ascending:
    ``(count, r0, r1, r2, r3)`` (unused entries 0). A zero leading coefficient is allowed."""
    if not hi > lo:
        return 0, 0.0, 0.0, 0.0, 0.0
    if _has_no_root(c0, c1, c2, c3, c4, lo, hi):
        return 0, 0.0, 0.0, 0.0, 0.0
    nc, x0, x1, x2 = _cubic_roots(4.0 * c4, 3.0 * c3, 2.0 * c2, c1)  # critical points of p
    m = 0
    r = (0.0, 0.0, 0.0, 0.0)
    a = lo
    fa = _p(c0, c1, c2, c3, c4, a)
    for s in range(4):
        if s < nc:
            b = x0 if s == 0 else (x1 if s == 1 else x2)
            if not lo < b < hi:
                continue
        else:
            b = hi
        fb = _p(c0, c1, c2, c3, c4, b)
        if b > a and fa * fb <= 0.0 and not (fa == 0.0 and m > 0 and r[m - 1] == a):
            x = _root_between(c0, c1, c2, c3, c4, a, b, fa, fb)
            if m == 0:
                r = (x, 0.0, 0.0, 0.0)
            elif m == 1:
                r = (r[0], x, 0.0, 0.0)
            elif m == 2:
                r = (r[0], r[1], x, 0.0)
            else:
                r = (r[0], r[1], r[2], x)
            m += 1
        a, fa = b, fb
        if s >= nc:
            break
    return m, r[0], r[1], r[2], r[3]
