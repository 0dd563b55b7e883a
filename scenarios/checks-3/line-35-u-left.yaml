# A third set of checks, made on b47d71e and run once before any change (see the README).
name: line-35-u-left
seed: 0
world: {size: [100, 100]}
robots: {count: 35}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[55, 35], [59, 35], [59, 65], [55, 65]]
- polygon: [[33, 35], [55, 35], [55, 39], [33, 39]]
- polygon: [[33, 61], [55, 61], [55, 65], [33, 65]]
