# A third set of checks, made on b47d71e and run once before any change (see the README).
name: line-50-fov-120
seed: 0
world: {size: [100, 100]}
robots: {count: 50}
avoidance: {method: fgm, fov_deg: 120}
stop: {until: line, max_rounds: 3000}
