# A sixth set of checks, made on 13d4548 and run once before any change (see the README).
# 120 robots at the paper's density, world side 141
name: line-120
seed: 0
world:
  size: [141, 141]
robots: {count: 120}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 5000}
