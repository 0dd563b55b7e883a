# SPEC §10: a second set of shape checks, made after every rule before this set (see the
# README's "A second set of checks"), at the paper's density (side 100 * sqrt(n / 60)).
name: ring-130-lossy
seed: 0
world:
  size: [147.2, 147.2]
robots:
  count: 130
formation:
  shape: ring
stop:
  until: line
  max_rounds: 4000
bus: {drop: 0.25, delay: 1}
