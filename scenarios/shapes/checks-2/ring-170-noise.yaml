# SPEC §10: a second set of shape checks, made after every rule before this set (see the
# README's "A second set of checks"), at the paper's density (side 100 * sqrt(n / 60)).
name: ring-170-noise
seed: 0
world:
  size: [168.3, 168.3]
robots:
  count: 170
formation:
  shape: ring
stop:
  until: line
  max_rounds: 4000
sensing: {noise: 0.02}
