# A disc obstacle between the swarm and its line: the min (id 0) and the max (id 1)
# sit below it at y = 25, so the final line is clear of it and every other robot
# has to go around the disc to reach its place.
name: obstacle-disc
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
    position: [15.0, 25.0]
  - id: 1
    value: 19.0
    position: [85.0, 25.0]
  - id: 2
    value: 6.0
    position: [25.0, 40.0]
  - id: 3
    value: 16.0
    position: [75.0, 40.0]
  - id: 4
    value: 15.0
    position: [50.59, 76.12]
  - id: 5
    value: 4.0
    position: [32.21, 76.05]
  - id: 6
    value: 17.0
    position: [40.59, 56.09]
  - id: 7
    value: 12.0
    position: [66.39, 55.55]
  - id: 8
    value: 14.0
    position: [52.48, 41.05]
  - id: 9
    value: 9.0
    position: [62.68, 60.45]
  - id: 10
    value: 3.0
    position: [41.49, 69.96]
  - id: 11
    value: 7.0
    position: [31.7, 55.32]
  - id: 12
    value: 1.0
    position: [35.17, 49.97]
  - id: 13
    value: 5.0
    position: [62.52, 50.66]
  - id: 14
    value: 18.0
    position: [73.08, 67.54]
  - id: 15
    value: 8.0
    position: [50.8, 44.4]
  - id: 16
    value: 10.0
    position: [56.17, 69.51]
  - id: 17
    value: 11.0
    position: [55.65, 74.86]
  - id: 18
    value: 13.0
    position: [26.98, 60.09]
  - id: 19
    value: 2.0
    position: [47.97, 42.37]
avoidance: {method: fgm}
obstacles:
- circle:
    center: [50, 55]
    radius: 8
