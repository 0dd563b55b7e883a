# A third set of checks, made on b47d71e and run once before any change (see the README).
name: line-50-wall
seed: 0
world: {size: [100, 100]}
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[20, 48], [80, 48], [80, 52], [20, 52]]
