# A yard of crates; seven of them ring the goal with gaps narrower than the clearance:
# no path for any N (exit 1).  `planc --solve --explain` names the seven.
name: walled-in
space: [40, 30]
start: [3, 3]
goal: [30, 20]
obstacles:
  - {lo: [5, 8], hi: [7, 10]}
  - {lo: [10, 3], hi: [12, 5]}
  - {lo: [14, 10], hi: [16, 12]}
  - {lo: [8, 18], hi: [10, 20]}
  - {lo: [25, 15], hi: [29, 16], name: ring-south-west}
  - {lo: [4, 24], hi: [6, 26]}
  - {lo: [18, 22], hi: [20, 24]}
  - {lo: [30, 15], hi: [35, 16], name: ring-south-east}
  - {lo: [20, 5], hi: [22, 7]}
  - {lo: [17, 15], hi: [19, 17]}
  - {lo: [25, 17], hi: [26, 23], name: ring-west}
  - {lo: [12, 26], hi: [14, 28]}
  - {lo: [37, 5], hi: [39, 7]}
  - {lo: [34, 17], hi: [35, 20], name: ring-east-low}
  - {lo: [30, 6], hi: [32, 8]}
  - {lo: [24, 9], hi: [26, 11]}
  - {lo: [25, 24], hi: [29, 25], name: ring-north-west}
  - {lo: [37, 26], hi: [39, 28]}
  - {lo: [34, 21], hi: [35, 23], name: ring-east-high}
  - {lo: [21, 27], hi: [23, 29]}
  - {lo: [36, 12], hi: [38, 14]}
  - {lo: [30, 24], hi: [35, 25], name: ring-north-east}
clearance: 1
segments: 12
