# A third set of checks, made on b47d71e and run once before any change (see the README).
name: square-120-lostmax-drop
seed: 0
world: {size: [141.4, 141.4]}
robots: {count: 120}
formation: {shape: square}
bus: {drop: 0.1}
stop: {until: line, max_rounds: 4000}
events:
- {round: 250, remove_rank: [119]}
