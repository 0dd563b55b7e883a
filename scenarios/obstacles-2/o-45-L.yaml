# Made after the rule for a branch robot shut in behind a wall, and run once before it
# (64311a9) and once on it, as a held-out check (see the README).
name: o-45-L
seed: 0
world: {size: [100, 100]}
robots: {count: 45}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[30, 30], [34, 30], [34, 70], [30, 70]]
- polygon: [[34, 30], [65, 30], [65, 34], [34, 34]]
