# A seventh set of checks, made on ba69f06 and run once before any change (see the README).
# comm range 18, a U in the middle
name: comm-18-u-50
seed: 0
world:
  size: [100, 100]
robots: {count: 50, comm_range: 18.0}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [35, 62]
  - [65, 62]
  - [65, 65]
  - [35, 65]
- polygon:
  - [35, 35]
  - [38, 35]
  - [38, 62]
  - [35, 62]
- polygon:
  - [62, 35]
  - [65, 35]
  - [65, 62]
  - [62, 62]
