# SPEC §10: a second set of shape checks, made after every rule before this set (see the
# README's "A second set of checks"), at the paper's density (side 100 * sqrt(n / 60)).
name: square-160-spacing
seed: 0
world:
  size: [163.3, 163.3]
robots:
  count: 160
formation:
  shape: square
  spacing: 1.3
stop:
  until: line
  max_rounds: 4000
