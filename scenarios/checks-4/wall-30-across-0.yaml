# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# the swarm above a wall, its min and max below it, the line below the wall
name: wall-30-across-0
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - id: 0
    value: 0.0
    position: [16, 30.0]
  - id: 1
    value: 29.0
    position: [84, 30.0]
  - id: 2
    value: 12.0
    position: [13, 48.0]
  - id: 3
    value: 20.0
    position: [87, 48.0]
  - id: 4
    value: 3.0
    position: [71.44, 69.11]
  - id: 5
    value: 10.0
    position: [36.49, 54.16]
  - id: 6
    value: 7.0
    position: [80.31, 69.1]
  - id: 7
    value: 4.0
    position: [68.58, 77.58]
  - id: 8
    value: 14.0
    position: [62.04, 58.13]
  - id: 9
    value: 15.0
    position: [80.81, 60.69]
  - id: 10
    value: 24.0
    position: [58.27, 68.69]
  - id: 11
    value: 9.0
    position: [56.39, 67.45]
  - id: 12
    value: 5.0
    position: [81.73, 66.55]
  - id: 13
    value: 1.0
    position: [67.35, 66.34]
  - id: 14
    value: 23.0
    position: [81.85, 79.42]
  - id: 15
    value: 6.0
    position: [43.19, 61.69]
  - id: 16
    value: 19.0
    position: [73.18, 74.58]
  - id: 17
    value: 28.0
    position: [62.25, 64.03]
  - id: 18
    value: 27.0
    position: [42.94, 56.55]
  - id: 19
    value: 21.0
    position: [58.03, 55.22]
  - id: 20
    value: 11.0
    position: [35.57, 70.72]
  - id: 21
    value: 22.0
    position: [18.94, 75.53]
  - id: 22
    value: 13.0
    position: [22.63, 67.15]
  - id: 23
    value: 16.0
    position: [52.98, 59.14]
  - id: 24
    value: 18.0
    position: [79.18, 62.21]
  - id: 25
    value: 2.0
    position: [50.3, 76.42]
  - id: 26
    value: 26.0
    position: [60.04, 63.39]
  - id: 27
    value: 25.0
    position: [24.16, 78.81]
  - id: 28
    value: 17.0
    position: [55.73, 68.72]
  - id: 29
    value: 8.0
    position: [56.22, 57.02]
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [18, 46]
  - [82, 46]
  - [82, 50]
  - [18, 50]
