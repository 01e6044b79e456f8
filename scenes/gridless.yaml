# Real-valued (gridless) planning: decimal sizes and a half-unit clearance.
name: gridless-workcell
space: [12.5, 8.25]
start: [0.5, 0.5]
goal: [12, 7.75]
obstacles:
  - {lo: [3.2, 0], hi: [4.1, 6.3], name: conveyor}
  - {lo: [7.6, 2.05], hi: [8.4, 8.25], name: robot-cell}
clearance: 0.5
segments: 6
domain: real
