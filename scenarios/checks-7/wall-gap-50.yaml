# A seventh set of checks, made on ba69f06 and run once before any change (see the README).
# a wall across the world with a gap of 4
name: wall-gap-50
seed: 0
world:
  size: [100, 100]
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [0, 48]
  - [46, 48]
  - [46, 52]
  - [0, 52]
- polygon:
  - [50, 48]
  - [100, 48]
  - [100, 52]
  - [50, 52]
