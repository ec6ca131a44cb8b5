"""Path shortening and smoothing that stay certified.

* :func:`shortcut` — repeatedly picks two random points on the path (anywhere along its
  edges, not only at waypoints — "partial shortcuts", Geraerts & Overmars 2007) and
  replaces the stretch between them by the straight edge when that edge is certified;
  then drops waypoints whose two neighbours see each other (certified).
* :func:`smooth` — corner cutting (Chaikin): each interior corner is replaced by the
  points at ¼ and ¾ of its edges when the new edge between them is certified.

Every replacement edge passes :meth:`Validity.edge`, so the result is as certified as the
input; both only ever shorten the path.
"""

from __future__ import annotations

import numpy as np

from ..validation import FloatArray
from .motion import Validity

__all__ = ["path_length", "prune", "shortcut", "smooth"]


def path_length(path: FloatArray) -> float:
    """Sum of the Euclidean edge lengths of a polyline (n, dof)."""
    P = np.atleast_2d(path)
    return float(np.linalg.norm(np.diff(P, axis=0), axis=1).sum()) if P.shape[0] > 1 else 0.0


def _dedupe(P: FloatArray) -> FloatArray:
    keep = np.ones(P.shape[0], dtype=bool)
    keep[1:] = np.linalg.norm(np.diff(P, axis=0), axis=1) > 1e-12
    keep[-1] = True
    return P[keep]


def prune(validity: Validity, path: FloatArray) -> FloatArray:
    """Greedy: from each kept waypoint, jump to the farthest later waypoint it sees (certified)."""
    P = _dedupe(np.atleast_2d(path))
    n = P.shape[0]
    if n <= 2:
        return P
    out = [0]
    i = 0
    while i < n - 1:
        j = n - 1
        while j > i + 1 and not validity.edge(P[i], P[j]).free:
            j -= 1
        out.append(j)
        i = j
    return P[out]


def shortcut(validity: Validity, path: FloatArray, rng: np.random.Generator, *, attempts: int = 60,
             deadline: float | None = None) -> FloatArray:
    """Random partial shortcuts (module docstring), then :func:`prune`.

    Parameters
    ----------
    attempts : int
        Number of random pairs tried.
    deadline : float, optional
        ``time.perf_counter()`` value after which no further attempt starts.
    """
    import time

    P = prune(validity, path)
    for _ in range(attempts):
        if P.shape[0] <= 2 or (deadline is not None and time.perf_counter() >= deadline):
            break
        seg = np.linalg.norm(np.diff(P, axis=0), axis=1)
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        s1, s2 = np.sort(rng.random(2) * cum[-1])
        i = min(int(np.searchsorted(cum, s1, side="right") - 1), P.shape[0] - 2)
        j = min(int(np.searchsorted(cum, s2, side="right") - 1), P.shape[0] - 2)
        if i == j:
            continue
        a = P[i] + (s1 - cum[i]) / max(seg[i], 1e-300) * (P[i + 1] - P[i])
        b = P[j] + (s2 - cum[j]) / max(seg[j], 1e-300) * (P[j + 1] - P[j])
        old = (cum[i + 1] - s1) + (cum[j] - cum[i + 1]) + (s2 - cum[j])
        if np.linalg.norm(b - a) >= old - 1e-12:
            continue
        if validity.edge(a, b).free:
            P = _dedupe(np.vstack([P[: i + 1], a, b, P[j + 1:]]))
    return prune(validity, P)


def smooth(validity: Validity, path: FloatArray, *, rounds: int = 3) -> FloatArray:
    """Certified Chaikin corner cutting, ``rounds`` passes (module docstring)."""
    P = _dedupe(np.atleast_2d(path))
    for _ in range(rounds):
        if P.shape[0] <= 2:
            break
        out = [P[0]]
        for k in range(1, P.shape[0] - 1):
            prev, here, nxt = out[-1], P[k], P[k + 1]
            a = here + 0.25 * (prev - here)
            b = here + 0.25 * (nxt - here)
            # prev→a and b→next lie on certified edges; only the new edge a→b needs a proof
            if validity.edge(a, b).free:
                out.extend([a, b])
            else:
                out.append(here)
        out.append(P[-1])
        P = _dedupe(np.array(out))
    return P
