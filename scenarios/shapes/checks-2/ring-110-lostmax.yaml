# SPEC §10: a second set of shape checks, made after every rule before this set (see the
# README's "A second set of checks"), at the paper's density (side 100 * sqrt(n / 60)).
name: ring-110-lostmax
seed: 0
world:
  size: [135.4, 135.4]
robots:
  count: 110
formation:
  shape: ring
stop:
  until: line
  max_rounds: 4000
events:
  - {round: 200, remove_rank: [109]}
