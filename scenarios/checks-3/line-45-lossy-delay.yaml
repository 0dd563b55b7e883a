# A third set of checks, made on b47d71e and run once before any change (see the README).
name: line-45-lossy-delay
seed: 0
world: {size: [100, 100]}
robots: {count: 45}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
bus: {drop: 0.2, delay: 2}
