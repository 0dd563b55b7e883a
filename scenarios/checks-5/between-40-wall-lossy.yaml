# A fifth set of checks, made on d73e8d9 and run once before any change (see the README).
# a wall 60 long off-centre between the swarm and its ends, 15% of messages lost
name: between-40-wall-lossy
seed: 0
world:
  size: [110, 100]
robots:
  list:
  - id: 0
    value: 0.0
    position: [15, 20]
  - id: 1
    value: 39.0
    position: [95, 20]
  - id: 2
    value: 11.0
    position: [14, 40]
  - id: 3
    value: 20.0
    position: [94, 40]
  - id: 4
    value: 14.0
    position: [38.48, 60.45]
  - id: 5
    value: 28.0
    position: [73.3, 53.22]
  - id: 6
    value: 15.0
    position: [59.81, 75.5]
  - id: 7
    value: 6.0
    position: [33.84, 51.93]
  - id: 8
    value: 17.0
    position: [39.32, 73.01]
  - id: 9
    value: 5.0
    position: [57.42, 55.25]
  - id: 10
    value: 32.0
    position: [49.26, 73.43]
  - id: 11
    value: 12.0
    position: [82.95, 73.91]
  - id: 12
    value: 10.0
    position: [46.67, 56.55]
  - id: 13
    value: 9.0
    position: [43.8, 67.89]
  - id: 14
    value: 13.0
    position: [78.15, 77.14]
  - id: 15
    value: 30.0
    position: [42.04, 82.35]
  - id: 16
    value: 33.0
    position: [51.67, 74.28]
  - id: 17
    value: 19.0
    position: [28.75, 53.66]
  - id: 18
    value: 1.0
    position: [34.72, 80.96]
  - id: 19
    value: 7.0
    position: [64.83, 79.72]
  - id: 20
    value: 16.0
    position: [62.6, 64.23]
  - id: 21
    value: 24.0
    position: [54.54, 70.77]
  - id: 22
    value: 3.0
    position: [76.31, 65.34]
  - id: 23
    value: 27.0
    position: [78.21, 71.48]
  - id: 24
    value: 22.0
    position: [74.25, 67.43]
  - id: 25
    value: 25.0
    position: [65.63, 61.87]
  - id: 26
    value: 2.0
    position: [54.94, 57.57]
  - id: 27
    value: 8.0
    position: [28.34, 51.35]
  - id: 28
    value: 23.0
    position: [66.22, 65.98]
  - id: 29
    value: 35.0
    position: [78.56, 79.23]
  - id: 30
    value: 36.0
    position: [46.26, 84.08]
  - id: 31
    value: 37.0
    position: [32.82, 56.34]
  - id: 32
    value: 18.0
    position: [60.04, 53.94]
  - id: 33
    value: 4.0
    position: [23.25, 79.15]
  - id: 34
    value: 26.0
    position: [28.26, 65.77]
  - id: 35
    value: 38.0
    position: [52.78, 71.71]
  - id: 36
    value: 21.0
    position: [53.75, 82.81]
  - id: 37
    value: 34.0
    position: [69.27, 70.11]
  - id: 38
    value: 31.0
    position: [60.89, 67.73]
  - id: 39
    value: 29.0
    position: [82.78, 57.93]
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [20, 34]
  - [86, 34]
  - [86, 37]
  - [20, 37]
bus: {drop: 0.15}
