# A sixth set of checks, made on 13d4548 and run once before any change (see the README).
# 50 robots, the min removed at round 200 and the max at round 400
name: lostboth-50
seed: 0
world:
  size: [100, 100]
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
events:
- round: 200
  remove_rank: [0]
- round: 400
  remove_rank: [-1]
