# A sixth set of checks, made on 13d4548 and run once before any change (see the README).
# 45 robots, the min removed at round 150 and the new min at round 500
name: lostmin-twice-45
seed: 0
world:
  size: [100, 100]
robots: {count: 45}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
events:
- round: 150
  remove_rank: [0]
- round: 500
  remove_rank: [0]
