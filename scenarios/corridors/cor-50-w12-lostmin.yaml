# Narrow corridors, made on 371957c and run once on it (see the README, "Narrow corridors").
name: cor-50-w12-lostmin
seed: 0
world: {size: [180, 12]}
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
events:
- {round: 80, remove_rank: [0]}
