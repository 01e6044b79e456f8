# A long wall: the detour over it is 60 long, so max_length 50 makes the scene infeasible
# (exit 1); `--max-length 60` makes it feasible again.
name: length-limited
space: [30, 30]
start: [10, 2]
goal: [20, 2]
obstacles:
  - {lo: [14, 0], hi: [16, 26], name: long-wall}
clearance: 1
segments: 4
max_length: 50
