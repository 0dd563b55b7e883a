# A third set of checks, made on b47d71e and run once before any change (see the README).
name: line-25-dense
seed: 0
world: {size: [55, 55]}
robots: {count: 25}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
