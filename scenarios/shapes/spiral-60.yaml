# SPEC §10: 60 robots sort themselves into a spiral, the min at its centre, slots 1.2
# apart along the arm and between turns, at the paper's density (the paper's 100 x 100).
name: spiral-60
seed: 0
world:
  size: [100, 100]
robots:
  count: 60
formation:
  shape: spiral
stop:
  until: line
  max_rounds: 3000
