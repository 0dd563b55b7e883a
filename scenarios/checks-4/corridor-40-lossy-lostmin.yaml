# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# a corridor 16 wide, a lossy bus and the min removed at round 100
name: corridor-40-lossy-lostmin
seed: 0
world: {size: [170, 16]}
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
bus: {drop: 0.1}
events:
- {round: 100, remove_rank: [0]}
