# A disc centred between the swarm and its line: the min (id 0) and the max (id 1) sit
# below it at y = 28, the other robots above it, so the straight line runs beneath the
# disc and most robots must go round it, on either side (a midpoint path wraps round it
# like a string on a peg).
name: obstacle-peg
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - {id: 0, value: 0.0, position: [14.0, 28.0]}
  - {id: 1, value: 25.0, position: [86.0, 28.0]}
  - {id: 2, value: 23.0, position: [18.00, 50.00]}
  - {id: 3, value: 20.0, position: [82.00, 50.00]}
  - {id: 4, value: 17.0, position: [26.23, 66.98]}
  - {id: 5, value: 9.0, position: [56.50, 54.75]}
  - {id: 6, value: 5.0, position: [27.47, 78.13]}
  - {id: 7, value: 11.0, position: [22.51, 57.37]}
  - {id: 8, value: 21.0, position: [78.69, 70.17]}
  - {id: 9, value: 7.0, position: [41.62, 67.30]}
  - {id: 10, value: 15.0, position: [60.42, 61.16]}
  - {id: 11, value: 1.0, position: [26.83, 74.49]}
  - {id: 12, value: 13.0, position: [60.90, 67.32]}
  - {id: 13, value: 19.0, position: [70.27, 68.28]}
  - {id: 14, value: 16.0, position: [80.78, 59.32]}
  - {id: 15, value: 2.0, position: [53.44, 66.57]}
  - {id: 16, value: 6.0, position: [33.06, 74.86]}
  - {id: 17, value: 10.0, position: [73.51, 57.35]}
  - {id: 18, value: 4.0, position: [47.89, 61.21]}
  - {id: 19, value: 12.0, position: [23.32, 77.29]}
  - {id: 20, value: 14.0, position: [45.52, 57.84]}
  - {id: 21, value: 24.0, position: [75.69, 59.65]}
  - {id: 22, value: 8.0, position: [20.12, 59.22]}
  - {id: 23, value: 22.0, position: [75.99, 72.13]}
  - {id: 24, value: 3.0, position: [39.72, 54.44]}
  - {id: 25, value: 18.0, position: [47.42, 71.97]}
avoidance: {method: fgm}
obstacles:
- circle: {center: [50, 44], radius: 9}
