# Narrow corridors, made on 371957c and run once on it (see the README, "Narrow corridors").
name: cor-30-w10
seed: 0
world: {size: [120, 10]}
robots: {count: 30}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
