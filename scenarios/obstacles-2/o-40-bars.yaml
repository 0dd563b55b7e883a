# Made after the rule for a branch robot shut in behind a wall, and run once before it
# (64311a9) and once on it, as a held-out check (see the README).
name: o-40-bars
seed: 0
world: {size: [100, 100]}
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[30, 25], [33, 25], [33, 60], [30, 60]]
- polygon: [[60, 40], [63, 40], [63, 75], [60, 75]]
