# A third set of checks, made on b47d71e and run once before any change (see the README).
name: line-50-remove-several
seed: 0
world: {size: [100, 100]}
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
events:
- {round: 100, remove_rank: [5, 17, 30, 44]}
