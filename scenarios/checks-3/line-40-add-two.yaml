# A third set of checks, made on b47d71e and run once before any change (see the README).
name: line-40-add-two
seed: 0
world: {size: [100, 100]}
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
events:
- {round: 60, add: [{id: 40, value: 7.5, position: [50, 50]}, {id: 41, value: 40.5, position: [20, 80]}]}
