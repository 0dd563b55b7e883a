# A third set of checks, made on b47d71e and run once before any change (see the README).
name: ring-160-u
seed: 0
world: {size: [163.3, 163.3]}
robots: {count: 160}
formation: {shape: ring}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon: [[120, 20], [145, 20], [145, 24], [120, 24]]
- polygon: [[120, 24], [124, 24], [124, 45], [120, 45]]
- polygon: [[141, 24], [145, 24], [145, 45], [141, 45]]
