# A fifth set of checks, made on d73e8d9 and run once before any change (see the README).
# the paper's U trap 44 wide and 30 deep with 32 robots inside, the line below its floor
name: u-trap-36-wide
seed: 0
world:
  size: [110, 100]
robots:
  list:
  - id: 0
    value: 0.0
    position: [22, 24]
  - id: 1
    value: 35.0
    position: [88, 24]
  - id: 2
    value: 5.0
    position: [24, 44]
  - id: 3
    value: 22.0
    position: [86, 44]
  - id: 4
    value: 21.0
    position: [38.43, 51.39]
  - id: 5
    value: 30.0
    position: [67.05, 60.72]
  - id: 6
    value: 28.0
    position: [38.77, 56.69]
  - id: 7
    value: 23.0
    position: [54.16, 49.31]
  - id: 8
    value: 12.0
    position: [64.38, 48.07]
  - id: 9
    value: 8.0
    position: [50.65, 58.95]
  - id: 10
    value: 16.0
    position: [52.23, 60.84]
  - id: 11
    value: 3.0
    position: [64.51, 70.82]
  - id: 12
    value: 17.0
    position: [46.37, 62.51]
  - id: 13
    value: 1.0
    position: [62.85, 52.9]
  - id: 14
    value: 4.0
    position: [46.94, 53.48]
  - id: 15
    value: 11.0
    position: [70.67, 60.8]
  - id: 16
    value: 7.0
    position: [53.85, 65.88]
  - id: 17
    value: 6.0
    position: [49.97, 47.45]
  - id: 18
    value: 27.0
    position: [61.42, 70.15]
  - id: 19
    value: 14.0
    position: [43.29, 62.01]
  - id: 20
    value: 25.0
    position: [46.93, 65.03]
  - id: 21
    value: 9.0
    position: [63.89, 50.91]
  - id: 22
    value: 31.0
    position: [68.2, 62.76]
  - id: 23
    value: 34.0
    position: [62.31, 67.14]
  - id: 24
    value: 26.0
    position: [52.14, 65.49]
  - id: 25
    value: 2.0
    position: [70.14, 47.76]
  - id: 26
    value: 29.0
    position: [68.99, 55.64]
  - id: 27
    value: 13.0
    position: [69.85, 52.44]
  - id: 28
    value: 19.0
    position: [57.47, 55.79]
  - id: 29
    value: 24.0
    position: [59.52, 50.31]
  - id: 30
    value: 10.0
    position: [42.21, 65.17]
  - id: 31
    value: 18.0
    position: [65.09, 60.31]
  - id: 32
    value: 15.0
    position: [71.84, 50.56]
  - id: 33
    value: 33.0
    position: [69.04, 49.56]
  - id: 34
    value: 32.0
    position: [59.28, 71.21]
  - id: 35
    value: 20.0
    position: [66.48, 66.33]
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [32, 38]
  - [78, 38]
  - [78, 42]
  - [32, 42]
- polygon:
  - [32, 42]
  - [36, 42]
  - [36, 76]
  - [32, 76]
- polygon:
  - [74, 42]
  - [78, 42]
  - [78, 76]
  - [74, 76]
