# A robot or run parameter the rules were not tuned on, made on 1a1edc3 and run once on it
# (see "Other parameters" in the README).
# 30 robots, stop tolerance 0.01
name: tolerance-0.01-30
seed: 0
world:
  size: [100, 100]
robots: {count: 30}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000, tolerance: 0.01}
