# A U that opens away from the line, as in obstacle-u-trap, with five robots inside,
# among them the robot ranked 1 (next to the min in key order); the robot ranked 2 starts
# outside, to the U's left. The robot ranked 1 leaves the path (the detour) and hangs from
# the robot ranked 2, which hangs from the min: two links from the min are too short a
# rope to get over an arm, so the robot ranked 2 takes a parent farther along the line
# (README, "A rope anchored farther along"). One of the random layouts of a check the
# rules were not tuned on.
name: obstacle-u-trap-five
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - {id: 0, value: 0.0, position: [20.0, 26.0]}
  - {id: 1, value: 19.0, position: [80.0, 26.0]}
  - {id: 2, value: 8.0, position: [47.05, 53.68]}
  - {id: 3, value: 1.0, position: [48.03, 63.97]}
  - {id: 4, value: 17.0, position: [53.45, 67.48]}
  - {id: 5, value: 9.0, position: [61.79, 65.45]}
  - {id: 6, value: 10.0, position: [52.37, 53.77]}
  - {id: 7, value: 12.0, position: [91.02, 43.44]}
  - {id: 8, value: 14.0, position: [89.51, 69.78]}
  - {id: 9, value: 16.0, position: [25.81, 94.12]}
  - {id: 10, value: 13.0, position: [39.17, 88.46]}
  - {id: 11, value: 7.0, position: [17.0, 60.21]}
  - {id: 12, value: 15.0, position: [77.23, 53.08]}
  - {id: 13, value: 11.0, position: [23.99, 78.43]}
  - {id: 14, value: 6.0, position: [17.09, 43.32]}
  - {id: 15, value: 4.0, position: [17.13, 66.62]}
  - {id: 16, value: 3.0, position: [87.43, 85.8]}
  - {id: 17, value: 5.0, position: [57.5, 83.31]}
  - {id: 18, value: 2.0, position: [26.73, 56.11]}
  - {id: 19, value: 18.0, position: [78.64, 33.31]}
avoidance: {method: fgm}
obstacles:
- polygon: [[32.48, 39.18], [67.95, 39.18], [67.95, 43.18], [32.48, 43.18]]
- polygon: [[32.48, 43.18], [36.48, 43.18], [36.48, 69.66], [32.48, 69.66]]
- polygon: [[63.95, 43.18], [67.95, 43.18], [67.95, 69.66], [63.95, 69.66]]
