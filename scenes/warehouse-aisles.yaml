# A warehouse floor: five shelves with alternating gaps force a serpentine route.
name: warehouse-aisles
space: [40, 30]
start: [0, 0]
goal: [40, 30]
obstacles:
  - {lo: [5, 0], hi: [8, 24], name: shelf-1}
  - {lo: [12, 6], hi: [15, 30], name: shelf-2}
  - {lo: [19, 0], hi: [22, 24], name: shelf-3}
  - [[26, 6], [29, 30]]
  - {lo: [33, 0], hi: [36, 24], name: shelf-5}
clearance: 1
segments: 12
