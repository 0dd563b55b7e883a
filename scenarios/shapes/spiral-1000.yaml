# SPEC §10: 1000 robots sort themselves into a spiral, anchored at the min and reaching
# toward the max, slots 1.2 apart, at the paper's density (side 100 * sqrt(n / 60)).
name: spiral-1000
seed: 0
world:
  size: [408.2, 408.2]
robots:
  count: 1000
formation:
  shape: spiral
stop:
  until: line
  max_rounds: 5000
