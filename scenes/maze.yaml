# A switchback maze: four walls with alternating gaps; 8 segments are needed, 7 are not enough.
name: switchback-maze
space: [40, 40]
start: [2, 2]
goal: [2, 38]
obstacles:
  - {lo: [0, 6], hi: [32, 7], name: wall-1}
  - {lo: [8, 14], hi: [40, 15], name: wall-2}
  - {lo: [0, 22], hi: [32, 23], name: wall-3}
  - {lo: [8, 30], hi: [40, 31], name: wall-4}
clearance: 1
segments: 8
