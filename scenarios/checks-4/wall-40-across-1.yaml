# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# the swarm above a wall, its min and max below it, the line below the wall
name: wall-40-across-1
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - id: 0
    value: 0.0
    position: [23, 30.0]
  - id: 1
    value: 39.0
    position: [92, 30.0]
  - id: 2
    value: 2.0
    position: [20, 48.0]
  - id: 3
    value: 11.0
    position: [95, 48.0]
  - id: 4
    value: 19.0
    position: [86.33, 62.7]
  - id: 5
    value: 13.0
    position: [76.01, 68.96]
  - id: 6
    value: 25.0
    position: [44.13, 77.91]
  - id: 7
    value: 12.0
    position: [81.51, 62.83]
  - id: 8
    value: 8.0
    position: [88.26, 59.06]
  - id: 9
    value: 21.0
    position: [77.36, 71.38]
  - id: 10
    value: 35.0
    position: [55.62, 53.83]
  - id: 11
    value: 34.0
    position: [83.16, 68.49]
  - id: 12
    value: 29.0
    position: [50.37, 62.58]
  - id: 13
    value: 30.0
    position: [67.38, 62.37]
  - id: 14
    value: 32.0
    position: [57.99, 63.02]
  - id: 15
    value: 33.0
    position: [28.59, 59.76]
  - id: 16
    value: 4.0
    position: [79.66, 75.09]
  - id: 17
    value: 16.0
    position: [68.38, 65.71]
  - id: 18
    value: 28.0
    position: [88.04, 75.69]
  - id: 19
    value: 20.0
    position: [40.93, 68.32]
  - id: 20
    value: 24.0
    position: [87.14, 74.21]
  - id: 21
    value: 17.0
    position: [49.01, 65.69]
  - id: 22
    value: 23.0
    position: [58.66, 77.35]
  - id: 23
    value: 9.0
    position: [71.43, 63.75]
  - id: 24
    value: 26.0
    position: [55.03, 55.49]
  - id: 25
    value: 6.0
    position: [56.98, 59.18]
  - id: 26
    value: 27.0
    position: [31.05, 55.46]
  - id: 27
    value: 22.0
    position: [39.03, 71.88]
  - id: 28
    value: 10.0
    position: [36.65, 68.35]
  - id: 29
    value: 37.0
    position: [64.17, 79.09]
  - id: 30
    value: 18.0
    position: [54.78, 73.91]
  - id: 31
    value: 1.0
    position: [27.27, 70.4]
  - id: 32
    value: 38.0
    position: [88.72, 54.28]
  - id: 33
    value: 5.0
    position: [84.0, 57.21]
  - id: 34
    value: 15.0
    position: [68.89, 53.68]
  - id: 35
    value: 7.0
    position: [29.0, 56.64]
  - id: 36
    value: 3.0
    position: [83.59, 74.14]
  - id: 37
    value: 31.0
    position: [68.02, 70.54]
  - id: 38
    value: 36.0
    position: [44.09, 67.26]
  - id: 39
    value: 14.0
    position: [56.32, 78.68]
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [25, 46]
  - [90, 46]
  - [90, 50]
  - [25, 50]
