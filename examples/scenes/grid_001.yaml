# A map in the style of [Chowdhury, Q. 4]: a 35 x 25 workspace with rectangular
# obstacles imposed on it, a start and an end point (units: map cells).
name: grid_001
space: {bounds: [[0, 35], [0, 25]]}
obstacles:
  - box: {min: [5, 0], max: [8, 14]}
  - box: {min: [12, 8], max: [15, 25]}
  - box: {min: [19, 0], max: [22, 12]}
  - box: {min: [19, 16], max: [22, 25]}
  - box: {min: [26, 5], max: [29, 20]}
  - polygon: [[9, 18], [11, 16], [11, 21]]
start: [2, 3]
goal: [32, 22]
