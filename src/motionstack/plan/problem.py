"""One planning run's state shared by the planners: validity, seeded samples, the clock."""

from __future__ import annotations

import time

import numpy as np

from ..errors import InvalidInput
from ..validation import FloatArray
from .arm_checker import ArmChecker
from .checker import Checker, validate_checker
from .cspace_checker import CSpaceChecker
from .motion import Validity
from .scene import Scene

__all__ = ["Problem", "SampleStream", "make_checker"]


def make_checker(scene: Scene) -> Checker:
    """The :class:`~motionstack.plan.Checker` of a scene: exact C-space geometry with the
    compiled point-robot kernel (:class:`~motionstack.plan.cspace_checker.CSpaceChecker`),
    or coal for an arm (:class:`~motionstack.plan.arm_checker.ArmChecker`)."""
    if scene.is_arm:
        return ArmChecker(scene)
    return CSpaceChecker(scene.obstacles, scene.dof)


class SampleStream:
    """Uniform samples in the bounds, drawn in seeded chunks (so compiled kernels and the
    Python planners consume the very same numbers)."""

    def __init__(self, rng: np.random.Generator, lower: FloatArray, upper: FloatArray, chunk: int = 512) -> None:
        self.rng = rng
        self.lower = lower
        self.span = upper - lower
        self.chunk = chunk
        self._buf = np.empty((0, lower.shape[0]))
        self._i = 0

    def block(self) -> FloatArray:
        """The next chunk of unit-cube samples, shape (chunk, dof) (advances the stream)."""
        return self.rng.random((self.chunk, self.lower.shape[0]))

    def next(self) -> FloatArray:
        if self._i >= self._buf.shape[0]:
            self._buf = self.lower + self.block() * self.span
            self._i = 0
        q = self._buf[self._i]
        self._i += 1
        return q

    def pending(self) -> FloatArray:
        """The not yet consumed rows of the current chunk (a new chunk when it is used up);
        call :meth:`advance` with how many of them were consumed."""
        if self._i >= self._buf.shape[0]:
            self._buf = self.lower + self.block() * self.span
            self._i = 0
        return self._buf[self._i:]

    def advance(self, rows: int) -> None:
        self._i += int(rows)

    def many(self, n: int) -> FloatArray:
        return self.lower + self.rng.random((n, self.lower.shape[0])) * self.span


class Problem:
    """Scene + validity + seeded randomness + deadline for one planning run.

    ``checker`` is any :class:`~motionstack.plan.Checker` for the scene (default:
    :func:`make_checker`).
    """

    def __init__(self, scene: Scene, *, seed: int, time_limit: float, checker: Checker | None = None) -> None:
        if not isinstance(scene, Scene):
            raise InvalidInput(f"`scene` must be a Scene, got {type(scene).__name__}")
        if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
            raise InvalidInput(f"`seed` must be an integer ≥ 0, got {seed!r}")
        if not (isinstance(time_limit, int | float) and np.isfinite(time_limit) and time_limit > 0):
            raise InvalidInput(f"`time_limit` must be finite and > 0 s, got {time_limit!r}")
        self.scene = scene
        self.dof = scene.dof
        self.lower = np.array(scene.lower)
        self.upper = np.array(scene.upper)
        self.checker = make_checker(scene) if checker is None else validate_checker(checker)
        if self.checker.dof != self.dof:
            raise InvalidInput(f"`checker` ({type(self.checker).__name__}) checks {self.checker.dof} coordinates, "
                               f"scene {scene.name!r} has {self.dof}")
        self.validity = Validity(self.checker, self.lower, self.upper, margin=scene.margin)
        self.rng = np.random.default_rng(int(seed))
        self.samples = SampleStream(self.rng, self.lower, self.upper)
        self.start = np.array(scene.start)
        self.goal = np.array(scene.goal)
        self.t0 = time.perf_counter()
        self.deadline = self.t0 + float(time_limit)
        self.time_limit = float(time_limit)
        #: default step (C-space norm): a fifth of the bounds' diagonal, as OMPL's range
        self.range = 0.2 * float(np.linalg.norm(self.upper - self.lower))

    def expired(self) -> bool:
        return time.perf_counter() >= self.deadline

    def elapsed(self) -> float:
        return time.perf_counter() - self.t0
