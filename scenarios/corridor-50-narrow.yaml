# 50 robots in a 200 x 18 corridor: narrower and longer than corridor-40.
name: corridor-50-narrow
seed: 0
world:
  size: [200, 18]
robots:
  count: 50
avoidance: {method: fgm}
