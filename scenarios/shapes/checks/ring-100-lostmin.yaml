# SPEC §10: a shape check made after the rules, at a size or with a fault the rules were
# not tuned on (see the README's "Shapes"), at the paper's density (side 100 * sqrt(n / 60)).
name: ring-100-lostmin
seed: 0
world:
  size: [129.1, 129.1]
robots:
  count: 100
formation:
  shape: ring
stop:
  until: line
  max_rounds: 4000
events:
  - {round: 150, remove_rank: [0]}
