# A fifth set of checks, made on d73e8d9 and run once before any change (see the README).
# 60 robots, 15% of messages lost, a round late, the min removed at round 150
name: lostmin-60-lossy-delay
seed: 0
world:
  size: [100, 100]
robots: {count: 60}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
bus: {drop: 0.15, delay: 1}
events:
- round: 150
  remove_rank: [0]
