# Made after the rule for a branch robot shut in behind a wall, and run once before it
# (64311a9) and once on it, as a held-out check (see the README).
name: o-55-box-door
seed: 0
world: {size: [100, 100]}
robots: {count: 55}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[35, 35], [65, 35], [65, 38], [35, 38]]
- polygon: [[35, 38], [38, 38], [38, 65], [35, 65]]
- polygon: [[62, 38], [65, 38], [65, 65], [62, 65]]
- polygon: [[35, 62], [46, 62], [46, 65], [35, 65]]
- polygon: [[54, 62], [65, 62], [65, 65], [54, 65]]
