"""Wall time of the pose-optimisation examples of [ZhaChen, §5.2]: the planar 3R (SLSQP, 20 starts)
and the PUMA 560 weld path.

Run: PYTHONPATH=src python bench/optimize.py
"""

import time

from motionstack.optimize.examples import planar3r_example, puma_welding_example


def main() -> None:
    t = time.perf_counter()
    r = planar3r_example(starts=20)
    print(f"planar3r SLSQP x20: {time.perf_counter() - t:.3f} s wall, F = {r.objective:.6f} "
          f"(line {r.baseline:.4f}), {r.iterations} iterations, status {r.status.value}")
    t = time.perf_counter()
    r = planar3r_example(method="de")
    print(f"planar3r DE+SLSQP : {time.perf_counter() - t:.3f} s wall, F = {r.objective:.6f}")
    t = time.perf_counter()
    r = puma_welding_example(starts=4)
    print(f"puma560 weld x4   : {time.perf_counter() - t:.3f} s wall, F = {r.objective:.6f} "
          f"(reference {r.baseline:.6f}), {r.evaluations} evaluations, status {r.status.value}")
    worst = ", ".join(f"{c.name} {c.worst:.4g}" for c in r.constraints)
    print(f"  constraints: {worst}")


if __name__ == "__main__":
    main()
