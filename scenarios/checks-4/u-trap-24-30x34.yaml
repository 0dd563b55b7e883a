# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# the paper's U trap, 30 wide and 34 deep, robots inside, the line below its floor
name: u-trap-24-30x34
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - id: 0
    value: 0.0
    position: [27.0, 28.0]
  - id: 1
    value: 23.0
    position: [73.0, 28.0]
  - id: 2
    value: 1.0
    position: [31.0, 50.0]
  - id: 3
    value: 16.0
    position: [69.0, 50.0]
  - id: 4
    value: 14.0
    position: [55.71, 65.18]
  - id: 5
    value: 21.0
    position: [43.21, 51.38]
  - id: 6
    value: 6.0
    position: [57.81, 73.68]
  - id: 7
    value: 3.0
    position: [41.46, 72.88]
  - id: 8
    value: 7.0
    position: [45.84, 48.05]
  - id: 9
    value: 15.0
    position: [49.13, 53.45]
  - id: 10
    value: 12.0
    position: [45.08, 63.34]
  - id: 11
    value: 11.0
    position: [59.23, 64.81]
  - id: 12
    value: 18.0
    position: [49.03, 63.51]
  - id: 13
    value: 22.0
    position: [47.13, 50.76]
  - id: 14
    value: 19.0
    position: [52.02, 63.9]
  - id: 15
    value: 17.0
    position: [55.29, 45.32]
  - id: 16
    value: 20.0
    position: [47.74, 72.19]
  - id: 17
    value: 4.0
    position: [53.4, 64.02]
  - id: 18
    value: 9.0
    position: [55.78, 46.82]
  - id: 19
    value: 13.0
    position: [58.23, 70.39]
  - id: 20
    value: 10.0
    position: [58.57, 49.99]
  - id: 21
    value: 2.0
    position: [40.98, 59.94]
  - id: 22
    value: 5.0
    position: [46.8, 54.84]
  - id: 23
    value: 8.0
    position: [56.98, 61.35]
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [35.0, 40]
  - [65.0, 40]
  - [65.0, 44]
  - [35.0, 44]
- polygon:
  - [35.0, 44]
  - [39.0, 44]
  - [39.0, 74]
  - [35.0, 74]
- polygon:
  - [61.0, 44]
  - [65.0, 44]
  - [65.0, 74]
  - [61.0, 74]
