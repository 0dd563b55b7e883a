# Made after the rule for a branch robot shut in behind a wall, and run once before it
# (64311a9) and once on it, as a held-out check (see the README).
name: o-40-three-discs
seed: 0
world: {size: [100, 100]}
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- circle: {center: [35, 40], radius: 7}
- circle: {center: [62, 55], radius: 8}
- circle: {center: [45, 70], radius: 6}
