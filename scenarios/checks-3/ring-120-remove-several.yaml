# A third set of checks, made on b47d71e and run once before any change (see the README).
name: ring-120-remove-several
seed: 0
world: {size: [141.4, 141.4]}
robots: {count: 120}
formation: {shape: ring}
stop: {until: line, max_rounds: 4000}
events:
- {round: 200, remove_rank: [10, 40, 80, 110]}
