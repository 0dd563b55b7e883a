# The paper's Fig. 14 with the robot inside the U next to the min in key order. The min
# never moves, so that robot can never be more than one link from it, and the way out
# over an arm is longer: no rope of path robots can lead it out. It must leave the path,
# go round on its own while hanging from another robot, and rejoin beside the min.
# Same layout as obstacle-u-trap-one.yaml, with the values of ids 4 and 8 swapped.
name: obstacle-u-trap-next-to-min
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - {id: 0, value: 0.0, position: [22.0, 28.0]}
  - {id: 1, value: 19.0, position: [78.0, 28.0]}
  - {id: 2, value: 14.0, position: [24.0, 50.0]}
  - {id: 3, value: 4.0, position: [76.0, 50.0]}
  - {id: 4, value: 1.0, position: [58.74, 49.56]}
  - {id: 5, value: 8.0, position: [23.56, 21.23]}
  - {id: 6, value: 6.0, position: [45.21, 32.58]}
  - {id: 7, value: 12.0, position: [20.57, 24.44]}
  - {id: 8, value: 10.0, position: [53.52, 14.07]}
  - {id: 9, value: 9.0, position: [37.87, 15.24]}
  - {id: 10, value: 3.0, position: [54.06, 35.63]}
  - {id: 11, value: 7.0, position: [63.46, 33.7]}
  - {id: 12, value: 5.0, position: [52.66, 22.73]}
  - {id: 13, value: 11.0, position: [56.27, 30.9]}
  - {id: 14, value: 2.0, position: [79.3, 34.52]}
  - {id: 15, value: 16.0, position: [51.18, 18.79]}
  - {id: 16, value: 17.0, position: [37.94, 33.22]}
  - {id: 17, value: 13.0, position: [31.07, 18.23]}
  - {id: 18, value: 15.0, position: [34.1, 29.14]}
  - {id: 19, value: 18.0, position: [51.0, 32.95]}
avoidance: {method: fgm}
obstacles:
- polygon: [[30, 40], [70, 40], [70, 44], [30, 44]]
- polygon: [[30, 44], [34, 44], [34, 72], [30, 72]]
- polygon: [[66, 44], [70, 44], [70, 72], [66, 72]]
