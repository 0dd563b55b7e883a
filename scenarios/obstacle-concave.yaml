# A U-shaped obstacle (three convex pieces) opening upward, as in the paper's Fig. 14.
# Most robots start deep inside the U; the min (id 0) and the max (id 1) are beyond its
# opening at y = 88, so the final line is clear of the U and the robots must file out
# of the opening past its arms. Two robots outside keep the radio graph connected.
name: obstacle-concave
seed: 0
world:
  size: [100, 100]
robots:
  radius: 0.5
  speed: 1.0
  comm_range: 25.0
  sense_range: 5.0
  list:
  - id: 0
    value: 0.0
    position: [12.0, 88.0]
  - id: 1
    value: 18.0
    position: [88.0, 88.0]
  - id: 2
    value: 3.0
    position: [20.0, 70.0]
  - id: 3
    value: 9.0
    position: [80.0, 70.0]
  - id: 4
    value: 12.0
    position: [43.33, 55.16]
  - id: 5
    value: 4.0
    position: [58.8, 50.21]
  - id: 6
    value: 14.0
    position: [52.8, 65.49]
  - id: 7
    value: 1.0
    position: [41.26, 49.32]
  - id: 8
    value: 17.0
    position: [43.7, 63.78]
  - id: 9
    value: 16.0
    position: [51.74, 51.6]
  - id: 10
    value: 7.0
    position: [48.11, 64.06]
  - id: 11
    value: 8.0
    position: [63.09, 64.39]
  - id: 12
    value: 15.0
    position: [46.97, 52.49]
  - id: 13
    value: 10.0
    position: [45.69, 60.27]
  - id: 14
    value: 2.0
    position: [60.95, 66.61]
  - id: 15
    value: 11.0
    position: [44.91, 70.18]
  - id: 16
    value: 5.0
    position: [39.0, 50.51]
  - id: 17
    value: 13.0
    position: [41.65, 69.23]
  - id: 18
    value: 6.0
    position: [55.03, 68.38]
avoidance: {method: fgm}
obstacles:
- polygon:
  - [30, 42]
  - [70, 42]
  - [70, 45]
  - [30, 45]
- polygon:
  - [30, 45]
  - [33, 45]
  - [33, 75]
  - [30, 75]
- polygon:
  - [67, 45]
  - [70, 45]
  - [70, 75]
  - [67, 75]
