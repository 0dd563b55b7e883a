# Made after the rule for a branch robot shut in behind a wall, and run once before it
# (64311a9) and once on it, as a held-out check (see the README).
name: o-40-zigzag
seed: 0
world: {size: [100, 100]}
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[20, 50], [35, 35], [38, 38], [23, 53]]
- polygon: [[35, 35], [50, 50], [47, 53], [32, 38]]
- polygon: [[50, 50], [65, 35], [68, 38], [53, 53]]
