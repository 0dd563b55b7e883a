# A fifth set of checks, made on d73e8d9 and run once before any change (see the README).
# min and max below a wall 50 long, the swarm above it, two relays beside its ends
name: between-30-wall
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - id: 0
    value: 0.0
    position: [18, 22]
  - id: 1
    value: 29.0
    position: [82, 22]
  - id: 2
    value: 2.0
    position: [20, 45]
  - id: 3
    value: 3.0
    position: [80, 45]
  - id: 4
    value: 6.0
    position: [66.57, 65.21]
  - id: 5
    value: 19.0
    position: [40.06, 52.2]
  - id: 6
    value: 13.0
    position: [56.41, 72.16]
  - id: 7
    value: 17.0
    position: [64.77, 59.89]
  - id: 8
    value: 12.0
    position: [37.47, 69.9]
  - id: 9
    value: 14.0
    position: [63.42, 78.98]
  - id: 10
    value: 5.0
    position: [34.62, 65.5]
  - id: 11
    value: 25.0
    position: [53.94, 52.69]
  - id: 12
    value: 1.0
    position: [57.63, 77.73]
  - id: 13
    value: 24.0
    position: [64.38, 76.79]
  - id: 14
    value: 4.0
    position: [57.06, 58.88]
  - id: 15
    value: 8.0
    position: [61.81, 57.93]
  - id: 16
    value: 21.0
    position: [64.58, 53.76]
  - id: 17
    value: 20.0
    position: [64.32, 56.61]
  - id: 18
    value: 16.0
    position: [44.51, 60.87]
  - id: 19
    value: 18.0
    position: [58.42, 57.0]
  - id: 20
    value: 10.0
    position: [45.44, 52.16]
  - id: 21
    value: 23.0
    position: [39.55, 63.79]
  - id: 22
    value: 11.0
    position: [32.66, 69.73]
  - id: 23
    value: 7.0
    position: [44.74, 72.31]
  - id: 24
    value: 28.0
    position: [56.77, 64.07]
  - id: 25
    value: 15.0
    position: [66.16, 69.7]
  - id: 26
    value: 22.0
    position: [63.65, 61.57]
  - id: 27
    value: 26.0
    position: [51.92, 57.5]
  - id: 28
    value: 9.0
    position: [71.83, 58.81]
  - id: 29
    value: 27.0
    position: [39.3, 54.05]
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [25, 38]
  - [75, 38]
  - [75, 41]
  - [25, 41]
