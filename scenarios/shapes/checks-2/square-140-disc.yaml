# SPEC §10: a second set of shape checks, made after every rule before this set (see the
# README's "A second set of checks"), at the paper's density (side 100 * sqrt(n / 60)).
name: square-140-disc
seed: 0
world:
  size: [152.8, 152.8]
robots:
  count: 140
formation:
  shape: square
stop:
  until: line
  max_rounds: 4000
obstacles:
  - circle: {center: [120, 30], radius: 7}
