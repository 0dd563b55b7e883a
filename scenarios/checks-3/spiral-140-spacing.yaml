# A third set of checks, made on b47d71e and run once before any change (see the README).
name: spiral-140-spacing
seed: 0
world: {size: [152.8, 152.8]}
robots: {count: 140}
formation: {shape: spiral, spacing: 1.5}
stop: {until: line, max_rounds: 4000}
