# A third set of checks, made on b47d71e and run once before any change (see the README).
name: ring-85-add
seed: 0
world: {size: [119.0, 119.0]}
robots: {count: 85}
formation: {shape: ring}
stop: {until: line, max_rounds: 4000}
events:
- {round: 150, add: [{id: 85, value: 20.5, position: [60, 60]}, {id: 86, value: 60.5, position: [30, 90]}]}
