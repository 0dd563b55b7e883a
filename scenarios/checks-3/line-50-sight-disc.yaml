# A third set of checks, made on b47d71e and run once before any change (see the README).
name: line-50-sight-disc
seed: 0
world: {size: [100, 100]}
robots: {count: 50}
avoidance: {method: fgm}
sorting: {line_of_sight: true}
stop: {until: line, max_rounds: 3000}
obstacles:
- circle: {center: [50, 50], radius: 10}
