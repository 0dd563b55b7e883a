# SPEC §10: 120 robots sort themselves into a ring, anchored at the min and reaching
# toward the max, slots 1.2 apart, at the paper's density (side 100 * sqrt(n / 60)).
name: ring-120
seed: 0
world:
  size: [141.4, 141.4]
robots:
  count: 120
formation:
  shape: ring
stop:
  until: line
  max_rounds: 3000
