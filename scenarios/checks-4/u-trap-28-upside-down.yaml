# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# the U trap turned over: opening down, robots inside, the line above its floor
name: u-trap-28-upside-down
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - id: 0
    value: 0.0
    position: [24.0, 72.0]
  - id: 1
    value: 27.0
    position: [76.0, 72.0]
  - id: 2
    value: 5.0
    position: [27.0, 50.0]
  - id: 3
    value: 22.0
    position: [73.0, 50.0]
  - id: 4
    value: 25.0
    position: [50.52, 54.88]
  - id: 5
    value: 1.0
    position: [54.8, 47.77]
  - id: 6
    value: 15.0
    position: [43.11, 36.4]
  - id: 7
    value: 3.0
    position: [48.32, 47.81]
  - id: 8
    value: 20.0
    position: [47.91, 30.42]
  - id: 9
    value: 4.0
    position: [43.35, 42.76]
  - id: 10
    value: 23.0
    position: [52.13, 38.08]
  - id: 11
    value: 9.0
    position: [51.25, 39.65]
  - id: 12
    value: 7.0
    position: [62.36, 31.99]
  - id: 13
    value: 2.0
    position: [49.04, 46.04]
  - id: 14
    value: 10.0
    position: [39.6, 38.08]
  - id: 15
    value: 17.0
    position: [58.18, 32.86]
  - id: 16
    value: 19.0
    position: [43.44, 51.83]
  - id: 17
    value: 11.0
    position: [50.8, 43.23]
  - id: 18
    value: 12.0
    position: [46.18, 31.33]
  - id: 19
    value: 21.0
    position: [48.37, 42.04]
  - id: 20
    value: 18.0
    position: [43.42, 53.47]
  - id: 21
    value: 16.0
    position: [59.75, 30.49]
  - id: 22
    value: 8.0
    position: [52.07, 54.28]
  - id: 23
    value: 14.0
    position: [60.87, 43.16]
  - id: 24
    value: 6.0
    position: [50.84, 36.49]
  - id: 25
    value: 13.0
    position: [38.11, 41.58]
  - id: 26
    value: 26.0
    position: [41.14, 35.72]
  - id: 27
    value: 24.0
    position: [41.79, 54.72]
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [32, 60]
  - [68, 60]
  - [68, 56]
  - [32, 56]
- polygon:
  - [32, 56]
  - [36, 56]
  - [36, 30]
  - [32, 30]
- polygon:
  - [64, 56]
  - [68, 56]
  - [68, 30]
  - [64, 30]
