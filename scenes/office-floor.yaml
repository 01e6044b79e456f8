# An office floor: a corridor wall with one doorway, offices with doors.
name: office-floor
space: [60, 40]
start: [5, 5]
goal: [50, 35]
obstacles:
  - {lo: [0, 19], hi: [26, 20], name: corridor-wall-west}
  - {lo: [34, 19], hi: [60, 20], name: corridor-wall-east}
  - {lo: [30, 20], hi: [31, 33], name: north-partition}
  - {lo: [15, 0], hi: [16, 12], name: south-partition}
  - {lo: [40, 26], hi: [44, 30], name: meeting-table}
clearance: 1
segments: 6
