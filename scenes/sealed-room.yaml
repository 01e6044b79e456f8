# The goal is inside a room with no door: no path exists for any N (exit 1).
name: sealed-room
space: [20, 20]
start: [2, 2]
goal: [10, 10]
obstacles:
  - {lo: [6, 6], hi: [14, 7], name: south-wall}
  - {lo: [6, 13], hi: [14, 14], name: north-wall}
  - {lo: [6, 6], hi: [7, 14], name: west-wall}
  - {lo: [13, 6], hi: [14, 14], name: east-wall}
clearance: 1
segments: 10
