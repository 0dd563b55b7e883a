# A third set of checks, made on b47d71e and run once before any change (see the README).
name: square-190-noise
seed: 0
world: {size: [178.0, 178.0]}
robots: {count: 190}
formation: {shape: square}
sensing: {noise: 0.03}
stop: {until: line, max_rounds: 4000}
