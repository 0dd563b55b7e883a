# SPEC §10: 1000 robots sort themselves into a ring at the paper's density (side
# 100 * sqrt(n / 60)). Seed 0 forms at round 4,696 (README, "Shapes").
name: ring-1000
seed: 0
world:
  size: [408.2, 408.2]
robots:
  count: 1000
formation:
  shape: ring
stop:
  until: line
  max_rounds: 6000
