# A seventh set of checks, made on ba69f06 and run once before any change (see the README).
# an L of corridors 12 wide
name: corridor-l-40
seed: 0
world:
  size: [100, 100]
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [12, 12]
  - [100, 12]
  - [100, 100]
  - [12, 100]
