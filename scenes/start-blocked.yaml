# The start lies inside a crate's clearance zone: a valid scene with no path (exit 1).
name: start-blocked
space: [20, 20]
start: [5, 5]
goal: [15, 15]
obstacles:
  - {lo: [4, 4], hi: [6, 6], name: crate}
clearance: 1
segments: 4
