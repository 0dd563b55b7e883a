# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# the paper's U trap, 34 wide and 26 deep, robots inside, the line below its floor
name: u-trap-26-34x26
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - id: 0
    value: 0.0
    position: [25.0, 28.0]
  - id: 1
    value: 25.0
    position: [75.0, 28.0]
  - id: 2
    value: 23.0
    position: [29.0, 50.0]
  - id: 3
    value: 2.0
    position: [71.0, 50.0]
  - id: 4
    value: 18.0
    position: [54.43, 56.32]
  - id: 5
    value: 9.0
    position: [46.87, 49.54]
  - id: 6
    value: 19.0
    position: [56.59, 62.29]
  - id: 7
    value: 22.0
    position: [49.42, 59.29]
  - id: 8
    value: 21.0
    position: [50.4, 56.23]
  - id: 9
    value: 3.0
    position: [44.79, 54.05]
  - id: 10
    value: 8.0
    position: [60.56, 64.39]
  - id: 11
    value: 7.0
    position: [46.34, 53.17]
  - id: 12
    value: 13.0
    position: [50.47, 46.29]
  - id: 13
    value: 15.0
    position: [57.7, 58.15]
  - id: 14
    value: 10.0
    position: [59.84, 46.22]
  - id: 15
    value: 1.0
    position: [49.91, 51.14]
  - id: 16
    value: 14.0
    position: [46.66, 64.32]
  - id: 17
    value: 20.0
    position: [57.82, 65.8]
  - id: 18
    value: 6.0
    position: [61.29, 47.07]
  - id: 19
    value: 5.0
    position: [59.03, 49.93]
  - id: 20
    value: 16.0
    position: [48.6, 46.7]
  - id: 21
    value: 12.0
    position: [61.75, 45.57]
  - id: 22
    value: 4.0
    position: [50.96, 59.19]
  - id: 23
    value: 11.0
    position: [40.45, 57.24]
  - id: 24
    value: 24.0
    position: [46.98, 51.95]
  - id: 25
    value: 17.0
    position: [41.6, 48.05]
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [33.0, 40]
  - [67.0, 40]
  - [67.0, 44]
  - [33.0, 44]
- polygon:
  - [33.0, 44]
  - [37.0, 44]
  - [37.0, 66]
  - [33.0, 66]
- polygon:
  - [63.0, 44]
  - [67.0, 44]
  - [67.0, 66]
  - [63.0, 66]
