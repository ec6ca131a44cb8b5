"""Arm configuration flags (re-exported: the parsing rules live in ``motionstack.spatial``,
below both ``robot`` and ``program``, which validate configuration strings alike)."""

from ..spatial import Configuration

__all__ = ["Configuration"]
