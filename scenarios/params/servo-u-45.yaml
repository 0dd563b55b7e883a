# A robot or run parameter the rules were not tuned on, made on 1a1edc3 and run once on it
# (see "Other parameters" in the README).
# 45 robots round a U, servo drive
name: servo-u-45
seed: 0
world:
  size: [100, 100]
robots: {count: 45}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
physics: {drive: servo}
obstacles:
- polygon:
  - [35, 35]
  - [65, 35]
  - [65, 39]
  - [35, 39]
- polygon:
  - [35, 39]
  - [39, 39]
  - [39, 65]
  - [35, 65]
- polygon:
  - [61, 39]
  - [65, 39]
  - [65, 65]
  - [61, 65]
