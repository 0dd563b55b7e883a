# Made after the rule for a branch robot shut in behind a wall, and run once before it
# (64311a9) and once on it, as a held-out check (see the README).
name: o-45-C-lip
seed: 0
world: {size: [100, 100]}
robots: {count: 45}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[35, 35], [65, 35], [65, 39], [35, 39]]
- polygon: [[35, 39], [39, 39], [39, 65], [35, 65]]
- polygon: [[61, 39], [65, 39], [65, 65], [61, 65]]
- polygon: [[39, 61], [46, 61], [46, 65], [39, 65]]
- polygon: [[54, 61], [61, 61], [61, 65], [54, 65]]
