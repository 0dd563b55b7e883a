# SPEC §10: a shape check made after the rules, at a size or with a fault the rules were
# not tuned on (see the README's "Shapes"), at the paper's density (side 100 * sqrt(n / 60)).
name: square-175
seed: 0
world:
  size: [170.8, 170.8]
robots:
  count: 175
formation:
  shape: square
stop:
  until: line
  max_rounds: 3500
