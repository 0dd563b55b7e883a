# A third set of checks, made on b47d71e and run once before any change (see the README).
name: line-40-two-discs
seed: 0
world: {size: [100, 100]}
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- circle: {center: [35, 60], radius: 7}
- circle: {center: [65, 40], radius: 7}
