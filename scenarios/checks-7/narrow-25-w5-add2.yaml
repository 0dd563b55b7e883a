# A seventh set of checks, made on ba69f06 and run once before any change (see the README).
# a corridor 5 wide; two robots added at round 150
name: narrow-25-w5-add2
seed: 0
world:
  size: [130, 5]
robots: {count: 25}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
events:
- round: 150
  add:
  - {id: 90, value: 0.5, beside_rank: 12}
  - {id: 91, value: 1000000.0, beside_rank: 3}
