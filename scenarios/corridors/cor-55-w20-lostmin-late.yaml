# Narrow corridors, made on 371957c and run once on it (see the README, "Narrow corridors").
name: cor-55-w20-lostmin-late
seed: 0
world: {size: [200, 20]}
robots: {count: 55}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
events:
- {round: 300, remove_rank: [0]}
