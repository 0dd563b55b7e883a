# Narrow corridors, made on 371957c and run once on it (see the README, "Narrow corridors").
name: cor-45-w14
seed: 0
world: {size: [170, 14]}
robots: {count: 45}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
