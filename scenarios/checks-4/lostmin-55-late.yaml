# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# 55 robots, the min removed at round 400, when the line is nearly formed
name: lostmin-55-late
seed: 0
world: {size: [100, 100]}
robots: {count: 55}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
events:
- {round: 400, remove_rank: [0]}
