# A fifth set of checks, made on d73e8d9 and run once before any change (see the README).
# two staggered walls between the swarm above and its ends below
name: between-36-two-walls
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - id: 0
    value: 0.0
    position: [15, 15]
  - id: 1
    value: 35.0
    position: [85, 15]
  - id: 2
    value: 29.0
    position: [12, 36]
  - id: 3
    value: 11.0
    position: [12, 58]
  - id: 4
    value: 9.0
    position: [87, 36]
  - id: 5
    value: 3.0
    position: [85, 56]
  - id: 6
    value: 31.0
    position: [67.33, 82.62]
  - id: 7
    value: 30.0
    position: [48.5, 68.0]
  - id: 8
    value: 33.0
    position: [18.51, 70.73]
  - id: 9
    value: 16.0
    position: [41.55, 61.27]
  - id: 10
    value: 21.0
    position: [18.17, 87.98]
  - id: 11
    value: 18.0
    position: [57.4, 66.57]
  - id: 12
    value: 23.0
    position: [43.27, 87.28]
  - id: 13
    value: 15.0
    position: [73.35, 83.64]
  - id: 14
    value: 13.0
    position: [40.51, 73.8]
  - id: 15
    value: 12.0
    position: [58.98, 61.7]
  - id: 16
    value: 4.0
    position: [51.11, 67.6]
  - id: 17
    value: 7.0
    position: [72.18, 61.8]
  - id: 18
    value: 14.0
    position: [59.15, 84.36]
  - id: 19
    value: 5.0
    position: [29.78, 85.07]
  - id: 20
    value: 2.0
    position: [60.99, 60.03]
  - id: 21
    value: 26.0
    position: [47.72, 72.23]
  - id: 22
    value: 1.0
    position: [28.21, 69.1]
  - id: 23
    value: 27.0
    position: [67.4, 68.86]
  - id: 24
    value: 25.0
    position: [24.69, 79.56]
  - id: 25
    value: 17.0
    position: [44.16, 82.37]
  - id: 26
    value: 10.0
    position: [30.31, 68.95]
  - id: 27
    value: 20.0
    position: [66.99, 74.2]
  - id: 28
    value: 28.0
    position: [15.94, 86.13]
  - id: 29
    value: 19.0
    position: [20.58, 83.66]
  - id: 30
    value: 8.0
    position: [38.91, 86.63]
  - id: 31
    value: 6.0
    position: [40.96, 86.22]
  - id: 32
    value: 34.0
    position: [63.19, 78.88]
  - id: 33
    value: 32.0
    position: [59.47, 72.99]
  - id: 34
    value: 22.0
    position: [29.42, 77.95]
  - id: 35
    value: 24.0
    position: [21.96, 79.38]
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [25, 28]
  - [95, 28]
  - [95, 31]
  - [25, 31]
- polygon:
  - [5, 48]
  - [75, 48]
  - [75, 51]
  - [5, 51]
