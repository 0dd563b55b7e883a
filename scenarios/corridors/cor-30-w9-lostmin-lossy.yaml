# Narrow corridors, made on 371957c and run once on it (see the README, "Narrow corridors").
name: cor-30-w9-lostmin-lossy
seed: 0
world: {size: [120, 9]}
robots: {count: 30}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
bus: {drop: 0.15}
events:
- {round: 60, remove_rank: [0]}
