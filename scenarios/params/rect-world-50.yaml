# A robot or run parameter the rules were not tuned on, made on 1a1edc3 and run once on it
# (see "Other parameters" in the README).
# 50 robots in a world 160 x 60 with a disc
name: rect-world-50
seed: 0
world:
  size: [160, 60]
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- circle:
    center: [80, 30]
    radius: 10
