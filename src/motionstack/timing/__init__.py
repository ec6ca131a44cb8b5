"""Timing laws and profiles: normalised laws, trapezoidal and double-S, scaling, synchronisation.

The names load on first use (:mod:`motionstack.lazy_exports`): the command line reads the
synchronisation choices (:mod:`.sync_modes`) without importing numpy.
"""

from typing import TYPE_CHECKING

from ..lazy_exports import lazy_exports

_EXPORTS = {
    "PiecewisePolynomial": "piecewise",
    "ONLINE_SYNC": "sync_modes",
    "POINT_TO_POINT_SYNC": "sync_modes",
    "SYNC_MODES": "sync_modes",
    "OnlineSync": "sync_modes",
    "PointToPointSync": "sync_modes",
    "Sync": "sync_modes",
}

__all__ = ["ONLINE_SYNC", "POINT_TO_POINT_SYNC", "SYNC_MODES", "OnlineSync", "PiecewisePolynomial",
           "PointToPointSync", "Sync"]

if TYPE_CHECKING:
    from .piecewise import PiecewisePolynomial
    from .sync_modes import (
        ONLINE_SYNC,
        POINT_TO_POINT_SYNC,
        SYNC_MODES,
        OnlineSync,
        PointToPointSync,
        Sync,
    )

__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)
