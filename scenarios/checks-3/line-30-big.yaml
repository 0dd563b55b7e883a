# A third set of checks, made on b47d71e and run once before any change (see the README).
name: line-30-big
seed: 0
world: {size: [100, 100]}
robots: {count: 30, radius: 0.7, speed: 0.8}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
