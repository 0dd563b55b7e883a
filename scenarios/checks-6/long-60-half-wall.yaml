# A sixth set of checks, made on 13d4548 and run once before any change (see the README).
# a world 200 x 40, 60 robots, a wall across half its height
name: long-60-half-wall
seed: 0
world:
  size: [200, 40]
robots: {count: 60}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [98, 0]
  - [102, 0]
  - [102, 20]
  - [98, 20]
