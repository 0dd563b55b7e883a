# A seventh set of checks, made on ba69f06 and run once before any change (see the README).
# 45 robots; five middle ranks removed late, at round 250
name: remove-middle-45-late
seed: 0
world:
  size: [100, 100]
robots: {count: 45}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
events:
- round: 250
  remove_rank: [20, 21, 22, 23, 24]
