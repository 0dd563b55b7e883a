# A third set of checks, made on b47d71e and run once before any change (see the README).
name: spiral-90-two-discs
seed: 0
world: {size: [122.5, 122.5]}
robots: {count: 90}
formation: {shape: spiral}
stop: {until: line, max_rounds: 4000}
obstacles:
- circle: {center: [30, 90], radius: 6}
- circle: {center: [95, 35], radius: 6}
