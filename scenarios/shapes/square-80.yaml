# SPEC §10: 80 robots sort themselves into a square, anchored at the min and reaching
# toward the max, slots 1.2 apart, at the paper's density (side 100 * sqrt(n / 60)).
name: square-80
seed: 0
world:
  size: [115.5, 115.5]
robots:
  count: 80
formation:
  shape: square
stop:
  until: line
  max_rounds: 3000
