# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# the paper's U trap, 48 wide and 30 deep, robots inside, the line below its floor
name: u-trap-32-48x30
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - id: 0
    value: 0.0
    position: [18.0, 28.0]
  - id: 1
    value: 31.0
    position: [82.0, 28.0]
  - id: 2
    value: 4.0
    position: [22.0, 50.0]
  - id: 3
    value: 16.0
    position: [78.0, 50.0]
  - id: 4
    value: 19.0
    position: [46.03, 49.21]
  - id: 5
    value: 27.0
    position: [43.91, 68.1]
  - id: 6
    value: 25.0
    position: [65.38, 63.06]
  - id: 7
    value: 6.0
    position: [41.9, 57.87]
  - id: 8
    value: 3.0
    position: [60.32, 48.67]
  - id: 9
    value: 15.0
    position: [68.24, 55.29]
  - id: 10
    value: 2.0
    position: [37.96, 48.39]
  - id: 11
    value: 5.0
    position: [46.75, 47.37]
  - id: 12
    value: 17.0
    position: [51.49, 61.71]
  - id: 13
    value: 10.0
    position: [60.69, 50.34]
  - id: 14
    value: 14.0
    position: [53.97, 63.13]
  - id: 15
    value: 24.0
    position: [49.55, 67.81]
  - id: 16
    value: 22.0
    position: [44.75, 51.27]
  - id: 17
    value: 21.0
    position: [62.81, 47.58]
  - id: 18
    value: 11.0
    position: [65.59, 67.02]
  - id: 19
    value: 9.0
    position: [61.31, 45.61]
  - id: 20
    value: 29.0
    position: [40.81, 52.98]
  - id: 21
    value: 18.0
    position: [40.79, 48.12]
  - id: 22
    value: 13.0
    position: [55.95, 65.51]
  - id: 23
    value: 23.0
    position: [48.99, 45.58]
  - id: 24
    value: 8.0
    position: [56.59, 60.52]
  - id: 25
    value: 26.0
    position: [60.2, 66.06]
  - id: 26
    value: 20.0
    position: [36.78, 52.89]
  - id: 27
    value: 7.0
    position: [66.81, 49.54]
  - id: 28
    value: 30.0
    position: [45.74, 59.73]
  - id: 29
    value: 28.0
    position: [47.33, 50.65]
  - id: 30
    value: 1.0
    position: [31.51, 64.76]
  - id: 31
    value: 12.0
    position: [61.66, 54.79]
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [26.0, 40]
  - [74.0, 40]
  - [74.0, 44]
  - [26.0, 44]
- polygon:
  - [26.0, 44]
  - [30.0, 44]
  - [30.0, 70]
  - [26.0, 70]
- polygon:
  - [70.0, 44]
  - [74.0, 44]
  - [74.0, 70]
  - [70.0, 70]
