# SPEC §10: a second set of shape checks, made after every rule before this set (see the
# README's "A second set of checks"), at the paper's density (side 100 * sqrt(n / 60)).
name: spiral-130-lostmin
seed: 0
world:
  size: [147.2, 147.2]
robots:
  count: 130
formation:
  shape: spiral
stop:
  until: line
  max_rounds: 4000
events:
  - {round: 150, remove_rank: [0]}
