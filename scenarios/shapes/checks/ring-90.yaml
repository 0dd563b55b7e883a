# SPEC §10: a shape check made after the rules, at a size or with a fault the rules were
# not tuned on (see the README's "Shapes"), at the paper's density (side 100 * sqrt(n / 60)).
name: ring-90
seed: 0
world:
  size: [122.5, 122.5]
robots:
  count: 90
formation:
  shape: ring
stop:
  until: line
  max_rounds: 3000
