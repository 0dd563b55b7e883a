# A fifth set of checks, made on d73e8d9 and run once before any change (see the README).
# 45 robots round a U that opens up, noisy sensing
name: u-45-noise
seed: 0
world:
  size: [100, 100]
robots: {count: 45}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
sensing: {noise: 0.03}
obstacles:
- polygon:
  - [35, 35]
  - [65, 35]
  - [65, 39]
  - [35, 39]
- polygon:
  - [35, 39]
  - [39, 39]
  - [39, 65]
  - [35, 65]
- polygon:
  - [61, 39]
  - [65, 39]
  - [65, 65]
  - [61, 65]
