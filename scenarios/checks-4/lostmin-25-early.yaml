# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# 25 robots, the min removed at round 40, before the tree is whole
name: lostmin-25-early
seed: 0
world: {size: [90, 90]}
robots: {count: 25}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
events:
- {round: 40, remove_rank: [0]}
