# A third set of checks, made on b47d71e and run once before any change (see the README).
name: corridor-40-tight
seed: 0
world: {size: [160, 15]}
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
