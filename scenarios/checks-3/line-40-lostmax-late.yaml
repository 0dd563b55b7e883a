# A third set of checks, made on b47d71e and run once before any change (see the README).
name: line-40-lostmax-late
seed: 0
world: {size: [100, 100]}
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
events:
- {round: 200, remove_rank: [39]}
