# cor-50-w12-lostmin seed 5 as random placement drew it before the line's ends kept off
# the walls: the max 1.9 from a wall. A lost min leaves 49 robots a line too short, and
# the max makes room (tests/test_faults.py).
name: max-near-wall
seed: 5
world: {size: [180, 12]}
robots:
  list:
  - {id: 0, value: 44, position: [72.6582, 8.7895]}
  - {id: 1, value: 38, position: [6.1989, 0.7283]}
  - {id: 2, value: 39, position: [22.5686, 6.7149]}
  - {id: 3, value: 0, position: [24.3025, 3.8425]}
  - {id: 4, value: 49, position: [88.6748, 1.8871]}
  - {id: 5, value: 14, position: [72.5558, 10.0501]}
  - {id: 6, value: 41, position: [64.4936, 1.7253]}
  - {id: 7, value: 24, position: [18.8487, 5.1883]}
  - {id: 8, value: 3, position: [178.3822, 9.1767]}
  - {id: 9, value: 22, position: [28.2955, 5.9274]}
  - {id: 10, value: 35, position: [73.1897, 1.0870]}
  - {id: 11, value: 13, position: [15.2754, 5.3022]}
  - {id: 12, value: 29, position: [27.7356, 9.0785]}
  - {id: 13, value: 16, position: [115.4510, 9.6485]}
  - {id: 14, value: 8, position: [137.0038, 8.6838]}
  - {id: 15, value: 40, position: [120.2353, 9.1016]}
  - {id: 16, value: 2, position: [45.8807, 5.2013]}
  - {id: 17, value: 27, position: [4.9727, 6.0324]}
  - {id: 18, value: 46, position: [141.0941, 10.5048]}
  - {id: 19, value: 9, position: [106.4411, 9.8551]}
  - {id: 20, value: 12, position: [1.8578, 0.5370]}
  - {id: 21, value: 47, position: [78.9268, 3.4927]}
  - {id: 22, value: 6, position: [106.0747, 2.8951]}
  - {id: 23, value: 17, position: [57.5867, 10.4381]}
  - {id: 24, value: 45, position: [170.5950, 3.2390]}
  - {id: 25, value: 18, position: [82.4581, 0.6079]}
  - {id: 26, value: 4, position: [9.9247, 4.4992]}
  - {id: 27, value: 20, position: [153.8762, 8.7442]}
  - {id: 28, value: 21, position: [131.8481, 4.9327]}
  - {id: 29, value: 42, position: [111.4456, 6.9892]}
  - {id: 30, value: 1, position: [113.6097, 1.7187]}
  - {id: 31, value: 19, position: [26.3113, 10.8580]}
  - {id: 32, value: 15, position: [51.2896, 1.7895]}
  - {id: 33, value: 32, position: [66.5098, 5.0405]}
  - {id: 34, value: 28, position: [31.7980, 7.4486]}
  - {id: 35, value: 33, position: [84.6835, 2.7970]}
  - {id: 36, value: 36, position: [17.6821, 2.2188]}
  - {id: 37, value: 30, position: [142.8779, 5.5223]}
  - {id: 38, value: 37, position: [147.3279, 4.7506]}
  - {id: 39, value: 25, position: [56.6671, 7.9039]}
  - {id: 40, value: 34, position: [81.2432, 2.3741]}
  - {id: 41, value: 11, position: [73.3077, 4.5127]}
  - {id: 42, value: 43, position: [95.7972, 9.7098]}
  - {id: 43, value: 31, position: [118.3733, 3.5456]}
  - {id: 44, value: 10, position: [32.1503, 5.3760]}
  - {id: 45, value: 48, position: [59.4156, 5.2958]}
  - {id: 46, value: 7, position: [44.2675, 4.5886]}
  - {id: 47, value: 26, position: [57.5543, 6.3583]}
  - {id: 48, value: 5, position: [61.3134, 7.6300]}
  - {id: 49, value: 23, position: [75.1414, 9.4927]}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
events:
- {round: 80, remove_rank: [0]}
