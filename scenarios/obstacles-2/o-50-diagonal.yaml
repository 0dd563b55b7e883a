# Made after the rule for a branch robot shut in behind a wall, and run once before it
# (64311a9) and once on it, as a held-out check (see the README).
name: o-50-diagonal
seed: 0
world: {size: [100, 100]}
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[25, 30], [29, 26], [75, 72], [71, 76]]
