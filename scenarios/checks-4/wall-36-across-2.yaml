# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# the swarm above a wall, its min and max below it, the line below the wall
name: wall-36-across-2
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - id: 0
    value: 0.0
    position: [8, 30.0]
  - id: 1
    value: 35.0
    position: [77, 30.0]
  - id: 2
    value: 26.0
    position: [5, 48.0]
  - id: 3
    value: 11.0
    position: [80, 48.0]
  - id: 4
    value: 6.0
    position: [20.4, 68.82]
  - id: 5
    value: 8.0
    position: [63.55, 61.03]
  - id: 6
    value: 9.0
    position: [54.52, 65.52]
  - id: 7
    value: 17.0
    position: [67.94, 68.25]
  - id: 8
    value: 19.0
    position: [74.56, 59.55]
  - id: 9
    value: 23.0
    position: [17.1, 62.33]
  - id: 10
    value: 1.0
    position: [60.65, 67.57]
  - id: 11
    value: 13.0
    position: [70.08, 79.85]
  - id: 12
    value: 33.0
    position: [69.95, 57.38]
  - id: 13
    value: 7.0
    position: [48.35, 72.59]
  - id: 14
    value: 34.0
    position: [49.82, 54.46]
  - id: 15
    value: 22.0
    position: [58.3, 68.47]
  - id: 16
    value: 27.0
    position: [18.23, 56.07]
  - id: 17
    value: 29.0
    position: [44.09, 66.34]
  - id: 18
    value: 14.0
    position: [44.99, 79.38]
  - id: 19
    value: 20.0
    position: [73.61, 60.98]
  - id: 20
    value: 30.0
    position: [14.86, 60.88]
  - id: 21
    value: 4.0
    position: [54.9, 57.69]
  - id: 22
    value: 21.0
    position: [13.77, 57.42]
  - id: 23
    value: 5.0
    position: [25.36, 62.76]
  - id: 24
    value: 31.0
    position: [46.56, 77.66]
  - id: 25
    value: 3.0
    position: [32.7, 70.12]
  - id: 26
    value: 16.0
    position: [53.09, 60.63]
  - id: 27
    value: 28.0
    position: [74.79, 64.47]
  - id: 28
    value: 12.0
    position: [62.21, 63.2]
  - id: 29
    value: 25.0
    position: [60.63, 55.11]
  - id: 30
    value: 10.0
    position: [23.01, 69.97]
  - id: 31
    value: 32.0
    position: [24.16, 61.06]
  - id: 32
    value: 18.0
    position: [30.72, 75.14]
  - id: 33
    value: 2.0
    position: [17.65, 54.05]
  - id: 34
    value: 15.0
    position: [63.98, 77.34]
  - id: 35
    value: 24.0
    position: [53.99, 69.92]
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [10, 46]
  - [75, 46]
  - [75, 50]
  - [10, 50]
