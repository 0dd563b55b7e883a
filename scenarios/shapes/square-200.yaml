# SPEC §10: 200 robots sort themselves into a square, at the paper's density (side
# 100 * sqrt(n / 60)). Made to check sizes the rules were not tuned on (see the README's
# "Shapes"): not every seed forms.
name: square-200
seed: 0
world:
  size: [182.6, 182.6]
robots:
  count: 200
formation:
  shape: square
stop:
  until: line
  max_rounds: 4000
