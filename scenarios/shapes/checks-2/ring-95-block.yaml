# SPEC §10: a second set of shape checks, made after every rule before this set (see the
# README's "A second set of checks"), at the paper's density (side 100 * sqrt(n / 60)).
name: ring-95-block
seed: 0
world:
  size: [125.8, 125.8]
robots:
  count: 95
formation:
  shape: ring
stop:
  until: line
  max_rounds: 4000
obstacles:
  - {polygon: [[20, 95], [32, 95], [32, 107], [20, 107]]}
