# SPEC §10: a shape check made after the rules, at a size or with a fault the rules were
# not tuned on (see the README's "Shapes"), at the paper's density (side 100 * sqrt(n / 60)).
name: ring-250
seed: 0
world:
  size: [204.1, 204.1]
robots:
  count: 250
formation:
  shape: ring
stop:
  until: line
  max_rounds: 5000
