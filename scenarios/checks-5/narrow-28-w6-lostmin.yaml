# A fifth set of checks, made on d73e8d9 and run once before any change (see the README).
# a corridor 6 wide, 28 robots, the min removed at round 200
name: narrow-28-w6-lostmin
seed: 0
world:
  size: [150, 6]
robots: {count: 28}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
events:
- round: 200
  remove_rank: [0]
