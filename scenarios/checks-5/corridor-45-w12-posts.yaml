# A fifth set of checks, made on d73e8d9 and run once before any change (see the README).
# a corridor 12 wide with three posts beside its axis
name: corridor-45-w12-posts
seed: 0
world:
  size: [200, 12]
robots: {count: 45}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- circle:
    center: [50, 3]
    radius: 1.5
- circle:
    center: [100, 9]
    radius: 1.5
- circle:
    center: [150, 3]
    radius: 1.5
