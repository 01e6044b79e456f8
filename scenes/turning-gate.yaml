# A robot that turns: in its start pose it cannot pass the wall at x = 4..5; turned a quarter
# (pose 1) it fits the gap at y = 2..4, but in that pose it cannot stand in the left part of
# the room, nor turn there. planc --solve finds where to turn; without the turn it is unsat.
name: turning-gate
space: [10, 6]
start: [0, 3]
goal: [10, 3]
clearance: 1
segments: 3
obstacles:
  - [[4, 0], [5, 6]]
rotation_set: "yaw:4 (two of its poses)"
poses:
  - {rotation: [1, 0, 0, 0]}
  - rotation: [0.7071067811865476, 0, 0, 0.7071067811865476]
    obstacles:
      - [[4, 0], [5, 1]]
      - [[4, 5], [5, 6]]
      - [[0, 0], [1, 6]]
turns:
  - between: [0, 1]
    obstacles: [[[0, 0], [1, 6]]]
goal_pose: 0
