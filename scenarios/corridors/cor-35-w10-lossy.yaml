# Narrow corridors, made on 371957c and run once on it (see the README, "Narrow corridors").
name: cor-35-w10-lossy
seed: 0
world: {size: [140, 10]}
robots: {count: 35}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
bus: {drop: 0.2, delay: 1}
