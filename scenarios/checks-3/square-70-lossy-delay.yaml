# A third set of checks, made on b47d71e and run once before any change (see the README).
name: square-70-lossy-delay
seed: 0
world: {size: [108.0, 108.0]}
robots: {count: 70}
formation: {shape: square}
bus: {drop: 0.15, delay: 2}
stop: {until: line, max_rounds: 4000}
