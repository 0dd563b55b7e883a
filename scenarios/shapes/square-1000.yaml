# SPEC §10: 1000 robots sort themselves into a square at the paper's density (side
# 100 * sqrt(n / 60)). Not yet formed within max_rounds: see README, "Shapes".
name: square-1000
seed: 0
world:
  size: [408.2, 408.2]
robots:
  count: 1000
formation:
  shape: square
stop:
  until: line
  max_rounds: 6000
