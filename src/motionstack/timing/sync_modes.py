"""How the joints of a motion are synchronised: one word, ``sync``, and its choices.

Every call that synchronises joints takes ``sync``, a ``Literal`` of :data:`Sync`'s
values, restricted to what it offers:

* ``"phase"`` — every joint follows one normalised profile (a straight line in joint
  space);
* ``"time"`` — every joint starts and reaches its target together, each on its own
  profile;
* ``"none"`` — each joint on its own time-optimal profile, arriving when it can.

The command line offers exactly these values (``--sync``), read from the same
``Literal`` with :func:`typing.get_args`. This module imports nothing, so the command
line's help can read it for free.
"""

from __future__ import annotations

from typing import Literal, get_args

__all__ = ["ONLINE_SYNC", "POINT_TO_POINT_SYNC", "SYNC_MODES", "OnlineSync", "PointToPointSync", "Sync"]

Sync = Literal["time", "phase", "none"]
#: What :func:`motionstack.joint.point_to_point` offers (default ``"phase"``).
PointToPointSync = Literal["phase", "time"]
#: What :class:`motionstack.joint.OnlineGenerator` offers (default ``"time"``).
OnlineSync = Literal["time", "none"]

SYNC_MODES: tuple[str, ...] = get_args(Sync)
POINT_TO_POINT_SYNC: tuple[str, ...] = get_args(PointToPointSync)
ONLINE_SYNC: tuple[str, ...] = get_args(OnlineSync)
