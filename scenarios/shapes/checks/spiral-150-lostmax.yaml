# SPEC §10: a shape check made after the rules, at a size or with a fault the rules were
# not tuned on (see the README's "Shapes"), at the paper's density (side 100 * sqrt(n / 60)).
name: spiral-150-lostmax
seed: 0
world:
  size: [158.1, 158.1]
robots:
  count: 150
formation:
  shape: spiral
stop:
  until: line
  max_rounds: 4000
events:
  - {round: 150, remove_rank: [149]}
