# The narrow-passage planning benchmark, case (a) of bench/plan.py: the unit square, a
# wall at x in [0.48, 0.52] with a 0.02-wide gap off centre (y in [0.79, 0.81]).
name: narrow_passage
space: {bounds: [[0, 1], [0, 1]]}
obstacles:
  - box: {min: [0.48, 0.0], max: [0.52, 0.79]}
  - box: {min: [0.48, 0.81], max: [0.52, 1.0]}
start: [0.1, 0.5]
goal: [0.9, 0.5]
