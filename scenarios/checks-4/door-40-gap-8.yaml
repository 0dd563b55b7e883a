# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# a wall across the world with a door 8 wide, the swarm above it, min and max below
name: door-40-gap-8
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - id: 0
    value: 0.0
    position: [20.0, 35.0]
  - id: 1
    value: 39.0
    position: [80.0, 35.0]
  - id: 2
    value: 38.0
    position: [50.0, 42.0]
  - id: 3
    value: 12.0
    position: [50.0, 58.0]
  - id: 4
    value: 14.0
    position: [35.0, 39.0]
  - id: 5
    value: 6.0
    position: [65.0, 39.0]
  - id: 6
    value: 11.0
    position: [89.26, 67.34]
  - id: 7
    value: 19.0
    position: [49.07, 68.62]
  - id: 8
    value: 9.0
    position: [64.73, 66.95]
  - id: 9
    value: 37.0
    position: [22.11, 67.48]
  - id: 10
    value: 24.0
    position: [81.11, 77.03]
  - id: 11
    value: 2.0
    position: [50.51, 67.86]
  - id: 12
    value: 20.0
    position: [22.39, 55.06]
  - id: 13
    value: 36.0
    position: [72.67, 60.85]
  - id: 14
    value: 7.0
    position: [17.22, 59.88]
  - id: 15
    value: 33.0
    position: [28.62, 64.85]
  - id: 16
    value: 13.0
    position: [74.37, 56.27]
  - id: 17
    value: 26.0
    position: [25.03, 66.65]
  - id: 18
    value: 31.0
    position: [35.83, 68.16]
  - id: 19
    value: 4.0
    position: [83.88, 72.83]
  - id: 20
    value: 21.0
    position: [52.17, 55.08]
  - id: 21
    value: 17.0
    position: [58.72, 55.6]
  - id: 22
    value: 25.0
    position: [28.54, 68.15]
  - id: 23
    value: 34.0
    position: [49.05, 63.47]
  - id: 24
    value: 30.0
    position: [69.87, 59.72]
  - id: 25
    value: 29.0
    position: [53.71, 59.02]
  - id: 26
    value: 16.0
    position: [46.67, 71.84]
  - id: 27
    value: 35.0
    position: [40.24, 68.95]
  - id: 28
    value: 1.0
    position: [73.5, 65.68]
  - id: 29
    value: 3.0
    position: [12.45, 61.35]
  - id: 30
    value: 5.0
    position: [59.71, 60.0]
  - id: 31
    value: 28.0
    position: [57.72, 60.6]
  - id: 32
    value: 32.0
    position: [40.72, 55.94]
  - id: 33
    value: 8.0
    position: [86.58, 56.09]
  - id: 34
    value: 18.0
    position: [83.53, 60.23]
  - id: 35
    value: 15.0
    position: [39.97, 59.81]
  - id: 36
    value: 22.0
    position: [52.36, 77.36]
  - id: 37
    value: 23.0
    position: [39.16, 61.23]
  - id: 38
    value: 10.0
    position: [13.92, 65.4]
  - id: 39
    value: 27.0
    position: [70.45, 65.01]
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [5, 48]
  - [46.0, 48]
  - [46.0, 52]
  - [5, 52]
- polygon:
  - [54.0, 48]
  - [95, 48]
  - [95, 52]
  - [54.0, 52]
