# In the style of the paper's Figure 1: a rectilinear path keeping distance d from boxes.
name: paper-figure1
space: [20, 16]
start: [1, 2]
goal: [19, 14]
obstacles:
  - {lo: [4, 0], hi: [7, 9]}
  - {lo: [10, 6], hi: [14, 16]}
  - {lo: [16, 2], hi: [18, 5]}
clearance: 1
segments: 6
