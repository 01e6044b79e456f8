# A drone climbs a three-storey building; the stairwells are at opposite corners.
name: drone-building
space: [30, 30, 30]
start: [2, 2, 0]
goal: [25, 25, 28]
obstacles:
  - {lo: [0, 0, 9], hi: [30, 18, 10], name: floor-1-south}
  - {lo: [0, 18, 9], hi: [18, 30, 10], name: floor-1-west}
  - {lo: [12, 0, 19], hi: [30, 30, 20], name: floor-2-east}
  - {lo: [0, 12, 19], hi: [12, 30, 20], name: floor-2-north}
  - {lo: [14, 14, 0], hi: [16, 16, 9], name: pillar}
clearance: 1
segments: 10
