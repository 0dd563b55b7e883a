# A third set of checks, made on b47d71e and run once before any change (see the README).
name: line-40-comb
seed: 0
world: {size: [100, 100]}
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[30, 20], [33, 20], [33, 45], [30, 45]]
- polygon: [[48, 55], [51, 55], [51, 80], [48, 80]]
- polygon: [[66, 20], [69, 20], [69, 45], [66, 45]]
