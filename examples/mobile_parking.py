"""Parking manoeuvres and a tracking run, end to end ([Chowdhury]; theory: docs/theory/mobile.md).

Plans the two manoeuvres of [Chowdhury, Q. 5.1] for a rear-driven car (Cartesian polynomials),
times them under |v| ≤ 1 m/s, |φ̇| ≤ 1 rad/s (uniform and time-optimal), tracks the
parallel one with input–output linearisation under perturbations, and prints the
accessibility ranks of [Chowdhury, Q. 3].
"""

import numpy as np

from motionstack.limits import CartesianLimits
from motionstack.mobile import (
    CarLike,
    IOLinearization,
    Perturbation,
    RhombicLike,
    Unicycle,
    accessibility,
    plan_trajectory,
    references,
    track,
)

for model in (Unicycle(), CarLike(), CarLike(drive="front"), RhombicLike()):
    print(accessibility(model))

car = CarLike(wheelbase=0.5)
limits = {"cartesian": CartesianLimits(linear_velocity=1.0), "steering_velocity": 1.0}   # |v| ≤ 1 m/s, |φ̇| ≤ 1 rad/s
cases = {"manoeuvre": ([1, 1, np.pi / 2, 0], [4, 4, -np.pi, 0]), "parallel": ([1, 1, 0, 0], [4, 4, 0, 0])}
for name, (qi, qf) in cases.items():
    for timing in ("uniform", "optimal"):
        traj = plan_trajectory(car, qi, qf, **limits, timing=timing)
        print(f"{name:9s} {timing:8s} {traj}")

traj = plan_trajectory(car, *cases["parallel"], **limits)
res = track(car, references.from_trajectory(traj), controller=IOLinearization(offset=0.2, gains=(2.0, 2.0)),
            duration=traj.duration, perturbation=Perturbation(offset=0.2, noise=0.01, slip=0.05, seed=1))
print(res)
