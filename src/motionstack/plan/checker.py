"""The collision-checker protocol: the one place a new checker plugs into the planners.

A :class:`Checker` answers two questions for the planners and for the certified edges of
:class:`~motionstack.plan.Validity` (the validity checker and the motion validator of
OMPL's decomposition, the shape OMPL uses to plug VAMP's compiled checks in):

* :meth:`Checker.distances` — the signed distance of every robot body to its nearest
  obstacle at N configurations, shape ``(N, bodies)`` (joint units for a C-space scene,
  m for an arm; negative inside);
* :meth:`Checker.motion_bound` — how far any point of each body can move along straight
  C-space steps ``dQ``, shape ``(N, bodies)`` (a Lipschitz bound of the bodies' positions
  in ``q``).

An edge ``qa → qb`` is certified free when ``d_a + d_b − L > 2·margin`` for every body
(:mod:`motionstack.plan.motion`). That argument holds for the true distance, so it holds
just as well for any **lower bound** of it: a checker declares which it computes in
:attr:`Checker.distance_bound`,

* ``"exact"`` — the distance itself (the C-space geometry of
  :class:`~motionstack.plan.cspace_checker.CSpaceChecker`, coal's in
  :class:`~motionstack.plan.arm_checker.ArmChecker`): a configuration it finds within the
  margin is in contact;
* ``"lower_bound"`` — a certified lower bound (e.g. spheres that contain the robot's
  links): a configuration it finds within the margin is *not certified* free, which is
  not the same as in contact; every free verdict stays certified.

A checker may also offer a compiled kernel (:attr:`Checker.kernel`, a
:class:`CompiledKernel`, or ``None``): the batch validators then run its compiled
distances and edge certificates, and RRT-Connect its compiled loop; the results are the
same as the numpy path's (the kernels are tested against it). Nothing else in the
planners looks at the checker's type.

Examples
--------
A checker of its own — a C-space checker whose distance is shrunk by 0.01 and therefore
declared a lower bound — passed to :func:`~motionstack.plan.plan`:

>>> import numpy as np
>>> from motionstack.plan import CBox, Scene, make_checker, plan, validate_checker
>>> scene = Scene.cspace([[0, 1], [0, 1]], [CBox([0.45, 0.0], [0.55, 0.6])], [0.1, 0.2], [0.9, 0.2])
>>> class Shrunk:
...     distance_bound = "lower_bound"
...     kernel = None
...     def __init__(self, inner):
...         self.inner, self.dof, self.body_names = inner, inner.dof, inner.body_names
...     def distances(self, Q):
...         return self.inner.distances(Q) - 0.01
...     def motion_bound(self, dQ):
...         return self.inner.motion_bound(dQ)
>>> checker = validate_checker(Shrunk(make_checker(scene)))
>>> res = plan(scene, checker=checker, seed=1)
>>> res.status.name, bool(res.clearance > 0)
('EXACT', True)
"""

from __future__ import annotations

from typing import Literal, Protocol, get_args, runtime_checkable

import numpy as np

from ..errors import InvalidInput
from ..validation import FloatArray

__all__ = ["DISTANCE_BOUNDS", "Checker", "CompiledKernel", "DistanceBound", "validate_checker"]

#: What a checker's distance is: the distance itself, or a certified lower bound of it.
DistanceBound = Literal["exact", "lower_bound"]
#: The values of :data:`DistanceBound`.
DISTANCE_BOUNDS: tuple[str, ...] = get_args(DistanceBound)


@runtime_checkable
class CompiledKernel(Protocol):
    """A checker's compiled batch validator (numba), with the same results as the numpy path.

    Arrays are C-contiguous float64; ``bodies`` is the checker's number of bodies.
    """

    def warm_up(self) -> None:
        """Load (or compile) the kernels, so that the one-time cost falls outside a planner's clock."""
        ...

    def distances(self, Q: FloatArray) -> FloatArray:
        """Signed distances of configurations ``Q`` (N, dof): (N, bodies), as :meth:`Checker.distances`."""
        ...

    def certify(self, QA: FloatArray, QB: FloatArray, DA: FloatArray, DB: FloatArray,
                margin: float) -> tuple[np.ndarray, FloatArray, np.ndarray]:
        """Certify the M straight edges ``QA[m] → QB[m]`` given their end distances (M, bodies).

        Returns ``(free (M,) bool, clearance (M,), evaluations (M,) int)`` — the verdicts of
        :meth:`~motionstack.plan.Validity.edges` (same bisection, same clearance).
        """
        ...

    def rrt_connect_chunk(self, tq: FloatArray, td: FloatArray, tp: np.ndarray, n: np.ndarray, a: int,
                          samples: FloatArray, step: float, margin: float,
                          counters: np.ndarray) -> tuple[int, int, int, int, int]:
        """RRT-Connect iterations on the rows of ``samples`` (see :func:`motionstack.plan.rrt.rrt_connect`).

        Trees ``tq`` (2, cap, dof), their smallest body distances ``td`` (2, cap), parents
        ``tp`` (2, cap), sizes ``n`` (2,), active tree ``a``; ``counters`` (2,) counts the
        configurations and edges checked. Returns ``(code, a, j, k, rows used)``: code 1
        connected (node j of tree a meets node k of tree 1 − a), 0 samples used up, 2
        capacity nearly full.
        """
        ...


@runtime_checkable
class Checker(Protocol):
    """Signed distances of a robot's bodies to a scene's obstacles (see module docstring).

    Attributes
    ----------
    dof : int
        Size of a configuration.
    body_names : tuple of str
        One name per body (the columns of :meth:`distances`), for messages.
    distance_bound : {"exact", "lower_bound"}
        Whether :meth:`distances` is the distance or a certified lower bound of it.
    kernel : CompiledKernel or None
        The compiled batch validator, or ``None`` (numpy path only).
    """

    dof: int
    body_names: tuple[str, ...]
    distance_bound: DistanceBound
    kernel: CompiledKernel | None

    def distances(self, Q: FloatArray) -> FloatArray:
        """Signed distance of every body to its nearest obstacle at ``Q`` (N, dof): (N, bodies)."""
        ...

    def motion_bound(self, dQ: FloatArray) -> FloatArray:
        """Largest displacement of any point of each body along steps ``dQ`` (N, dof): (N, bodies)."""
        ...


_MEMBERS = ("dof", "body_names", "distance_bound", "kernel", "distances", "motion_bound")
_KERNEL_MEMBERS = ("warm_up", "distances", "certify", "rrt_connect_chunk")


def validate_checker(checker: object) -> Checker:
    """``checker`` itself once it is a :class:`Checker`; otherwise say what is missing.

    Raises
    ------
    InvalidInput
        A member of the protocol is missing, ``distance_bound`` is not ``"exact"`` or
        ``"lower_bound"``, or the ``kernel`` is neither None nor a :class:`CompiledKernel`.
    """
    kind = type(checker).__name__
    missing = [m for m in _MEMBERS if not hasattr(checker, m)]
    if missing:
        raise InvalidInput(f"`checker` ({kind}) must implement motionstack.plan.Checker; it has no "
                           + ", ".join(f"`{m}`" for m in missing))
    bound = checker.distance_bound
    if bound not in DISTANCE_BOUNDS:
        raise InvalidInput(f"`checker.distance_bound` ({kind}) must be one of {', '.join(map(repr, DISTANCE_BOUNDS))}, "
                           f"got {bound!r}")
    kernel = checker.kernel
    if kernel is not None:
        absent = [m for m in _KERNEL_MEMBERS if not callable(getattr(kernel, m, None))]
        if absent:
            raise InvalidInput(f"`checker.kernel` ({type(kernel).__name__}) must be None or implement "
                               "motionstack.plan.CompiledKernel; it has no " + ", ".join(f"`{m}`" for m in absent))
    return checker  # type: ignore[return-value]
