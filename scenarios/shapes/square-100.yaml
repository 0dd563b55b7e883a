# SPEC §10: 100 robots sort themselves into a square, at the paper's density (side
# 100 * sqrt(n / 60)). Made to check sizes the rules were not tuned on (see the README's
# "Shapes"): not every seed forms.
name: square-100
seed: 0
world:
  size: [129.1, 129.1]
robots:
  count: 100
formation:
  shape: square
stop:
  until: line
  max_rounds: 4000
