"""Plan through the 0.02-wide gap of the narrow-passage benchmark with several planners.

Every path is certified: its clearance is a proven lower bound on the distance to the
walls along the whole path, not a property of samples.
"""

from pathlib import Path

from motionstack.io import load_scene
from motionstack.plan import PlanStatus, plan

scene = load_scene(Path(__file__).parent / "scenes" / "narrow_passage.yaml")
for planner in ("rrt-connect", "rrt", "grid"):
    options = {"resolution": 150} if planner == "grid" else {}
    res = plan(scene, planner=planner, seed=1, time_limit=10.0, **options)
    line = f"{planner:12s} {res.status.name:10s}"
    if res.status is PlanStatus.EXACT:
        line += f" length {res.length:.4f}  clearance {res.clearance:.2e}  waypoints {len(res.path)}"
    print(line + f"  ({res.reason})")
