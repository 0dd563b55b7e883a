# A seventh set of checks, made on ba69f06 and run once before any change (see the README).
# a corridor 6 wide; three robots removed at round 200
name: narrow-30-w6-remove3
seed: 0
world:
  size: [150, 6]
robots: {count: 30}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
events:
- round: 200
  remove: [5, 6, 7]
