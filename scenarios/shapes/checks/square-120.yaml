# SPEC §10: a shape check made after the rules, at a size or with a fault the rules were
# not tuned on (see the README's "Shapes"), at the paper's density (side 100 * sqrt(n / 60)).
name: square-120
seed: 0
world:
  size: [141.4, 141.4]
robots:
  count: 120
formation:
  shape: square
stop:
  until: line
  max_rounds: 3000
