# SPEC §10: a second set of shape checks, made after every rule before this set (see the
# README's "A second set of checks"), at the paper's density (side 100 * sqrt(n / 60)).
name: spiral-80-delay
seed: 0
world:
  size: [115.5, 115.5]
robots:
  count: 80
formation:
  shape: spiral
stop:
  until: line
  max_rounds: 4000
bus: {delay: 2}
