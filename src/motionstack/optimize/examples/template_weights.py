"""The template-fitting weights of [ZhaChen, §7.1, Table 3], for reproducing its fits."""

from __future__ import annotations

__all__ = ["TABLE3_WEIGHTS"]

#: Table 3 of [ZhaChen, §7.1]: weights of measure points 1–10 and of the height, per fitting pass.
TABLE3_WEIGHTS = {
    "convex": ((10.0, 2.0, 2.0, 2.0, 2.0, 1.0, 1.0, 1.0, 1.0, 1.0), 10.0),
    "concave": ((1.0, 1.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0, 2.0, 10.0), 10.0),
}
