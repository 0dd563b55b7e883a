# A sixth set of checks, made on 13d4548 and run once before any change (see the README).
# a corridor 8 wide, 32 robots, 10% lost, the max removed at round 250
name: narrow-32-w8-lossy-lostmax
seed: 0
world:
  size: [160, 8]
robots: {count: 32}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
bus: {drop: 0.1}
events:
- round: 250
  remove_rank: [-1]
