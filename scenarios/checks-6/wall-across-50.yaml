# A sixth set of checks, made on 13d4548 and run once before any change (see the README).
# 50 random robots either side of a wall 70 long across the middle
name: wall-across-50
seed: 0
world:
  size: [100, 100]
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [15, 48]
  - [85, 48]
  - [85, 52]
  - [15, 52]
