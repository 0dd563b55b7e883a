# Narrow corridors, made on 371957c and run once on it (see the README, "Narrow corridors").
name: cor-40-w16-lostmax
seed: 0
world: {size: [160, 16]}
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
events:
- {round: 150, remove_rank: [-1]}
