# A third set of checks, made on b47d71e and run once before any change (see the README).
name: line-30-lostmin-lossy
seed: 0
world: {size: [100, 100]}
robots: {count: 30}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
bus: {drop: 0.1}
events:
- {round: 80, remove_rank: [0]}
