# The paper's Fig. 14 trap: a U that opens away from the line, robots inside it, and the
# line beyond its closed side. The min (id 0) and the max (id 1) sit below the U at
# y = 28, two robots beside its arms keep the radio graph connected, and every other
# robot starts inside it: it must climb out of the opening, round an arm and down to
# the line. The U is three convex pieces.
name: obstacle-u-trap
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - {id: 0, value: 0.0, position: [22.0, 28.0]}
  - {id: 1, value: 19.0, position: [78.0, 28.0]}
  - {id: 2, value: 1.0, position: [24.0, 50.0]}
  - {id: 3, value: 15.0, position: [76.0, 50.0]}
  - {id: 4, value: 17.0, position: [38.61, 59.57]}
  - {id: 5, value: 6.0, position: [60.29, 47.57]}
  - {id: 6, value: 2.0, position: [57.93, 50.99]}
  - {id: 7, value: 12.0, position: [39.42, 47.38]}
  - {id: 8, value: 18.0, position: [44.62, 62.27]}
  - {id: 9, value: 13.0, position: [49.82, 64.91]}
  - {id: 10, value: 16.0, position: [42.65, 53.62]}
  - {id: 11, value: 4.0, position: [43.71, 67.54]}
  - {id: 12, value: 9.0, position: [61.47, 54.15]}
  - {id: 13, value: 3.0, position: [48.34, 53.60]}
  - {id: 14, value: 14.0, position: [56.41, 47.84]}
  - {id: 15, value: 5.0, position: [38.75, 55.48]}
  - {id: 16, value: 10.0, position: [43.37, 64.75]}
  - {id: 17, value: 8.0, position: [56.29, 58.46]}
  - {id: 18, value: 7.0, position: [54.20, 61.54]}
  - {id: 19, value: 11.0, position: [57.31, 66.48]}
avoidance: {method: fgm}
obstacles:
- polygon: [[30, 40], [70, 40], [70, 44], [30, 44]]
- polygon: [[30, 44], [34, 44], [34, 72], [30, 72]]
- polygon: [[66, 44], [70, 44], [70, 72], [66, 72]]
