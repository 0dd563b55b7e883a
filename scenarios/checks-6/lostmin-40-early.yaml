# A sixth set of checks, made on 13d4548 and run once before any change (see the README).
# 40 robots, the min removed at round 20, before the election ends
name: lostmin-40-early
seed: 0
world:
  size: [100, 100]
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
events:
- round: 20
  remove_rank: [0]
