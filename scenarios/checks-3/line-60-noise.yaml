# A third set of checks, made on b47d71e and run once before any change (see the README).
name: line-60-noise
seed: 0
world: {size: [100, 100]}
robots: {count: 60}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
sensing: {noise: 0.04}
