# SPEC §10: a second set of shape checks, made after every rule before this set (see the
# README's "A second set of checks"), at the paper's density (side 100 * sqrt(n / 60)).
name: spiral-180-disc
seed: 0
world:
  size: [173.2, 173.2]
robots:
  count: 180
formation:
  shape: spiral
stop:
  until: line
  max_rounds: 4000
obstacles:
  - circle: {center: [130, 60], radius: 8}
