# Two robots swap ends of a corridor with one passing bay (at x = 3): one waits in the bay
# while the other goes by.  Robots of size 1/2 on the cell lattice never share a cell or
# pass through each other (drawn as the cells of a grid map).
# planc --solve scenes/corridor-swap.yaml --minimize makespan
name: corridor-swap
space: [6, 1]
robots:
  - {name: east, start: [0, 0], goal: [6, 0], size: 0.5}
  - {name: west, start: [6, 0], goal: [0, 0], size: 0.5}
obstacles:
  - {lo: [0, 1], hi: [2, 1], name: wall-left}
  - {lo: [4, 1], hi: [6, 1], name: wall-right}
clearance: 1
segments: 6
frame: {origin: [0, 0], step: [1, 1]}   # cells: each point is the centre of a unit cell
