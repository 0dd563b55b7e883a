# Narrow corridors, made on 371957c and run once on it (see the README, "Narrow corridors").
name: cor-25-w8
seed: 0
world: {size: [100, 8]}
robots: {count: 25}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
