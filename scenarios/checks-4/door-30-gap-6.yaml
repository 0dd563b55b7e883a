# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# a wall across the world with a door 6 wide, the swarm above it, min and max below
name: door-30-gap-6
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - id: 0
    value: 0.0
    position: [20.0, 35.0]
  - id: 1
    value: 29.0
    position: [80.0, 35.0]
  - id: 2
    value: 1.0
    position: [50.0, 42.0]
  - id: 3
    value: 9.0
    position: [50.0, 58.0]
  - id: 4
    value: 27.0
    position: [35.0, 39.0]
  - id: 5
    value: 19.0
    position: [65.0, 39.0]
  - id: 6
    value: 5.0
    position: [61.75, 70.27]
  - id: 7
    value: 22.0
    position: [12.39, 59.09]
  - id: 8
    value: 24.0
    position: [55.88, 67.68]
  - id: 9
    value: 17.0
    position: [52.15, 63.61]
  - id: 10
    value: 7.0
    position: [14.86, 63.51]
  - id: 11
    value: 3.0
    position: [38.6, 60.56]
  - id: 12
    value: 8.0
    position: [13.53, 75.9]
  - id: 13
    value: 6.0
    position: [52.14, 57.61]
  - id: 14
    value: 14.0
    position: [21.3, 65.28]
  - id: 15
    value: 15.0
    position: [50.12, 73.06]
  - id: 16
    value: 13.0
    position: [13.29, 61.25]
  - id: 17
    value: 26.0
    position: [77.98, 76.15]
  - id: 18
    value: 25.0
    position: [54.93, 61.14]
  - id: 19
    value: 20.0
    position: [68.9, 55.79]
  - id: 20
    value: 21.0
    position: [62.02, 59.15]
  - id: 21
    value: 2.0
    position: [46.5, 70.55]
  - id: 22
    value: 12.0
    position: [79.68, 72.57]
  - id: 23
    value: 10.0
    position: [69.32, 71.79]
  - id: 24
    value: 18.0
    position: [45.47, 61.45]
  - id: 25
    value: 23.0
    position: [77.87, 68.86]
  - id: 26
    value: 11.0
    position: [61.23, 60.53]
  - id: 27
    value: 4.0
    position: [88.25, 73.9]
  - id: 28
    value: 28.0
    position: [48.79, 56.98]
  - id: 29
    value: 16.0
    position: [89.45, 60.04]
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [5, 48]
  - [47.0, 48]
  - [47.0, 52]
  - [5, 52]
- polygon:
  - [53.0, 48]
  - [95, 48]
  - [95, 52]
  - [53.0, 52]
