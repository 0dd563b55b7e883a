# A sixth set of checks, made on 13d4548 after the change to the election it found (see the README).
# 45 robots either side of a wall across the world with a door 8 wide in it
name: door-45
seed: 0
world:
  size: [120, 80]
robots: {count: 45}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [58, 0]
  - [62, 0]
  - [62, 36]
  - [58, 36]
- polygon:
  - [58, 44]
  - [62, 44]
  - [62, 80]
  - [58, 80]
