"""The worked examples of [ZhaChen], reproduced: not part of the optimisation API.

:mod:`motionstack.optimize` is the library (pose-trajectory optimisation, indices, curves,
coordination, polishing, template fitting); this subpackage holds what reproduces the
paper's numbers on top of it, importable because ``motionstack optimize planar3r-example``,
``motionstack polish fit --table3`` and the tests run them:

- :func:`planar3r_example`: Example 1 of [ZhaChen, §5.2] (a planar 3R arm's most
  dexterous path), with :func:`planar3r_objective`, :func:`check_published_coefficients`
  (the published Table 1 coefficients), :data:`PLANAR3R_LINKS`, :data:`SEED_COEFFICIENTS`;
- :func:`puma_welding_example`: Example 2 (PUMA 560 arc welding), :func:`welding_knots`,
  :data:`WELD_CONFIGURATIONS`;
- :data:`TABLE3_WEIGHTS`: the template-fitting weights of [ZhaChen, §7.1, Table 3].
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ...lazy_exports import lazy_exports

_EXPORTS = {
    "PLANAR3R_LINKS": "planar3r",
    "SEED_COEFFICIENTS": "planar3r",
    "PublishedCheck": "planar3r",
    "check_published_coefficients": "planar3r",
    "planar3r_example": "planar3r",
    "planar3r_objective": "planar3r",
    "TABLE3_WEIGHTS": "template_weights",
    "WELD_CONFIGURATIONS": "welding",
    "puma_welding_example": "welding",
    "welding_knots": "welding",
}

__all__ = [
    "PLANAR3R_LINKS",
    "SEED_COEFFICIENTS",
    "TABLE3_WEIGHTS",
    "WELD_CONFIGURATIONS",
    "check_published_coefficients",
    "planar3r_example",
    "planar3r_objective",
    "PublishedCheck",
    "puma_welding_example",
    "welding_knots",
]

if TYPE_CHECKING:
    from .planar3r import (
        PLANAR3R_LINKS,
        SEED_COEFFICIENTS,
        PublishedCheck,
        check_published_coefficients,
        planar3r_example,
        planar3r_objective,
    )
    from .template_weights import TABLE3_WEIGHTS
    from .welding import WELD_CONFIGURATIONS, puma_welding_example, welding_knots


__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)
