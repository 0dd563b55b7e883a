# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# 40 robots, the min removed at round 120 and the new min at round 300
name: lostmin-40-twice
seed: 0
world: {size: [100, 100]}
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
events:
- {round: 120, remove_rank: [0]}
- {round: 300, remove_rank: [0]}
