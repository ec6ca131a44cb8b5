"""Compile the numba kernels once before the fuzz cases run.

Each case runs under a hang guard of a few seconds (``fuzz_harness.CASE_SECONDS``). On a
fresh clone numba's cache is empty and the first call of a compiled kernel takes 5–15 s
to compile, which is not a hang of the case: the kernels the fuzz suites reach are called
once here, outside the guard.
"""

import warnings

import numpy as np
import pytest


@pytest.fixture(scope="session", autouse=True)
def compiled_kernels():
    from motionstack import JointLimits
    from motionstack.joint import point_to_point, point_to_point_durations
    from motionstack.robot import load_robot

    lim = JointLimits(velocity=[1.0], acceleration=[2.0], jerk=[10.0])
    point_to_point([0.0], [1.0], limits=lim, v0=[0.5], a0=[0.1], v1=[0.2], a1=[0.0])
    point_to_point_durations(np.zeros((2, 1)), np.ones((2, 1)), limits=lim, v0=np.full((2, 1), 0.5),
                             a0=np.zeros((2, 1)))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        arm = load_robot("arm7")
    arm.ik_numeric(arm.fk(arm.home + 0.05), arm.home)
    arm.ik_numeric_batch(arm.fk(np.array([arm.home + 0.05])), arm.home)
