# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# 35 robots round a disc obstacle, the min removed at round 150
name: lostmin-35-disc
seed: 0
world: {size: [100, 100]}
robots: {count: 35}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- {circle: {center: [50, 50], radius: 9}}
events:
- {round: 150, remove_rank: [0]}
