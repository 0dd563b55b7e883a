# SPEC §10: 150 robots sort themselves into a ring, at the paper's density (side
# 100 * sqrt(n / 60)). Made to check sizes the rules were not tuned on (see the README's
# "Shapes"): not every seed forms.
name: ring-150
seed: 0
world:
  size: [158.1, 158.1]
robots:
  count: 150
formation:
  shape: ring
stop:
  until: line
  max_rounds: 4000
