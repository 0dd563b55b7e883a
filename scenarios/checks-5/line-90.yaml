# A fifth set of checks, made on d73e8d9 and run once before any change (see the README).
# 90 robots in a world 120 wide
name: line-90
seed: 0
world:
  size: [120, 120]
robots: {count: 90}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
