# A fifth set of checks, made on d73e8d9 and run once before any change (see the README).
# the U trap, 28 robots, the max removed at round 150
name: u-trap-28-lostmax
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - id: 0
    value: 0.0
    position: [20, 26]
  - id: 1
    value: 27.0
    position: [80, 26]
  - id: 2
    value: 26.0
    position: [24, 48]
  - id: 3
    value: 22.0
    position: [76, 48]
  - id: 4
    value: 15.0
    position: [62.41, 58.27]
  - id: 5
    value: 21.0
    position: [63.33, 47.94]
  - id: 6
    value: 9.0
    position: [53.01, 55.04]
  - id: 7
    value: 20.0
    position: [58.45, 50.19]
  - id: 8
    value: 24.0
    position: [60.41, 59.05]
  - id: 9
    value: 17.0
    position: [48.05, 64.93]
  - id: 10
    value: 18.0
    position: [63.56, 54.87]
  - id: 11
    value: 14.0
    position: [63.13, 68.3]
  - id: 12
    value: 2.0
    position: [40.98, 60.61]
  - id: 13
    value: 6.0
    position: [55.74, 68.63]
  - id: 14
    value: 10.0
    position: [54.64, 49.2]
  - id: 15
    value: 19.0
    position: [49.94, 57.85]
  - id: 16
    value: 16.0
    position: [50.01, 69.01]
  - id: 17
    value: 4.0
    position: [45.8, 51.37]
  - id: 18
    value: 13.0
    position: [50.62, 61.39]
  - id: 19
    value: 12.0
    position: [62.29, 59.97]
  - id: 20
    value: 8.0
    position: [43.5, 68.31]
  - id: 21
    value: 5.0
    position: [49.33, 51.21]
  - id: 22
    value: 1.0
    position: [55.39, 64.5]
  - id: 23
    value: 7.0
    position: [41.34, 57.04]
  - id: 24
    value: 11.0
    position: [60.76, 55.18]
  - id: 25
    value: 3.0
    position: [56.71, 47.01]
  - id: 26
    value: 25.0
    position: [58.97, 52.62]
  - id: 27
    value: 23.0
    position: [46.53, 54.35]
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [31, 38]
  - [69, 38]
  - [69, 42]
  - [31, 42]
- polygon:
  - [31, 42]
  - [35, 42]
  - [35, 74]
  - [31, 74]
- polygon:
  - [65, 42]
  - [69, 42]
  - [69, 74]
  - [65, 74]
events:
- round: 150
  remove_rank: [27]
