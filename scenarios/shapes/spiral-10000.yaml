# SPEC §10: 10000 robots sort themselves into a spiral, anchored at the min and reaching
# toward the max, slots 1.2 apart, at the paper's density (side 100 * sqrt(n / 60)).
name: spiral-10000
seed: 0
world:
  size: [1291.0, 1291.0]
robots:
  count: 10000
formation:
  shape: spiral
stop:
  until: line
  max_rounds: 5000
